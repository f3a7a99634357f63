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
// (reduce, reduce_rule0, reduce_passes, reduce_uncovered), the area tolerance ε_A and robust
// placement (robust_sigma, robust_k: plan at a shrunk range, below; robust_views, robust_k_views,
// robust_views_range, robust_views_prune: robust to occlusion as well, planners/robust/robust.hpp).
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

// Robust placement (issue 12 §4; README "Robust placement"): the range a plan is made and
// verified at so that it keeps its coverage when every guard is displaced by a 2-D Gaussian of
// per-axis standard deviation sigma (Table 7's two steps combine to sqrt(sigma_a^2 + sigma_r^2)).
// d' = d - k sigma / cos(pi / disk_vertices): a point within the k-gon of radius d' around g stays
// within the k-gon of radius d around g + delta whenever |delta| <= k sigma. d = inf stays inf
// (a displacement still loses coverage behind corners there, which no range can buy back).
// sigma = 0 returns d. Throws ParamError when d' would not be positive.
double robust_range(const geometry::RangeModel& range, double sigma, double k);
// The measured default of robust_k (README "Robust placement", configs/robust-k.json): the smallest
// integer k at which every BP and greedy run on potholes d = 2 m (3 seeds each) kept >= 99.99 %
// under Table 7's sigma = (14, 8) cm; k = 2 left greedy and RDS at 99.978-99.995 %.
inline constexpr double kRobustK = 3.0;
// The default ring radius of robust_views in units of robust_sigma: the pilot of README "Robust
// placement" (configs/robust-views-pilot.json) found r = 1 sigma short of 99.99 % on dense d = 4 m
// and J = 8, r = 2 sigma the cheapest (J, r) that kept all three of its cells above it.
inline constexpr double kRobustKViews = 2.0;

struct PlanResult {
  Placement placement;
  Params params;  // resolved
  // The range the guards were planned and verified at: input.range, or with robust_sigma > 0
  // the shrunk one (robust_range); coverage at input.range is then complete too.
  geometry::RangeModel planned_range;
  geometry::CoverageReport coverage;
};

// Resolves input.params, runs the planner and the optional reduction, then verifies coverage
// with geometry::verify_coverage and throws PlannerError (naming the uncovered area) unless it
// is complete. stats = {"planner": ..., "reduce": ..., "timing_s": {...}}, and with
// robust_sigma > 0 "robust": {sigma, k, range (nominal d), planned_range (d')}, and with
// robust_views = J > 0 "robust.views": {views, radius, ring_range, guards_added, guards_pruned,
// uncovered_before (|U_R|, m^2), uncovered_after, stopped, work} (planners/robust: after Part IV,
// guards are added until the robust views cover W, then those whose robust view the others cover
// are pruned; the final verification stays the plain one at d').
PlanResult plan_guards(const std::string& name, const PlannerInput& input);
// The same with a planner object that need not be registered (tests, experiments); `name` is
// used in messages and params are resolved against planner.default_params() (or passed as given
// when planner.passes_params_through(): the external planners of planners/EXTERNAL.md).
PlanResult plan_guards(const GuardPlanner& planner, const std::string& name, const PlannerInput& input);

}  // namespace vigil::planners
