#include "experiments/pipeline/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/input_error.hpp"
#include "distance/guard_distances.hpp"
#include "distance/tour.hpp"
#include "geometry/map/map_source.hpp"
#include "planners/registry.hpp"

namespace vigil::experiments {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json range_json(double range) { return std::isinf(range) ? nlohmann::json("inf") : nlohmann::json(range); }

}  // namespace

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
  env.workspace = geometry::make_workspace(map, free_space);
  env.load_s = seconds_since(start);
  start = std::chrono::steady_clock::now();
  env.index = std::make_unique<geometry::VisibilityIndex>(env.workspace.polygons);
  env.index_s = seconds_since(start);
  return env;
}

nlohmann::json place_guards(const Environment& env, const PlacementSpec& spec) {
  const auto start = std::chrono::steady_clock::now();
  const auto result = planners::plan_guards(spec.algorithm, {env.workspace, *env.index, spec.range, spec.overrides, spec.seed});
  const double plan_s = seconds_since(start);
  nlohmann::json guards = nlohmann::json::array();
  for (const auto& g : result.placement.guards) guards.push_back({g.x, g.y});
  return {{"map", env.map_spec},
          {"workspace",
           {{"relevance", env.free_space.relevance}, {"robot_radius", env.free_space.robot_radius}, {"area", env.workspace.area}}},
          {"range", range_json(spec.range.range)},
          {"disk_vertices", spec.range.disk_vertices},
          {"algorithm", spec.algorithm},
          {"params", result.params},
          {"seed", spec.seed},
          {"guards", guards},
          {"coverage",
           {{"covered_fraction", result.coverage.covered_fraction}, {"uncovered_area", result.coverage.uncovered_area}}},
          {"stats", result.placement.stats},
          {"timing_s", {{"load", env.load_s}, {"visibility_index", env.index_s}, {"plan", plan_s}}},
          {"version", version()}};
}

std::vector<geometry::Point> solution_guards(const nlohmann::json& solution, const std::string& source) {
  if (!solution.is_object() || !solution.contains("guards"))
    throw InputError(source, 0, "expected an object with key \"guards\"");
  const auto& guards = solution["guards"];
  if (!guards.is_array()) throw InputError(source, 0, "\"guards\" must be an array of [x, y] pairs");
  std::vector<geometry::Point> points;
  points.reserve(guards.size());
  for (std::size_t i = 0; i < guards.size(); ++i) {
    const auto& g = guards[i];
    if (!g.is_array() || g.size() != 2 || !g[0].is_number() || !g[1].is_number())
      throw InputError(source, 0, "guards[" + std::to_string(i) + "] must be a pair of numbers [x, y]");
    const geometry::Point p{g[0].get<double>(), g[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError(source, 0, "guards[" + std::to_string(i) + "] is not finite");
    points.push_back(p);
  }
  return points;
}

void add_tour(nlohmann::json& solution, const Environment& env, const TourSpec& spec) {
  auto guards = solution_guards(solution, "solution");
  for (std::size_t g = 0; g < guards.size(); ++g)
    if (const auto snapped = env.index->snap_into(guards[g]))
      guards[g] = *snapped;  // within 1 nm of W: in W (VisibilityIndex::snap_into)
    else
      throw std::invalid_argument("guards[" + std::to_string(g) + "] lies outside the workspace of " + env.map_spec);
  const bool sparse = sparse_tour(spec.sparse, guards.size());
  const distance::GuardDistances distances(env.index->mesh(), guards, {spec.tangent_pruning},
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
                      {"path", path}};
  if (sparse)
    solution["tour"]["sparse"] = {{"candidate_edges", tour.sparse.candidate_edges},
                                  {"certified_lists", tour.sparse.certified_lists},
                                  {"distance_evaluations", tour.sparse.distance_evaluations},
                                  {"cache_hits", tour.sparse.cache_hits}};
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
