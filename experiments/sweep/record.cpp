#include "experiments/sweep/record.hpp"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <new>

#include "common/clock.hpp"
#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "common/range_json.hpp"
#include "experiments/disturbance/disturbance.hpp"
#include "geometry/map/map_source.hpp"
#include "planners/registry.hpp"

namespace vigil::sweep {

namespace {

using json = nlohmann::json;
using experiments::PositionDisturbance;
using experiments::RecordTour;

json map_properties(const geometry::Map& map, const geometry::LoadReport& report, const geometry::Workspace& w) {
  const auto info = geometry::map_info(map, report);
  int w_vertices = 0, w_holes = 0;
  for (const auto& p : w.polygons) {
    w_vertices += static_cast<int>(p.outer.size());
    w_holes += static_cast<int>(p.holes.size());
    for (const auto& h : p.holes) w_vertices += static_cast<int>(h.size());
  }
  // Table 2's columns (width, height, holes, vertices as read) and those of W after the polygon
  // filter (Table 2's "reduced vertices").
  return {{"width", info.width},
          {"height", info.height},
          {"holes", info.holes},
          {"vertices", info.raw_vertices},
          {"vertices_cleaned", info.vertices},
          {"free_area", info.free_area},
          {"workspace_vertices", w_vertices},
          {"workspace_holes", w_holes},
          {"workspace_parts", w.polygons.size()},
          {"workspace_area", w.area}};
}

void write_solution(const std::filesystem::path& out_dir, const std::string& name, const json& solution) {
  const auto dir = out_dir / "solutions";
  std::filesystem::create_directories(dir);
  write_output_file(dir / name, solution.dump(1) + "\n");  // a reader never sees half a file
}

}  // namespace

namespace {
// A failed record with the stage the job was in and the time it took to fail.
JobRecord failed(const SweepConfig& config, const Job& job, const std::string& kind, const std::string& message,
                 const char* stage, json timing, Clock::time_point start) {
  JobRecord record = failed_record(config, job, kind, message);
  record.error_stage = stage;
  timing["total"] = seconds_since(start);
  record.timing = timing;
  return record;
}
}  // namespace

const EnvironmentCache::Entry& EnvironmentCache::get(std::size_t map, bool* loaded) {
  const auto it = entries_.find(map);
  if (loaded) *loaded = it == entries_.end();
  if (it != entries_.end()) return it->second;
  const auto& spec = config_.maps.at(map).spec;
  Entry entry{experiments::load_environment(spec, maps_dir_, config_.workspace), json()};
  geometry::LoadReport report;
  const auto raw = geometry::resolve_map(spec, maps_dir_, &report);
  entry.properties = map_properties(raw, report, entry.env.workspace);
  return entries_.emplace(map, std::move(entry)).first->second;
}

namespace {
// The fields every record has, "ok" or "failed".
JobRecord record_header(const SweepConfig& config, const Job& job) {
  const auto& m = config.maps.at(job.map);
  const auto& a = config.algorithms.at(job.algorithm);
  JobRecord record;
  record.job = job.id;
  record.map = m.spec;
  record.map_label = m.label;
  record.range = job.range;
  record.disk_vertices = config.disk_vertices;
  record.algorithm = a.label;
  record.planner = a.planner;
  try {
    record.params = a.command ? job.overrides : planners::resolve_params(a.planner, job.overrides);
  } catch (const std::exception&) {
    record.params = job.overrides;  // validated with the config; kept as given if the registry changed
  }
  record.seed = job.seed;
  record.ok = true;
  if (a.command) record.command = a.command->argv;  // planners/EXTERNAL.md
  return record;
}
}  // namespace

JobRecord failed_record(const SweepConfig& config, const Job& job, const std::string& kind, const std::string& message) {
  JobRecord record = record_header(config, job);
  record.ok = false;
  record.error_kind = kind;
  record.error = message;
  return record;
}

JobRecord run_job(const SweepConfig& config, const Job& job, EnvironmentCache& cache, const std::filesystem::path& out_dir) {
  const auto start = Clock::now();
  const char* stage = "load";
  json timing = json::object();
  try {
    bool loaded = false;
    const auto& entry = cache.get(job.map, &loaded);
    const auto& env = entry.env;
    timing["load"] = env.load_s;
    timing["visibility_index"] = env.index_s;
    timing["map_loaded_by_this_job"] = loaded;

    stage = "plan";
    experiments::PlacementSpec spec;
    spec.algorithm = config.algorithms.at(job.algorithm).planner;
    spec.command = config.algorithms.at(job.algorithm).command;
    spec.range = {job.range, config.disk_vertices};
    spec.overrides = job.overrides;
    spec.seed = job.seed;
    spec.repair = config.repair;
    auto t = Clock::now();
    json solution = experiments::place_guards(env, spec);
    timing["plan"] = seconds_since(t);

    stage = "tour";
    experiments::TourSpec tour_spec;
    tour_spec.lk = config.tsp.lk();
    tour_spec.tangent_pruning = config.tsp.tangent_pruning;
    t = Clock::now();
    experiments::add_tour(solution, env, tour_spec);
    timing["tour"] = seconds_since(t);

    stage = "disturbance";
    t = Clock::now();
    const auto typed = experiments::solution_from_json(solution, job.id);
    const auto& guards = typed.guards;
    // Position noise and range cuts act on the W the plan holds in: the raw one after a repair.
    const bool raw = experiments::repaired(typed);
    const auto& workspace = raw ? env.raw() : env.workspace;
    const auto& index = raw ? env.raw_visibility() : *env.index;
    JobRecord record = record_header(config, job);
    if (config.disturbance.position_applies(job.range))
      for (std::size_t s = 0; s < config.disturbance.position.size(); ++s) {
        const auto& settings = config.disturbance.position[s];
        const auto r = disturbance::position_disturbance(workspace, index, guards, spec.range, settings,
                                                         job.seed, s);
        record.position.push_back(PositionDisturbance{.sigma_a = settings.sigma_a,
                                                      .sigma_r = settings.sigma_r,
                                                      .mode = disturbance::to_string(settings.mode),
                                                      .outside = disturbance::to_string(settings.outside),
                                                      .repetitions = settings.repetitions,
                                                      .coverage_pct = r.coverage_pct,
                                                      .coverage_pct_mean = r.coverage_pct_mean,
                                                      .coverage_pct_sd = r.coverage_pct_sd,
                                                      .coverage_pct_min = r.coverage_pct_min,
                                                      .outside_w = r.outside_w,
                                                      .moved_into_w = r.moved_into_w,
                                                      .dropped = r.dropped});
      }
    if (const auto* fractions = config.disturbance.fractions_for(job.range))
      for (const double f : *fractions) {
        const auto r = disturbance::range_reduction(workspace, index, guards, spec.range, f);
        record.range_reduction.push_back({r.fraction, r.range, r.coverage_pct});
      }
    timing["disturbance"] = seconds_since(t);

    record.params = solution["params"];
    record.guards = static_cast<int>(guards.size());
    record.coverage = solution["coverage"];
    if (solution.contains("raw_map")) {  // the plan checked in the map as given (issue 10 §1)
      record.raw_map = solution["raw_map"];
      record.raw_map.erase("repair_stats");
    }
    const auto& tour = solution["tour"];
    record.tour = RecordTour{.length = tour["length"].get<double>(),
                             .lower_bound = tour["lower_bound"].get<double>(),
                             .lower_bound_kind = tour["lower_bound_kind"].get<std::string>(),
                             .distances = tour["distances"].get<std::string>(),
                             .exact = tour["exact"].get<bool>(),
                             .tsp_seed = tour["tsp_seed"].get<std::uint64_t>(),
                             .roadmap_nodes = tour["roadmap_nodes"].get<std::uint64_t>(),
                             .roadmap_edges = tour["roadmap_edges"].get<std::uint64_t>()};
    record.map_properties = entry.properties;
    record.stats = solution["stats"];
    if (solution.contains("log")) record.log = solution["log"];  // an external planner's stderr
    if (config.keep_solutions) {
      const auto name = solution_file_name(job.id);
      stage = "solution";
      write_solution(out_dir, name, solution);
      record.solution_file = "solutions/" + name;
    }
    timing["total"] = seconds_since(start);
    record.timing = timing;
    return record;
  } catch (const external::ExternalPlannerError& e) {  // planners/EXTERNAL.md, "Failures"
    auto record = failed(config, job, e.kind, e.what(), stage, timing, start);
    record.error_stats = e.stats;
    record.log = e.log;
    return record;
  } catch (const planners::PlannerError& e) {
    auto record = failed(config, job, "planner", e.what(), stage, timing, start);
    record.error_stats = e.stats;
    return record;
  } catch (const planners::ParamError& e) {
    return failed(config, job, "params", e.what(), stage, timing, start);
  } catch (const InputError& e) {
    return failed(config, job, "input", e.what(), stage, timing, start);
  } catch (const std::invalid_argument& e) {
    return failed(config, job, "invalid_argument", e.what(), stage, timing, start);
  } catch (const std::bad_alloc&) {
    return failed(config, job, "out_of_memory", "out of memory", stage, timing, start);
  } catch (const std::exception& e) {
    return failed(config, job, "error", e.what(), stage, timing, start);
  }
}

}  // namespace vigil::sweep
