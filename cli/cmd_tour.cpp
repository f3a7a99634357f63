// vigil tour MAP --solution SOLUTION.json [--seed S] [--time-limit T] [-o OUT.json]
// The inspection tour of ALGORITHMS.md §7 over the guards of a solution file: shortest paths in W
// (distance/), the TSP over them (tsp/chained_lk, Held-Karp for tiny n), the closed path in W.
#include "cli/guard_file.hpp"
#include "cli/job_options.hpp"
#include "common/input_error.hpp"

namespace vigil::cli {

int run_tour(const Args& args) {
  return guarded("tour", [&] {
    po::options_description options("vigil tour");
    po::positional_options_description positional;
    add_workspace_options(options, positional);
    options.add_options()("solution", po::value<std::string>()->required(),
                          "JSON file with \"guards\": [[x, y], ...]; every other key is copied to the output");
    add_tour_options(options, "seed");
    options.add_options()("output,o", po::value<std::string>(), "write the JSON here (default: standard output)");
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil tour MAP --solution SOLUTION.json [--seed S] [--time-limit T] [-o OUT.json]\n"
                    "The workspace (polygon filter r, robot radius) is the solution's own unless given here.",
                    options, positional, vm))
      return 0;
    const auto spec = tour_spec(vm, "seed");
    const std::string file = vm["solution"].as<std::string>();
    auto solution = read_json_file(file);
    experiments::solution_guards(solution, file);  // validate before loading the map

    // The tour must run in the W the guards were placed in, so a solution's filter and radius win
    // over this command's defaults.
    auto free_space = free_space_options(vm, 0.0);
    if (solution.contains("workspace") && solution["workspace"].is_object()) {
      const auto& w = solution["workspace"];
      if (vm["relevance"].defaulted() && w.contains("relevance") && w["relevance"].is_number())
        free_space.relevance = w["relevance"].get<double>();
      if (vm["robot-radius"].defaulted() && w.contains("robot_radius") && w["robot_radius"].is_number())
        free_space.robot_radius = w["robot_radius"].get<double>();
    }
    if (!(free_space.relevance >= 0) || !(free_space.robot_radius >= 0))
      throw InputError(file, 0, "\"workspace\": relevance and robot_radius must be >= 0");
    const auto env = load_environment(vm, free_space);
    try {
      experiments::add_tour(solution, env, spec);
    } catch (const std::invalid_argument& e) {
      throw InputError(file, 0, e.what());
    }
    write_solution(vm, solution);
    return 0;
  });
}

}  // namespace vigil::cli
