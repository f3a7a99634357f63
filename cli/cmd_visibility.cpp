// vigil visibility MAP --at X Y [--range D] [--disk-vertices K]
#include <chrono>
#include <iomanip>

#include "common/random.hpp"

#include "cli/cli_common.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::cli {

namespace {

// Boost.Program_options reads "-1.5" as an option; take the two values after --at by hand.
Args extract_at(const Args& args, std::vector<std::string>& at) {
  Args rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--at") {
      if (i + 2 >= args.size()) throw UsageError("--at needs two values: X Y");
      at = {args[i + 1], args[i + 2]};
      i += 2;
    } else {
      rest.push_back(args[i]);
    }
  }
  return rest;
}

double parse_coordinate(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw UsageError("--at: '" + text + "' is not a finite number");
  return v;
}

// Visibility at `count` points uniform in W: a quick look at region sizes and query cost.
int report_random_queries(const geometry::Workspace& w, const geometry::VisibilityIndex& index,
                          const geometry::RangeModel& range, int count, std::uint64_t seed, bool json) {
  Rng rng(seed);
  const auto points = w.region.random_interior_points(rng, static_cast<std::size_t>(count));
  double area = 0, vertices = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& p : points) {
    const auto ring = index.visible(p, range);
    area += geometry::signed_area(ring);
    vertices += static_cast<double>(ring.size());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json j = {{"queries", count},
                            {"range", range_to_json(range.range)},
                            {"disk_vertices", range.disk_vertices},
                            {"mean_area", area / count},
                            {"mean_vertices", vertices / count},
                            {"mean_area_fraction", area / count / w.area},
                            {"timing_s", {{"per_query", seconds / count}}}};
  if (json) {
    print_json(j);
  } else {
    std::cout << std::setprecision(6) << "queries:        " << count << "\nmean area:      " << area / count
              << " m^2 (" << 100 * area / count / w.area << " % of W)\nmean vertices:  " << vertices / count
              << "\ntime per query: " << 1e6 * seconds / count << " us\n";
  }
  return 0;
}

}  // namespace

int run_visibility(const Args& raw) {
  return guarded("visibility", [&] {
    std::vector<std::string> at;
    const Args args = extract_at(raw, at);
    po::options_description options("vigil visibility");
    po::positional_options_description positional;
    add_workspace_options(options, positional);
    add_range_options(options);
    options.add_options()("random", po::value<int>()->default_value(0),
                          "instead of --at: query N points drawn uniformly in W, report mean area and time")(
        "seed", seed_value(), "seed for --random")(
        "json", po::bool_switch(), "print JSON (area and polygon)");
    po::variables_map vm;
    const std::string usage =
        "vigil visibility MAP (--at X Y | --random N [--seed S]) [--range D|inf] [--disk-vertices K] [--json]";
    if (!parse_args(args, usage + "\n  --at X Y              the guard position in metres", options, positional, vm))
      return 0;
    const int random = vm["random"].as<int>();
    if (random < 0) throw UsageError("--random must be non-negative");
    if (at.empty() == (random == 0)) throw UsageError("give exactly one of --at X Y and --random N (see --help)");
    const auto range = range_model(vm);
    const auto workspace = load_workspace(vm);
    geometry::check_range("--range", range.range, workspace.diagonal, false);
    const geometry::VisibilityIndex index(workspace.polygons);
    if (random > 0) return report_random_queries(workspace, index, range, random, vm["seed"].as<Seed>().value,
                                                 vm["json"].as<bool>());
    // A map vertex given as the query point may lie up to 1 nm outside W after W's snapping to
    // the grid; such points belong to W (VisibilityIndex::snap_into).
    const auto snapped = index.snap_into({parse_coordinate(at[0]), parse_coordinate(at[1])});
    if (!snapped)
      throw UsageError("point (" + at[0] + ", " + at[1] + ") lies outside the workspace of " + vm["map"].as<std::string>());
    const geometry::Point p = *snapped;
    const auto ring = index.visible(p, range);
    nlohmann::json polygon = nlohmann::json::array();
    for (const auto& q : ring) polygon.push_back({q.x, q.y});
    const double area = geometry::signed_area(ring);
    if (vm["json"].as<bool>()) {
      print_json({{"at", {p.x, p.y}},
                  {"range", range_to_json(range.range)},
                  {"disk_vertices", range.disk_vertices},
                  {"area", area},
                  {"vertices", ring.size()},
                  {"polygon", polygon}});
    } else {
      std::cout << std::setprecision(12) << "area:     " << area << " m^2\nvertices: " << ring.size() << "\npolygon: ";
      for (const auto& q : ring) std::cout << " " << q.x << "," << q.y;
      std::cout << "\n";
    }
    return 0;
  });
}

}  // namespace vigil::cli
