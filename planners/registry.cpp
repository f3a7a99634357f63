#include "planners/registry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "common/clock.hpp"
#include "common/range_json.hpp"
#include "planners/bp/bp.hpp"
#include "planners/cpp/cpp.hpp"
#include "planners/greedy/greedy.hpp"
#include "planners/rds/rds.hpp"
#include "planners/reduce/reduce.hpp"
#include "planners/robust/robust.hpp"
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

ParamSpecs common_param_specs() {
  return {
      {.name = "reduce",
       .default_value = false,
       .doc = "Part IV guard reduction afterwards (§4.3; CPP-opt, RDS-opt; ALGORITHMS.md §6.8)"},
      {.name = "reduce_rule0",
       .default_value = false,
       .doc = "Part IV option, not in the paper: drop fully redundant pairs first"},
      {.name = "reduce_passes",
       .default_value = 1,
       .min = 1,
       .max = 100,
       .doc = "Part IV passes; more than 1 is not in the paper"},
      {.name = "reduce_uncovered",
       .default_value = "unpaired",
       .choices = {"unpaired", "others"},
       .doc = "Part IV's U: W minus the unpaired guards' views (step 4, literal), or minus what every other current "
              "guard sees (the sentence before the procedure); README 'Readings of §4.3'"},
      {.name = "area_tolerance",
       .default_value = geometry::kDefaultAreaTolerance,
       .min = 0,
       .doc = "epsilon_A in m^2: uncovered pieces below it count as covered, in the planners and the verification; at "
              "most max(1e-6 m^2, 1e-4 of the area of W)"},
      {.name = "robust_sigma",
       .default_value = 0.0,
       .min = 0,
       .max = 10,
       .doc = "robust placement, not in the paper (issue 12 §4): per-axis SD in m of the guard position error to plan "
              "against, 0 = off; plan and verify at d' = d - robust_k sigma / cos(pi/k); Table 7's sigma_a = 14, "
              "sigma_r = 8 cm give sigma = sqrt(0.14^2 + 0.08^2) = 0.1612"},
      {.name = "robust_k",
       .default_value = kRobustK,
       .min = 0,
       .max = 10,
       .doc = "robust placement: the margin in units of robust_sigma, measured so that Table 7's procedure keeps >= "
              "99.99 % coverage (README 'Robust placement')"},
      {.name = "robust_views",
       .default_value = 0,
       .min = 0,
       .max = 64,
       .doc = "robust to occlusion, not in the paper (issue 12 §4; needs robust_sigma > 0): J ring points per guard; "
              "after the plan and Part IV, guards are added until the robust views R(g) (what g sees from its centre "
              "and from every ring point) cover W; 0 = off (README 'Robust placement')"},
      {.name = "robust_k_views",
       .default_value = kRobustKViews,
       .min = 0,
       .max = 10,
       .doc = "robust to occlusion: the ring's radius r in units of robust_sigma"},
      {.name = "robust_views_range",
       .default_value = "nominal",
       .choices = {"nominal", "planned"},
       .doc = "robust to occlusion: the range the ring points see at, the nominal d (the shrink already buys the range "
              "margin) or the planned d' (the range margin taken twice)"},
      {.name = "robust_views_prune",
       .default_value = true,
       .doc = "robust to occlusion: afterwards drop every guard whose robust view the others' robust views cover"},
  };
}

Params common_params() { return defaults_of(common_param_specs()); }

ParamSpecs all_param_specs(const GuardPlanner& planner) {
  ParamSpecs specs = planner.param_specs();
  for (const ParamSpec& common : common_param_specs()) {
    bool declared = false;
    for (const ParamSpec& own : specs) declared = declared || own.name == common.name;
    if (!declared) specs.push_back(common);
  }
  return specs;
}

namespace {
Params resolve_against(const ParamSpecs& specs, const std::string& name, const Params& overrides);

// The one check across common parameters: the ring of robust_views has radius robust_k_views *
// robust_sigma, so it needs a sigma (a ring of radius 0 would add nothing but time).
void check_robust_views(const Params& resolved) {
  const int views = resolved.value("robust_views", 0);
  if (views > 0 && !(resolved.value("robust_sigma", 0.0) > 0))
    throw ParamError("robust_views " + std::to_string(views) +
                     " needs robust_sigma > 0 (the ring's radius is robust_k_views times robust_sigma)");
}
}  // namespace

