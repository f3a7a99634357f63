#include "planners/registry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "planners/bp/bp.hpp"
#include "planners/cpp/cpp.hpp"
#include "planners/greedy/greedy.hpp"
#include "planners/rds/rds.hpp"
#include "planners/reduce/reduce.hpp"
#include "planners/tour/tour.hpp"

namespace vigil::planners {

namespace {

// Adding an algorithm: one folder with its make_*_planner(), and one line here.
const std::map<std::string, PlannerFactory>& table() {
  static const std::map<std::string, PlannerFactory> factories = {
      {"bp", make_bp_planner},
      {"cpp", make_cpp_planner},
      {"greedy", make_greedy_planner},  // not in the paper: set cover over dual samples (issue 12)
      {"rds", make_rds_planner},
      {"tour", make_tour_planner},  // not in the paper: minimises the tour itself (issue 12 §3)
  };
  return factories;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// `value` may stand for `default_value`: same JSON type, except that an integer may be given
// for a float parameter (boundary=1), never a float for an integer one (samples=2.5).
bool same_kind(const nlohmann::json& value, const nlohmann::json& default_value) {
  if (value.is_number() && default_value.is_number())
    return !(default_value.is_number_integer() && value.is_number_float());
  return value.type() == default_value.type();
}

}  // namespace

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& entry : table()) names.push_back(entry.first);
  return names;
}

std::unique_ptr<GuardPlanner> make_planner(const std::string& name) {
  const auto it = table().find(name);
  if (it == table().end()) {
    std::string known;
    for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    throw ParamError("unknown algorithm '" + name + "' (known: " + known + ")");
  }
  return it->second();
}

Params common_params() {
  return {{"reduce", false},
          {"reduce_rule0", false},
          {"reduce_passes", 1},
          {"reduce_uncovered", "unpaired"},
          {"area_tolerance", geometry::kDefaultAreaTolerance}};
}

namespace {
Params resolve_against(const Params& defaults, const std::string& name, const Params& overrides);
}

