// vigil tour MAP --solution SOLUTION.json [--seed S] [--time-limit T] [-o OUT.json]
// The inspection tour of ALGORITHMS.md §7 over the guards of a solution file: shortest paths in W
// (distance/), the TSP over them (tsp/chained_lk, Held-Karp for tiny n), the closed path in W.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/cli_common.hpp"
#include "cli/guard_file.hpp"
#include "common/input_error.hpp"
#include "distance/guard_distances.hpp"
#include "distance/tour.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::cli {

int run_tour(const Args& args) {
  return guarded("tour", [&] {
    po::options_description options("vigil tour");
    po::positional_options_description positional;
    add_workspace_options(options, positional);
    options.add_options()("solution", po::value<std::string>()->required(),
                          "JSON file with \"guards\": [[x, y], ...]; every other key is copied to the output")(
        "seed", po::value<unsigned long long>()->default_value(1), "random seed of the TSP solver")(
        "time-limit", po::value<double>()->default_value(0), "seconds for the TSP search (0: no limit)")(
        "no-pruning", po::bool_switch(), "keep non-tangent roadmap edges (slower, same distances)")(
        "output,o", po::value<std::string>(), "write the JSON here (default: standard output)");
    po::variables_map vm;
    if (!parse_args(args, "vigil tour MAP --solution SOLUTION.json [--seed S] [--time-limit T] [-o OUT.json]", options,
                    positional, vm))
      return 0;
    const double time_limit = vm["time-limit"].as<double>();
    if (!(time_limit >= 0)) throw UsageError("--time-limit: must be >= 0 seconds");

    const std::string solution_file = vm["solution"].as<std::string>();
    const auto guards = load_guards(solution_file);  // validates the file and the guard list
    nlohmann::json out;
    {
      std::ifstream in(solution_file);
      std::stringstream buffer;
      buffer << in.rdbuf();
      out = nlohmann::json::parse(buffer.str());
    }
    const auto workspace = load_workspace(vm);
    const geometry::VisibilityIndex index(workspace.polygons);
    for (std::size_t g = 0; g < guards.size(); ++g)
      if (!index.contains(guards[g]))
        throw InputError(solution_file, 0,
                         "guards[" + std::to_string(g) + "] lies outside the workspace of " + vm["map"].as<std::string>());

    const distance::GuardDistances distances(index.mesh(), guards, {!vm["no-pruning"].as<bool>()});
    tsp::LkOptions lk;
    lk.seed = vm["seed"].as<unsigned long long>();
    lk.time_limit = time_limit;
    distance::InspectionTour tour;
    try {
      tour = distance::inspection_tour(distances, lk);
    } catch (const std::invalid_argument& e) {
      throw InputError(solution_file, 0, e.what());
    }

    nlohmann::json path = nlohmann::json::array();
    for (const auto& p : tour.path) path.push_back({p.x, p.y});
    out["tour"] = {{"order", tour.order},
                   {"length", tour.length},
                   {"lower_bound", tour.lower_bound},
                   {"exact", tour.exact},
                   {"roadmap_nodes", distances.nodes().size()},
                   {"roadmap_edges", distances.roadmap_edges()},
                   {"path", path}};
    if (!out.contains("timing_s") || !out["timing_s"].is_object()) out["timing_s"] = nlohmann::json::object();
    const auto& t = distances.timings();
    out["timing_s"]["tour"] = {{"roadmap", t.roadmap_s},
                               {"dijkstra", t.dijkstra_s},
                               {"guard_visibility", t.guards_s},
                               {"distance_matrix", t.matrix_s},
                               {"tsp", tour.solve_seconds},
                               {"total", t.total() + tour.solve_seconds}};
    if (vm.count("output")) {
      const std::string file = vm["output"].as<std::string>();
      std::ofstream o(file);
      if (!o) throw InputError(file, 0, "cannot write file");
      o << out.dump(2) << "\n";
      if (!o) throw InputError(file, 0, "write failed");
      std::printf("guards %zu, tour length %.6f m (lower bound %.6f), distances %.3f s, tsp %.3f s -> %s\n",
                  guards.size(), tour.length, tour.lower_bound, t.total(), tour.solve_seconds, file.c_str());
    } else {
      print_json(out);
    }
    return 0;
  });
}

}  // namespace vigil::cli
