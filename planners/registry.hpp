// Planner names -> factories, and plan_guards: the one entry point that runs a planner, the
// optional Part IV reduction (ALGORITHMS.md §6.8) and ALWAYS the exact coverage verification, so
// that no caller ever gets an incomplete guard set silently.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "geometry/visibility/coverage.hpp"
#include "planners/guard_planner.hpp"

namespace vigil::planners {

using PlannerFactory = std::function<std::unique_ptr<GuardPlanner>()>;

std::vector<std::string> planner_names();  // sorted
// Throws ParamError for an unknown name.
std::unique_ptr<GuardPlanner> make_planner(const std::string& name);

// Parameters every run accepts on top of the planner's own, handled by plan_guards:
//   reduce (false)          run Part IV guard reduction afterwards (CPP-opt, RDS-opt)
//   reduce_rule0 (false)    reduction option (not in the paper): drop fully redundant pairs
//   reduce_passes (1)       reduction passes; > 1 is not in the paper
//   area_tolerance (ε_A)    sliver tolerance of every "area > 0" test and of the verification
Params common_params();

// The planner's defaults and common_params(), overridden by `overrides`. Throws ParamError for a
// key no one knows or a value whose JSON type differs from the default's (ints pass as numbers).
Params resolve_params(const std::string& name, const Params& overrides);

struct PlanResult {
  Placement placement;
  Params params;  // resolved
  geometry::CoverageReport coverage;
};

// Resolves input.params, runs the planner and the optional reduction, then verifies coverage
// with geometry::verify_coverage and throws PlannerError (naming the uncovered area) unless it
// is complete. stats = {"planner": ..., "reduce": ..., "timing_s": {...}}.
PlanResult plan_guards(const std::string& name, const PlannerInput& input);
// The same with a planner object that need not be registered (tests, experiments); `name` is
// used in messages and params are resolved against planner.default_params() (or passed as given
// when planner.passes_params_through(): the external planners of planners/EXTERNAL.md).
PlanResult plan_guards(const GuardPlanner& planner, const std::string& name, const PlannerInput& input);

}  // namespace vigil::planners
