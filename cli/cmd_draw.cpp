// vigil draw MAP [--solution SOLUTION.json] [--coverage] [--visibility] [--width PX] -o OUT
// A picture of the workspace, the guards, their visibility regions or the uncovered pieces, and
// the tour, like the paper's Figs. 1, 6 and 11-14. The format follows OUT's extension.
#include <fstream>
#include <sstream>

#include "cli/guard_file.hpp"
#include "cli/job_options.hpp"
#include "common/input_error.hpp"
#include "experiments/draw/draw.hpp"
#include "geometry/visibility/coverage.hpp"

namespace vigil::cli {

namespace {

std::string metres(double x) {
  std::ostringstream out;
  out.precision(4);
  out << x;
  return out.str();
}

}  // namespace

int run_draw(const Args& args) {
  return guarded("draw", [&] {
    po::options_description options("vigil draw");
    po::positional_options_description positional;
    add_workspace_options(options, positional, "the solution's, else 0.05");
    options.add_options()("solution", po::value<std::string>(), "solution JSON (vigil place / plan / sweep): guards, tour, range")(
        "visibility", po::bool_switch(), "shade each guard's range-limited visibility region")(
        "coverage", po::bool_switch(), "shade the pieces of W that no guard sees (exact verification)")(
        "width", po::value<int>()->default_value(1000), "image width in pixels (PNG) or points (SVG, PDF)")(
        "output,o", po::value<std::string>()->required(), "OUT.svg, OUT.png or OUT.pdf");
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil draw MAP [--maps-dir D] [--solution SOLUTION.json] [--visibility] [--coverage] [--width PX]\n"
                    "           -o OUT.svg|.png|.pdf\nThe free-space options default to the solution's (else the paper's r = 5 cm).",
                    options, positional, vm))
      return 0;
    const std::string out = vm["output"].as<std::string>();
    try {
      experiments::draw::format_of(out);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    const int width = vm["width"].as<int>();
    if (width < 64 || width > 20000) throw UsageError("--width must lie in [64, 20000]");
    const bool visibility = vm["visibility"].as<bool>(), coverage = vm["coverage"].as<bool>();
    if ((visibility || coverage) && !vm.count("solution")) throw UsageError("--visibility and --coverage need --solution");

    experiments::Solution solution;
    std::string solution_path;
    auto free_space = free_space_options(vm, experiments::kPaperRelevance);
    if (vm.count("solution")) {
      solution_path = vm["solution"].as<std::string>();
      solution = experiments::solution_from_json(read_json_file(solution_path), solution_path);
      // Guards were placed in the workspace the solution names; draw in that one unless told. A
      // repaired plan holds in the raw W: the map shrunk by the robot radius, unfiltered.
      free_space = solution_free_space(vm, solution, experiments::kPaperRelevance, true);
      if (!solution.map.empty() &&
          std::filesystem::path(solution.map).stem() != std::filesystem::path(vm["map"].as<std::string>()).stem())
        std::cerr << "warning: the solution was made for " << solution.map << ", drawn on " << vm["map"].as<std::string>() << "\n";
    }
    const auto env = load_environment(vm, free_space);

    experiments::draw::MapScene scene;
    scene.workspace = env.workspace.polygons;
    std::string caption = vm["map"].as<std::string>();
    if (!solution_path.empty()) {
      scene.guards = solution.guards;
      for (std::size_t g = 0; g < scene.guards.size(); ++g)
        if (!env.index->contains(scene.guards[g]))
          throw InputError(solution_path, 0, "guards[" + std::to_string(g) + "] lies outside the workspace of " + vm["map"].as<std::string>());
      scene.tour = solution.tour_path.value_or(std::vector<geometry::Point>{});
      if (!solution.algorithm.empty()) caption += ", " + solution.algorithm;
      caption += ": " + std::to_string(scene.guards.size()) + " guards";
      if (solution.range)
        caption += ", d = " + (solution.range->unlimited() ? std::string("inf") : metres(solution.range->range)) + " m";
      const auto tour = solution.rest.find("tour");
      if (tour != solution.rest.end() && tour->is_object() && tour->contains("length") && (*tour)["length"].is_number())
        caption += ", tour " + metres((*tour)["length"].get<double>()) + " m";
      if (visibility || coverage) {
        if (!solution.range) throw InputError(solution_path, 0, "no \"range\" (needed for --visibility and --coverage)");
        const auto range = *solution.range;
        if (visibility)
          for (const auto& g : scene.guards) scene.visibility.push_back(env.index->visible(g, range));
        if (coverage) {
          const auto report =
              geometry::verify_coverage(env.workspace, *env.index, scene.guards, range, solution.area_tolerance());
          scene.uncovered = report.uncovered_pieces;
          caption += ", uncovered " + metres(report.uncovered_area) + " m²";
        }
      }
    }
    scene.caption = caption;
    experiments::draw::draw_map(scene, out, width);
    std::cout << "wrote " << out << " (" << scene.guards.size() << " guards";
    if (coverage) std::cout << ", " << scene.uncovered.size() << " uncovered pieces";
    std::cout << ")\n";
    return 0;
  });
}

}  // namespace vigil::cli
