// vigil plan MAP --algorithm ALG [placement flags] [tour flags] -o SOLUTION.json
// The whole inspection-planning problem in one call (ALGORITHMS.md §1-§7): `vigil place`, then
// `vigil tour` on the same loaded workspace; the output is the solution with its "tour".
#include "cli/job_options.hpp"
#include "planners/registry.hpp"
#include "common/input_error.hpp"

namespace vigil::cli {

int run_plan(const Args& args) {
  return guarded("plan", [&] {
    po::options_description options("vigil plan");
    po::positional_options_description positional;
    add_workspace_options(options, positional, "0.05, the paper's r = 5 cm");
    add_range_options(options);
    add_placement_options(options);
    add_tour_options(options);
    options.add_options()("output,o", po::value<std::string>(), "write the solution JSON here (default: standard output)");
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil plan MAP --algorithm ALG|--command \"PROGRAM ARG...\" [vigil place flags] [--tsp-seed S]\n"
                    "           [--time-limit T] [--kicks K]\n"
                    "           -o SOLUTION.json\n--command: an external planner, as in vigil place --help (planners/EXTERNAL.md).\nThe polygon filter defaults to the paper's r = 5 cm here.",
                    options, positional, vm, planners::params_help()))
      return 0;
    const auto placement = placement_spec(vm);
    const auto tour = tour_spec(vm);
    const auto env = load_environment(vm, free_space_options(vm, experiments::kPaperRelevance));
    auto solution = place_or_explain(env, placement);
    try {
      experiments::add_tour(solution, env, tour);  // guards of a verified placement lie in W
    } catch (const std::invalid_argument& e) {  // e.g. W in parts (a robot radius closing a corridor)
      throw InputError(vm["map"].as<std::string>(), 0, e.what());
    }
    write_solution(vm, solution);
    return 0;
  });
}

}  // namespace vigil::cli