Params resolve_params(const std::string& name, const Params& overrides) {
  const auto planner = make_planner(name);
  Params resolved = resolve_against(all_param_specs(*planner), name, overrides);
  planner->check_params(resolved);
  check_robust_views(resolved);
  return resolved;
}

namespace {
Params resolve_against(const ParamSpecs& specs, const std::string& name, const Params& overrides) {
  Params resolved = defaults_of(specs);
  if (!overrides.is_null() && !overrides.is_object()) throw ParamError("parameters must be a JSON object");
  if (overrides.is_null()) return resolved;
  for (const auto& [key, value] : overrides.items()) {
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) {
      std::string known;
      for (const ParamSpec& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      throw ParamError("algorithm '" + name + "' has no parameter '" + key + "' (known: " + known + ")");
    }
    if (value.is_number_float() && !std::isfinite(value.get<double>()))
      throw ParamError("parameter '" + key + "' of '" + name + "' must be a finite number, got " +
                       std::to_string(value.get<double>()));
    if (!same_kind(value, spec->default_value))
      throw ParamError("parameter '" + key + "' of '" + name + "' expects " + type_name(*spec) + " (like " +
                       spec->default_value.dump() + "), got " + value.dump());
    // Keep a float default a float, so that the solution file prints the same type.
    const nlohmann::json v = spec->default_value.is_number_float() ? nlohmann::json(value.get<double>()) : value;
    try {
      check_value(*spec, v);
    } catch (const ParamError& e) {
      throw ParamError("parameter '" + key + "' of '" + name + "': " + e.what());
    }
    resolved[key] = v;
  }
  return resolved;
}

// A table cell: | and newlines would break the row.
std::string cell(std::string text) {
  for (char& c : text)
    if (c == '|' || c == '\n') c = ' ';
  return text;
}

std::string default_text(const ParamSpec& spec) {
  if (spec.default_value.is_number_float()) {
    std::ostringstream out;
    out.precision(12);
    out << spec.default_value.get<double>();
    return out.str();
  }
  return spec.default_value.dump();
}
}  // namespace

std::string params_markdown() {
  std::ostringstream out;
  out << "| planner | parameter | type and values | default | meaning |\n|---|---|---|---|---|\n";
  for (const ParamSpec& s : common_param_specs())
    out << "| all | `" << s.name << "` | " << cell(value_domain(s)) << " | `" << default_text(s) << "` | "
        << cell(s.doc) << " |\n";
  for (const auto& name : planner_names()) {
    const auto planner = make_planner(name);
    for (const ParamSpec& s : planner->param_specs())
      out << "| " << name << " | `" << s.name << "` | " << cell(value_domain(s)) << " | `" << default_text(s)
          << "` | " << cell(s.doc) << " |\n";
  }
  return out.str();
}

std::string params_help() {
  std::ostringstream out;
  out << "Planner parameters (--param NAME=VALUE; configs: an algorithm's \"params\"):\n";
  const auto block = [&out](const std::string& who, const ParamSpecs& specs) {
    out << "  " << who << ":\n";
    for (const ParamSpec& s : specs)
      out << "    " << s.name << " = " << default_text(s) << "  (" << value_domain(s) << ")  " << s.doc << "\n";
  };
  block("every planner", common_param_specs());
  for (const auto& name : planner_names()) block(name, make_planner(name)->param_specs());
  return out.str();
}

