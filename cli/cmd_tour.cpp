// vigil tour MAP --solution SOLUTION.json [--tsp-seed S] [--time-limit T] [-o OUT.json]
// The inspection tour of ALGORITHMS.md §7 over the guards of a solution file: shortest paths in W
// (distance/), the TSP over them (tsp/chained_lk, Held-Karp for tiny n), the closed path in W.
// A "coverage" in the input is recomputed, never copied.
#include "cli/guard_file.hpp"
#include "cli/job_options.hpp"
#include "common/input_error.hpp"
#include "common/parameter_error.hpp"
#include "geometry/visibility/coverage.hpp"


namespace vigil::cli {

namespace {

// The input's "coverage" is a claim, not a fact (it may have been edited, or the guards may have
// been): it is verified again, exactly, with the solution's own range, k and sliver tolerance.
nlohmann::json recomputed_coverage(const experiments::Solution& typed, const experiments::Environment& env,
                                   const std::string& file) {
  if (!typed.range) throw InputError(file, 0, "\"coverage\" needs \"range\" (a positive number or \"inf\") to be verified");
  const geometry::RangeModel model = *typed.range;
  const double tolerance = typed.area_tolerance();
  try {
    geometry::check_area_tolerance("params.area_tolerance", tolerance, env.workspace.area);
    geometry::check_range("range", model.range, env.workspace.diagonal, false);
  } catch (const ParameterError& e) {
    throw InputError(file, 0, e.what());
  }
  // A repaired solution's guards cover, and tour, the raw W (experiments::repaired).
  const bool raw = experiments::repaired(typed) && env.filtered();
  const auto& workspace = raw ? env.raw() : env.workspace;
  const auto& index = raw ? env.raw_visibility() : *env.index;
  auto guards = typed.guards;
  for (std::size_t g = 0; g < guards.size(); ++g) {
    const auto snapped = index.snap_into(guards[g]);
    if (!snapped) throw InputError(file, 0, "guards[" + std::to_string(g) + "] lies outside the workspace");
    guards[g] = *snapped;
  }
  const auto report = geometry::verify_coverage(workspace, index, guards, model, tolerance);
  if (!report.complete())
    std::cerr << "vigil tour: warning: the guards of " << file << " leave " << report.uncovered_pieces.size()
              << " pieces uncovered (" << report.uncovered_area << " m^2 of " << report.workspace_area << " m^2)\n";
  return {{"covered_fraction", report.covered_fraction},
          {"uncovered_area", report.uncovered_area},
          {"workspace", raw ? "raw" : "planned"}};
}

}  // namespace

int run_tour(const Args& args) {
  return guarded("tour", [&] {
    po::options_description options("vigil tour");
    po::positional_options_description positional;
    add_workspace_options(options, positional, "the solution's, else 0: off");
    options.add_options()("solution", po::value<std::string>()->required(),
                          "JSON file with \"guards\": [[x, y], ...]; every other key is copied to the output");
    add_tour_options(options);
    options.add_options()("output,o", po::value<std::string>(), "write the JSON here (default: standard output)");
    // The TSP seed was `--seed` here before it got plan's name: say so instead of "unrecognised".
    for (const auto& a : args)
      if (a == "--seed" || a.rfind("--seed=", 0) == 0)
        throw UsageError("--seed: the TSP seed of `vigil tour` is --tsp-seed, as in `vigil plan`");
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil tour MAP --solution SOLUTION.json [--tsp-seed S] [--time-limit T] [-o OUT.json]\n"
                    "The workspace (polygon filter r, robot radius) is the solution's own unless given here.",
                    options, positional, vm))
      return 0;
    const auto spec = tour_spec(vm);
    const std::string file = vm["solution"].as<std::string>();
    auto solution = read_json_file(file);
    const auto typed = experiments::solution_from_json(solution, file);  // validated before the map loads

    // The tour must run in the W the guards were placed in, so a solution's filter and radius win
    // over this command's defaults.
    const auto free_space = solution_free_space(vm, typed, 0.0, false);
    const auto env = load_environment(vm, free_space);
    try {
      experiments::add_tour(solution, env, spec);
    } catch (const std::invalid_argument& e) {
      throw InputError(file, 0, e.what());
    }
    // add_tour adds "tour" only: the guards, range and workspace read above still hold.
    if (solution.contains("coverage")) solution["coverage"] = recomputed_coverage(typed, env, file);
    write_solution(vm, solution);
    return 0;
  });
}

}  // namespace vigil::cli
