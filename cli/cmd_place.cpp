// vigil place MAP --algorithm bp|cpp|rds [--range D|inf] [--seed S] [planner flags] -o SOLUTION.json
// vigil place MAP --command "PROGRAM ARG..." [--param K=V] [--timeout S] -o SOLUTION.json (planners/EXTERNAL.md)
// Stage 4, sensor placement (ALGORITHMS.md §3, §5, §6). The solution file is deterministic for
// a seed apart from wall-clock times, which live only under "timing_s" keys.
#include "cli/job_options.hpp"
#include "planners/registry.hpp"

namespace vigil::cli {

int run_place(const Args& args) {
  return guarded("place", [&] {
    po::options_description options("vigil place");
    po::positional_options_description positional;
    add_workspace_options(options, positional, "0.05, the paper's r = 5 cm");
    add_range_options(options);
    add_placement_options(options);
    options.add_options()("output,o", po::value<std::string>(), "write the solution JSON here (default: standard output)");
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil place MAP --algorithm ALG [--range D|inf] [--seed S] [--samples M] [--boundary B]\n"
                    "            [--mu-interior X] [--mu-exterior X] [--reduce|--no-reduce] [--param K=V] -o SOLUTION.json\n"
                    "vigil place MAP --command \"PROGRAM ARG...\" [--range D|inf] [--seed S] [--param K=V] [--timeout S]\n"
                    "            -o SOLUTION.json\n"
                    "The polygon filter defaults to the paper's r = 5 cm here. --command runs an external planner\n"
                    "(planners/EXTERNAL.md, protocol 1): the request (map, the workspace W after filter and shrink,\n"
                    "range, disk_vertices, seed, params) on its standard input, {\"guards\": [[x, y], ...]} expected\n"
                    "on its standard output, verified exactly like a built-in planner's; its standard error is kept\n"
                    "(last 64 KiB) as the solution's \"log\". Try:\n"
                    "  vigil place generated:office:1 --range 5 --command \"python3 examples/planners/grid.py\" -o s.json",
                    options, positional, vm, planners::params_help()))
      return 0;
    const auto spec = placement_spec(vm);  // bad flags fail before the map is loaded
    const auto env = load_environment(vm, free_space_options(vm, experiments::kPaperRelevance));
    write_solution(vm, place_or_explain(env, spec));
    return 0;
  });
}

}  // namespace vigil::cli