double robust_range(const geometry::RangeModel& range, double sigma, double k) {
  if (!(sigma >= 0) || !(k >= 0)) throw ParamError("robust_sigma and robust_k must be >= 0");
  if (sigma == 0 || range.unlimited()) return range.range;
  // The k-gon of radius d' moved by delta lies inside the k-gon of radius d around the old centre
  // when |delta| <= (d - d') cos(pi / k), the inradius of the difference: the paper's remark on
  // Table 8, "the accuracy can be considered in the requested visibility range and a solution of
  // the sensor placement problem can be found for such reduced visibility range" (Sect. 5.1).
  const double planned = range.range - k * sigma / std::cos(M_PI / range.disk_vertices);
  if (!(planned > 0)) {
    std::ostringstream message;
    message.precision(6);
    message << "robust_sigma " << sigma << " m with robust_k " << k << " shrinks the range " << range.range
            << " m to " << planned << " m, which is not positive";
    throw ParamError(message.str());
  }
  return planned;
}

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
    result.params = resolve_against(all_param_specs(planner), name, input.params);
    planner.check_params(result.params);
    harness = result.params;
  }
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
  // Robust placement: everything below (planner, Part IV, verification) sees the shrunk range.
  const double sigma = harness.value("robust_sigma", 0.0), k = harness.value("robust_k", kRobustK);
  geometry::RangeModel range = input.range;
  range.range = robust_range(input.range, sigma, k);
  result.planned_range = range;
  // The job's memo, or one for this call: the planner's own check, Part IV's and the final one
  // below reuse each other's union when they check the same guards (geometry::CoverageMemo).
  geometry::CoverageMemo own_memo;
  geometry::CoverageMemo& memo = input.coverage_memo ? *input.coverage_memo : own_memo;
  PlannerInput resolved{input.workspace, input.index, range, result.params, input.seed, &memo};
  if (sigma > 0) geometry::check_range("--param robust_sigma (the shrunk range)", range.range, diagonal, true);
  geometry::check_area_tolerance("--param area_tolerance", tolerance, input.workspace.area);
  check_robust_views(harness);
  const int views = harness.value("robust_views", 0);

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
    options.coverage_memo = &memo;
    try {
      options.uncovered = parse_reduce_uncovered(harness["reduce_uncovered"].get<std::string>());
    } catch (const std::invalid_argument& e) {
      throw ParamError(e.what());
    }
    start = std::chrono::steady_clock::now();
    auto reduced = reduce_guards(input.workspace, input.index, range, result.placement.guards, options);
    timing["reduce"] = seconds_since(start);
    result.placement.guards = std::move(reduced.guards);
    result.placement.stats["reduce"] = std::move(reduced.stats);
  }

  // Robust to occlusion (planners/robust): after Part IV, which decides on plain views and would
  // undo what this adds. Not in the paper, which only shrinks the range (its remark under Table 8).
  nlohmann::json robust_views = nullptr;
  if (views > 0) {
    RobustViewOptions options;
    options.views = views;
    options.radius = harness.value("robust_k_views", kRobustKViews) * sigma;
    options.centre_range = range;
    options.ring_range = harness.value("robust_views_range", std::string("nominal")) == "planned" ? range : input.range;
    start = std::chrono::steady_clock::now();
    auto cover = cover_robustly(input.workspace, input.index, result.placement.guards, options, tolerance, input.seed,
                                harness.value("robust_views_prune", true));
    timing["robust"] = seconds_since(start);
    result.placement.guards = std::move(cover.guards);
    robust_views = {{"views", views},
                    {"radius", options.radius},
                    {"ring_range", range_to_json(options.ring_range.range)},
                    {"guards_added", cover.added},
                    {"guards_pruned", cover.pruned},
                    {"prune_fallback", cover.prune_fallback},
                    {"uncovered_before", cover.uncovered_before},
                    {"uncovered_after", cover.uncovered_after},
                    {"stopped", cover.stopped},
                    {"work", std::move(cover.stats)}};
  }

  // The source of truth (ALGORITHMS.md §1, "check coverage independently at the end"): an exact
  // check of exactly these guards, which the memo answers only when the planner or Part IV ran
  // this very check last (same guards, W, range and ε_A).
  start = std::chrono::steady_clock::now();
  result.coverage = memo.verify(input.workspace, input.index, result.placement.guards, range, tolerance);
  timing["verify"] = seconds_since(start);
  result.placement.stats["guards"] = result.placement.guards.size();
  if (sigma > 0) {
    // Coverage is verified at d' <= d, so it is complete at d too (visibility within d' implies within d).
    result.placement.stats["robust"] = {{"sigma", sigma},
                                        {"k", k},
                                        {"range", range_to_json(input.range.range)},
                                        {"planned_range", range_to_json(range.range)}};
    if (views > 0) result.placement.stats["robust"]["views"] = std::move(robust_views);
  }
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
