// The one interface every sensor-placement algorithm implements (ALGORITHMS.md §1: find guards
// G ⊂ W such that every point of W is d-visible from some guard). A planner gets the workspace,
// its visibility index, the range model, resolved parameters and a seed; it returns the guards
// and its statistics. Run planners through plan_guards (registry.hpp), which verifies coverage.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/coverage.hpp"
#include "geometry/visibility/range_model.hpp"
#include "geometry/visibility/visibility.hpp"
#include "planners/params.hpp"

namespace vigil::planners {

using geometry::Point;

// Resolved parameters: a JSON object, every key a planner knows with its value (defaults merged
// with what the caller set), so that a solution file records exactly what ran.
using Params = nlohmann::json;

struct PlannerInput {
  const geometry::Workspace& workspace;
  const geometry::VisibilityIndex& index;
  geometry::RangeModel range;
  Params params = Params::object();
  std::uint64_t seed = 0;
  // The job's remembered verifications (geometry/visibility/coverage.hpp), for a planner that
  // checks its own guards (BP's sliver check) so that plan_guards' final check of the same set
  // reuses the union; null: check without it. plan_guards always passes one.
  geometry::CoverageMemo* coverage_memo = nullptr;
};

struct Placement {
  std::vector<Point> guards;
  // Free-form per planner: guards per part, visibility queries, Boolean operations, retries and
  // failures. Wall-clock times only ever live under a "timing_s" key, so that two runs with the
  // same seed give identical stats once those keys are removed.
  nlohmann::json stats = nlohmann::json::object();
};

// A planner that could not finish (e.g. its retry cap was hit) or whose result failed coverage
// verification. The message says why; `stats` holds what the planner had gathered.
struct PlannerError : std::runtime_error {
  PlannerError(const std::string& message, nlohmann::json stats_)
      : std::runtime_error(message), stats(std::move(stats_)) {}
  nlohmann::json stats;
};

class GuardPlanner {
 public:
  virtual ~GuardPlanner() = default;
  // Every parameter, declared once (planners/params.hpp): the registry rejects keys not listed
  // here and values outside their declared type, bounds and choices, when it resolves parameters
  // (so `vigil sweep --dry-run` refuses a misspelt value with its JSON path).
  virtual ParamSpecs param_specs() const = 0;
  Params default_params() const { return defaults_of(param_specs()); }
  // Checks across parameters that one declaration cannot state (none so far); throws ParamError.
  virtual void check_params(const Params& resolved) const { (void)resolved; }
  // `input.params` holds every key of default_params() (already resolved).
  virtual Placement place(const PlannerInput& input) const = 0;
  // True for a planner whose parameters the harness does not know (an external command,
  // planners/EXTERNAL.md): plan_guards passes them to place() as given, unchecked, and runs with
  // the defaults of its own parameters (no Part IV, the default ε_A).
  virtual bool passes_params_through() const { return false; }
};

// Counts the work a planner does, for its stats.
struct WorkCounters {
  std::uint64_t visibility_queries = 0;
  std::uint64_t boolean_ops = 0;
  nlohmann::json to_json() const { return {{"visibility_queries", visibility_queries}, {"boolean_ops", boolean_ops}}; }
};

}  // namespace vigil::planners