// The checks of the parameters plan_guards itself reads, then the planner's own.
static void check_resolved(const GuardPlanner& planner, const Params& resolved) {
  if (resolved["reduce_passes"].get<int>() < 1) throw ParamError("reduce_passes must be at least 1");
  try {
    parse_reduce_uncovered(resolved["reduce_uncovered"].get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw ParamError(e.what());
  }
  planner.check_params(resolved);
}

Params resolve_params(const std::string& name, const Params& overrides) {
  const auto planner = make_planner(name);
  Params resolved = resolve_against(planner->default_params(), name, overrides);
  check_resolved(*planner, resolved);
  return resolved;
}

namespace {
Params resolve_against(const Params& defaults, const std::string& name, const Params& overrides) {
  Params resolved = defaults;
  const Params common = common_params();  // named: items() must not outlive its object
  // A planner may override a common default (BP reduces by default, ALGORITHMS.md §6.8).
  for (const auto& [key, value] : common.items())
    if (!resolved.contains(key)) resolved[key] = value;
  if (!overrides.is_null() && !overrides.is_object()) throw ParamError("parameters must be a JSON object");
  if (overrides.is_null()) return resolved;
  for (const auto& [key, value] : overrides.items()) {
    if (!resolved.contains(key)) {
      std::string known;
      for (const auto& item : resolved.items()) known += (known.empty() ? "" : ", ") + item.key();
      throw ParamError("algorithm '" + name + "' has no parameter '" + key + "' (known: " + known + ")");
    }
    if (value.is_number_float() && !std::isfinite(value.get<double>()))
      throw ParamError("parameter '" + key + "' of '" + name + "' must be a finite number, got " +
                       std::to_string(value.get<double>()));
    if (!same_kind(value, resolved[key]))
      throw ParamError("parameter '" + key + "' of '" + name + "' expects a value like " + resolved[key].dump() +
                       ", got " + value.dump());
    // Keep a float default a float, so that the solution file prints the same type.
    resolved[key] = resolved[key].is_number_float() ? nlohmann::json(value.get<double>()) : value;
  }
  return resolved;
}
}  // namespace

PlanResult plan_guards(const std::string& name, const PlannerInput& input) {
  return plan_guards(*make_planner(name), name, input);
}

PlanResult plan_guards(const GuardPlanner& planner, const std::string& name, const PlannerInput& input) {
  PlanResult result;
  // What plan_guards itself reads (reduce, area_tolerance): the resolved params, or for a planner
  // that takes its params as given (an external command) the common defaults.
  Params harness;
  if (planner.passes_params_through()) {
    if (!input.params.is_null() && !input.params.is_object()) throw ParamError("parameters must be a JSON object");
    result.params = input.params.is_null() ? Params::object() : input.params;
    harness = common_params();
  } else {
    result.params = resolve_against(planner.default_params(), name, input.params);
    check_resolved(planner, result.params);
    harness = result.params;
  }
  PlannerInput resolved{input.workspace, input.index, input.range, result.params, input.seed};
  const double tolerance = harness["area_tolerance"].get<double>();
  // Length and area bounds relative to the map (geometry/free_space/workspace.hpp, README).
  double diagonal = input.workspace.diagonal;
  if (!(diagonal > 0)) {  // a workspace not built by make_workspace: its own bounding box
    geometry::BBox box;
    for (const auto& polygon : input.workspace.polygons)
      for (const auto& p : polygon.outer) box.add(p);
    diagonal = box.empty() ? 0.0 : std::hypot(box.width(), box.height());
  }
  geometry::check_range("--range", input.range.range, diagonal, true);
  geometry::check_area_tolerance("--param area_tolerance", tolerance, input.workspace.area);

  nlohmann::json timing = nlohmann::json::object();
  auto start = std::chrono::steady_clock::now();
  Placement planned = planner.place(resolved);
  timing["planner"] = seconds_since(start);
  result.placement.guards = std::move(planned.guards);
  result.placement.stats["planner"] = std::move(planned.stats);
  result.placement.stats["guards_planned"] = result.placement.guards.size();

  if (harness["reduce"].get<bool>()) {
    ReduceOptions options;
    options.area_tolerance = tolerance;
    options.rule0 = harness["reduce_rule0"].get<bool>();
    options.passes = harness["reduce_passes"].get<int>();
    if (options.passes < 1) throw ParamError("reduce_passes must be at least 1");
    try {
      options.uncovered = parse_reduce_uncovered(harness["reduce_uncovered"].get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw ParamError(e.what());
    }
    start = std::chrono::steady_clock::now();
    auto reduced = reduce_guards(input.workspace, input.index, input.range, result.placement.guards, options);
    timing["reduce"] = seconds_since(start);
    result.placement.guards = std::move(reduced.guards);
    result.placement.stats["reduce"] = std::move(reduced.stats);
  }

  // The source of truth (ALGORITHMS.md §1, "check coverage independently at the end").
  start = std::chrono::steady_clock::now();
  result.coverage =
      geometry::verify_coverage(input.workspace, input.index, result.placement.guards, input.range, tolerance);
  timing["verify"] = seconds_since(start);
  result.placement.stats["guards"] = result.placement.guards.size();
  result.placement.stats["timing_s"] = timing;
  if (!result.coverage.complete()) {
    std::ostringstream message;
    message.precision(10);
    message << "algorithm '" << name << "' left " << result.coverage.uncovered_pieces.size()
            << " uncovered pieces, uncovered area " << result.coverage.uncovered_area << " m^2 of "
            << result.coverage.workspace_area << " m^2 (seed " << input.seed << ", "
            << result.placement.guards.size() << " guards)";
    throw PlannerError(message.str(), result.placement.stats);
  }
  return result;
}

}  // namespace vigil::planners
