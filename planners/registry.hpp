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

// Parameters every run accepts on top of the planner's own, handled by plan_guards: Part IV
// (reduce, reduce_rule0, reduce_passes, reduce_uncovered) and the area tolerance ε_A.
ParamSpecs common_param_specs();
Params common_params();
// What a planner accepts: its own declarations, then the common ones it does not redeclare (a
// planner may change a common default: BP reduces by default, ALGORITHMS.md §6.8).
ParamSpecs all_param_specs(const GuardPlanner& planner);

// The planner's defaults and the common ones, overridden by `overrides`. Throws ParamError for a
// key no one knows, a value whose JSON type differs from the declared one (an integer passes for
// a number) or a value outside its declared bounds or choices.
Params resolve_params(const std::string& name, const Params& overrides);

// Every planner's parameters as a Markdown table (configs/SCHEMA.md embeds it; a test compares),
// and as plain text for `--help`.
std::string params_markdown();
std::string params_help();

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
