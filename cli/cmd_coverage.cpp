// vigil coverage MAP --guards FILE [--range D] [--disk-vertices K]
#include <cmath>
#include <iomanip>

#include "cli/cli_common.hpp"
#include "cli/guard_file.hpp"
#include "common/input_error.hpp"
#include "experiments/pipeline/pipeline.hpp"
#include "geometry/visibility/coverage.hpp"

namespace vigil::cli {

int run_coverage(const Args& args) {
  return guarded("coverage", [&] {
    po::options_description options("vigil coverage");
    po::positional_options_description positional;
    add_workspace_options(options, positional, "the solution's, else 0: off");
    add_range_options(options);
    options.add_options()("guards", po::value<std::string>()->required(),
                          "JSON file {\"guards\": [[x, y], ...]}; a solution file (with \"range\") is checked with "
                          "its own range, k and workspace (filter, robot radius; the raw W if it was repaired) "
                          "unless given here, and its incomplete coverage is exit 4")(
        "tolerance", po::value<double>()->default_value(geometry::kDefaultAreaTolerance),
        "uncovered pieces up to this area (m^2) are slivers, not reported")(
        "require-complete", po::bool_switch(), "exit with status 4 unless the coverage is complete")(
        "json", po::bool_switch(), "print JSON (with the uncovered pieces)");
    po::variables_map vm;
    if (!parse_args(args, "vigil coverage MAP --guards FILE [--range D|inf] [--disk-vertices K] [--json]", options,
                    positional, vm))
      return 0;
    auto range = range_model(vm);
    const double tolerance = vm["tolerance"].as<double>();
    if (!(tolerance >= 0)) throw UsageError("--tolerance must be non-negative");
    const std::string file = vm["guards"].as<std::string>();
    const auto document = experiments::solution_from_json(read_json_file(file), file);
    auto guards = document.guards;
    // A solution claims coverage for its own range and workspace: check that claim, not d = inf
    // on the unfiltered map (issue 10 §2). Flags given here still win.
    const bool solution = document.range.has_value();
    // A repaired plan holds in the raw W: the map shrunk by the robot radius, unfiltered.
    const auto free_space = solution ? solution_free_space(vm, document, 0.0, true) : free_space_options(vm, 0.0);
    if (solution) {
      if (vm["range"].defaulted()) range.range = document.range->range;
      if (vm["disk-vertices"].defaulted()) range.disk_vertices = document.range->disk_vertices;
    }
    const auto workspace = load_workspace(vm, free_space);
    geometry::check_range("--range", range.range, workspace.diagonal, false);
    geometry::check_area_tolerance("--tolerance", tolerance, workspace.area);
    const geometry::VisibilityIndex index(workspace.polygons);
    for (std::size_t g = 0; g < guards.size(); ++g)
      if (const auto snapped = index.snap_into(guards[g]))
        guards[g] = *snapped;  // within 1 nm of W: in W (the grid snapping may move a wall by that much)
      else
        throw InputError(vm["guards"].as<std::string>(), 0,
                         "guards[" + std::to_string(g) + "] lies outside the workspace of " + vm["map"].as<std::string>());
    const auto report = geometry::verify_coverage(workspace, index, guards, range, tolerance);
    auto ring_json = [](const geometry::Ring& r) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& q : r) j.push_back({q.x, q.y});
      return j;
    };
    if (vm["json"].as<bool>()) {
      nlohmann::json pieces = nlohmann::json::array();
      for (const auto& piece : report.uncovered_pieces) {
        nlohmann::json holes = nlohmann::json::array();
        for (const auto& h : piece.holes) holes.push_back(ring_json(h));
        pieces.push_back({{"area", geometry::area(piece)}, {"outer", ring_json(piece.outer)}, {"holes", holes}});
      }
      print_json({{"guards", guards.size()},
                  {"relevance", free_space.relevance},
                  {"range", range_to_json(range.range)},
                  {"disk_vertices", range.disk_vertices},
                  {"workspace_area", report.workspace_area},
                  {"uncovered_area", report.uncovered_area},
                  {"covered_fraction", report.covered_fraction},
                  {"complete", report.complete()},
                  {"pieces", pieces}});
    } else {
      std::cout << std::setprecision(10) << "guards:           " << guards.size() << "\n"
                << "range:            " << range_to_text(range.range)
                << (solution && vm["range"].defaulted() ? " (the solution's)" : "") << ", k = " << range.disk_vertices
                << ", filter r = " << free_space.relevance << " m\n"
                << "covered fraction: " << report.covered_fraction << "\n"
                << "uncovered area:   " << report.uncovered_area << " m^2\n"
                << "uncovered pieces: " << report.uncovered_pieces.size() << " (larger than " << tolerance << " m^2)\n";
    }
    return report.complete() || !(vm["require-complete"].as<bool>() || solution) ? 0 : 4;
  });
}

}  // namespace vigil::cli
