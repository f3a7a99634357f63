#include "experiments/pipeline/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/clock.hpp"
#include "common/input_error.hpp"
#include "common/range_json.hpp"
#include "distance/guard_distances.hpp"
#include "experiments/external/child_process.hpp"
#include "distance/tour.hpp"
#include "distance/tour_check.hpp"
#include "geometry/map/map_source.hpp"
#include "planners/registry.hpp"
#include "planners/repair/repair.hpp"

namespace vigil::experiments {

const char* version() { return VIGIL_VERSION; }

Environment load_environment(const std::string& map_spec, const std::filesystem::path& maps_dir,
                             const geometry::FreeSpaceOptions& free_space) {
  Environment env;
  env.map_spec = map_spec;
  env.free_space = free_space;
  auto start = std::chrono::steady_clock::now();
  geometry::LoadReport report;
  const auto map = geometry::resolve_map(map_spec, maps_dir, &report);
  env.warnings = report.warnings;
  if (map_spec.rfind("generated:", 0) != 0) {
    std::filesystem::path file(map_spec);
    if (!maps_dir.empty() && file.is_relative()) file = maps_dir / file;
    env.map_file = std::filesystem::absolute(file).lexically_normal().string();
  }
  env.workspace = geometry::make_workspace(map, free_space);
  env.load_s = seconds_since(start);
  start = std::chrono::steady_clock::now();
  env.index = std::make_unique<geometry::VisibilityIndex>(env.workspace.polygons);
  if (free_space.relevance > 0) {
    env.raw_workspace = std::make_unique<geometry::Workspace>(
        geometry::make_workspace(map, {.relevance = 0.0, .robot_radius = free_space.robot_radius, .inside_filter = false}));
    env.raw_index = std::make_unique<geometry::VisibilityIndex>(env.raw_workspace->polygons);
  }
  env.index_s = seconds_since(start);
  return env;
}

namespace {

// An external planner through the same plan_guards as every built-in one: the same verifier at
// the same place. Its incomplete coverage becomes an ExternalPlannerError like its other failures.
planners::PlanResult plan_external(const Environment& env, const PlacementSpec& spec, std::string& log) {
  const external::ExternalPlanner planner(*spec.command, {env.map_spec, env.map_file}, env.free_space);
  const planners::PlannerInput input{env.workspace, *env.index, spec.range, spec.overrides, spec.seed};
  try {
    auto result = planners::plan_guards(planner, "external", input);
    log = planner.last_log();
    return result;
  } catch (const external::ExternalPlannerError&) {
    throw;
  } catch (const planners::PlannerError& e) {  // only the verification throws this
    const auto& err = planner.last_log();
    throw external::ExternalPlannerError(
        "external_coverage",
        "external planner `" + external::command_text(spec.command->argv) + "`: " + e.what() +
            (err.empty() ? "" : "; standard error ends: " + process::last_lines(err)),
        err, e.stats);
  }
}

}  // namespace

nlohmann::json place_guards(const Environment& env, const PlacementSpec& spec) {
  const auto start = std::chrono::steady_clock::now();
  std::string log;
  // One memo for the job's verifications: the planner's, Part IV's and the final check in W, the
  // raw-map check and the repair in the raw W (geometry::CoverageMemo reuses only identical ones).
  geometry::CoverageMemo memo;
  const auto result =
      spec.command ? plan_external(env, spec, log)
                   : planners::plan_guards(spec.algorithm,
                                           {env.workspace, *env.index, spec.range, spec.overrides, spec.seed, &memo});
  const double plan_s = seconds_since(start);
  std::vector<geometry::Point> final_guards = result.placement.guards;
  // "coverage" describes "guards" in the W the tour runs in: the planner's own verification in
  // the filtered W, or, after a repair, the repaired set's in the raw W.
  nlohmann::json coverage = {{"covered_fraction", result.coverage.covered_fraction},
                             {"uncovered_area", result.coverage.uncovered_area},
                             {"workspace", "planned"}};
  // Robust placement (planners/registry.hpp robust_range): verified at the shrunk range d' (and
  // so complete at the solution's "range" d too); the record says both.
  if (result.planned_range.range != spec.range.range) coverage["range"] = range_to_json(result.planned_range.range);
  nlohmann::json raw_map = nullptr;
  double raw_s = 0;
  if (env.filtered()) {
    const auto raw_start = std::chrono::steady_clock::now();
    const double tol = result.params.value("area_tolerance", geometry::kDefaultAreaTolerance);
    const auto planned = planners::raw_coverage(env.raw(), env.raw_visibility(), final_guards, spec.range, tol, &memo);
    raw_map = {{"area", env.raw().area},
               {"repaired", spec.repair},
               {"planned", planned.to_json()}};
    planners::RawCoverage final_coverage = planned;  // without a repair, the guards are the planned ones
    if (spec.repair) {
      const auto repair =
          planners::repair_coverage(env.raw(), env.raw_visibility(), final_guards, spec.range, spec.seed, tol, &memo);
      final_guards = repair.guards;
      raw_map["guards_planned"] = result.placement.guards.size();
      raw_map["guards_moved"] = repair.moved;
      raw_map["max_move"] = repair.max_move;
      raw_map["guards_repair"] = repair.added;
      raw_map["repair_stats"] = repair.stats;
      final_coverage = repair.coverage;  // its own final verification, not a second union
    }
    raw_map["coverage"] = final_coverage.to_json();
    if (spec.repair)
      coverage = {{"covered_fraction", final_coverage.covered_fraction},
                  {"uncovered_area", final_coverage.uncovered_area},
                  {"workspace", "raw"}};
    raw_s = seconds_since(raw_start);
  }
  Solution solution;
  solution.map = env.map_spec;
  solution.workspace = SolutionWorkspace{env.free_space, env.workspace.area, spec.repair && env.filtered()};
  solution.range = spec.range;
  solution.algorithm = spec.algorithm;
  solution.params = result.params;
  solution.seed = spec.seed;
  solution.guards = final_guards;
  solution.rest = {{"coverage", coverage},
                   {"stats", result.placement.stats},
                   {"timing_s", {{"load", env.load_s}, {"visibility_index", env.index_s}, {"plan", plan_s}}},
                   {"version", version()}};
  if (env.filtered()) {
    solution.rest["raw_map"] = raw_map;
    solution.rest["timing_s"]["raw_map"] = raw_s;
  }
  if (spec.command) {
    solution.rest["command"] = spec.command->argv;
    solution.rest["log"] = log;
  }
  return to_json(solution);
}

std::vector<geometry::Point> solution_guards(const nlohmann::json& solution, const std::string& source) {
  return solution_from_json(solution, source).guards;
}

bool repaired(const Solution& solution) { return solution.workspace && solution.workspace->repair; }

void add_tour(nlohmann::json& solution, const Environment& env, const TourSpec& spec) {
  const auto typed = solution_from_json(solution, "solution");
  auto guards = typed.guards;
  const bool raw = repaired(typed) && env.filtered();
  const geometry::VisibilityIndex& index = raw ? env.raw_visibility() : *env.index;
  for (std::size_t g = 0; g < guards.size(); ++g)
    if (const auto snapped = index.snap_into(guards[g]))
      guards[g] = *snapped;  // within 1 nm of W: in W (VisibilityIndex::snap_into)
    else
      throw std::invalid_argument("guards[" + std::to_string(g) + "] lies outside the " +
                                  (raw ? "raw workspace" : "workspace") + " of " + env.map_spec);
  const bool sparse = sparse_tour(spec.sparse, guards.size());
  const distance::GuardDistances distances(index.mesh(), guards, {spec.tangent_pruning},
                                           sparse ? distance::DistanceStorage::on_demand : distance::DistanceStorage::dense);
  const auto tour = distance::inspection_tour(distances, spec.lk);
  const auto check_start = std::chrono::steady_clock::now();
  if (const std::string problem = distance::check_tour(distances, tour); !problem.empty())
    throw std::logic_error("the tour failed its check in W: " + problem);  // a bug of ours: exit 3
  const double check_s = seconds_since(check_start);
  nlohmann::json path = nlohmann::json::array();
  for (const auto& p : tour.path) path.push_back({p.x, p.y});
  solution["tour"] = {{"order", tour.order},
                      {"length", tour.length},
                      {"lower_bound", tour.lower_bound},
                      {"lower_bound_kind", tour.lower_bound_kind},
                      {"distances", sparse ? "sparse" : "dense"},
                      {"exact", tour.exact},
                      {"tsp_seed", spec.lk.seed},
                      {"roadmap_nodes", distances.nodes().size()},
                      {"roadmap_edges", distances.roadmap_edges()},
                      {"path", path},
                      {"workspace", raw ? "raw" : "planned"}};
  if (sparse)
    solution["tour"]["sparse"] = {{"candidate_edges", tour.sparse.candidate_edges},
                                  {"certified_lists", tour.sparse.certified_lists},
                                  {"distance_evaluations", tour.sparse.distance_evaluations},
                                  {"cache_hits", tour.sparse.cache_hits}};
  if (env.filtered()) {
    const auto check = distance::check_tour_in(env.raw(), env.raw_visibility().mesh(), tour.path, guards, tour.order);
    if (!solution.contains("raw_map") || !solution["raw_map"].is_object()) solution["raw_map"] = nlohmann::json::object();
    solution["raw_map"]["tour"] = check.to_json();
  }
  if (!solution.contains("timing_s") || !solution["timing_s"].is_object()) solution["timing_s"] = nlohmann::json::object();
  const auto& t = distances.timings();
  solution["timing_s"]["tour"] = {{"roadmap", t.roadmap_s},
                                  {"dijkstra", t.dijkstra_s},
                                  {"guard_visibility", t.guards_s},
                                  {"distance_matrix", t.matrix_s},
                                  {"tsp", tour.solve_seconds},
                                  {"check", check_s},
                                  {"total", t.total() + tour.solve_seconds + check_s}};
  if (sparse) {
    solution["timing_s"]["tour"]["candidates"] = tour.sparse.candidates_s;
    solution["timing_s"]["tour"]["bound"] = tour.sparse.bound_s;
  }
}

bool sparse_tour(SparseMode mode, std::size_t guards) {
  return mode == SparseMode::on ||
         (mode == SparseMode::automatic && guards > static_cast<std::size_t>(kSparseTourThreshold));
}

nlohmann::json without_timings(nlohmann::json solution) {
  if (solution.is_object()) {
    solution.erase("timing_s");
    for (auto& [key, value] : solution.items()) value = without_timings(value);
  } else if (solution.is_array()) {
    for (auto& value : solution) value = without_timings(value);
  }
  return solution;
}

}  // namespace vigil::experiments
