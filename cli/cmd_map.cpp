// vigil map info | filter | generate
#include <iomanip>

#include "cli/cli_common.hpp"
#include "geometry/map/filter.hpp"
#include "geometry/map/generate.hpp"
#include "geometry/map/map_source.hpp"

namespace vigil::cli {

namespace {

void print_warnings(const geometry::LoadReport& report) {
  for (const auto& w : report.warnings) std::cerr << "warning: " << w << "\n";
}

int map_info(const Args& args) {
  po::options_description options("vigil map info");
  options.add_options()("map", po::value<std::string>()->required(), "map file or generated:KIND:SEED")(
      "maps-dir", po::value<std::string>()->default_value(""), "directory that relative map paths are in")(
      "json", po::bool_switch(), "print JSON");
  po::positional_options_description positional;
  positional.add("map", 1);
  po::variables_map vm;
  if (!parse_args(args, "vigil map info MAP [--maps-dir DIR] [--json]", options, positional, vm)) return 0;
  geometry::LoadReport report;
  const auto map = geometry::resolve_map(vm["map"].as<std::string>(), vm["maps-dir"].as<std::string>(), &report);
  print_warnings(report);
  const auto info = geometry::map_info(map, report);
  nlohmann::json j = {{"name", map.name},         {"width", info.width},         {"height", info.height},
                      {"holes", info.holes},      {"vertices", info.raw_vertices}, {"vertices_cleaned", info.vertices},
                      {"free_area", info.free_area}};
  if (vm["json"].as<bool>()) {
    print_json(j);
  } else {
    std::cout << std::fixed << std::setprecision(3) << "name:       " << map.name << "\n"
              << "size:       " << info.width << " x " << info.height << " m\n"
              << "holes:      " << info.holes << "\n"
              << "vertices:   " << info.raw_vertices << " (" << info.vertices << " after cleaning)\n"
              << "free area:  " << info.free_area << " m^2\n";
  }
  return 0;
}

int map_filter(const Args& args) {
  po::options_description options("vigil map filter");
  options.add_options()("map", po::value<std::string>()->required(), "map file or generated:KIND:SEED")(
      "maps-dir", po::value<std::string>()->default_value(""), "directory that relative map paths are in")(
      "relevance,r", po::value<double>()->default_value(0.05), "relevance threshold r in metres (Algorithm 1)")(
      "filter", po::value<std::string>()->default_value("paper"),
      "paper (Algorithm 1) or inside (only removals that cut free space off, each within r of the original)")(
      "output,o", po::value<std::string>()->required(), "filtered map file to write")(
      "json", po::bool_switch(), "print the report as JSON");
  po::positional_options_description positional;
  positional.add("map", 1);
  po::variables_map vm;
  if (!parse_args(args, "vigil map filter MAP --relevance R [--filter paper|inside] -o OUT", options, positional, vm))
    return 0;
  const double r = vm["relevance"].as<double>();
  if (!(r >= 0) || !std::isfinite(r)) throw UsageError("--relevance must be a non-negative number of metres");
  geometry::LoadReport load;
  const auto map = geometry::resolve_map(vm["map"].as<std::string>(), vm["maps-dir"].as<std::string>(), &load);
  print_warnings(load);
  const double diagonal = geometry::map_diagonal(map);
  geometry::check_length("--relevance", r, 0.0, diagonal, "[0, D]", diagonal);
  geometry::FilterOptions filter;
  filter.threshold = r;
  if (inside_filter(vm)) filter.inside = true, filter.max_displacement = r;
  geometry::FilterReport report;
  const auto filtered = geometry::filter_map(map, filter, &report);
  geometry::save_map(filtered, vm["output"].as<std::string>());
  const nlohmann::json j = {{"vertices_before", report.vertices_before}, {"vertices_after", report.vertices_after},
                            {"area_before", report.area_before},         {"area_after", report.area_after},
                            {"max_displacement", report.max_displacement}, {"skipped", report.skipped},
                            {"filter", filter.inside ? "inside" : "paper"},
                            {"output", vm["output"].as<std::string>()}};
  if (vm["json"].as<bool>())
    print_json(j);
  else
    std::cout << "vertices: " << report.vertices_before << " -> " << report.vertices_after << "\narea: "
              << report.area_before << " -> " << report.area_after << " m^2\nmax displacement: "
              << report.max_displacement << " m\nwritten: " << vm["output"].as<std::string>() << "\n";
  return 0;
}

int map_generate(const Args& args) {
  po::options_description options("vigil map generate");
  std::string kinds;
  for (const auto& k : geometry::generator_kinds()) kinds += (kinds.empty() ? "" : ", ") + k;
  options.add_options()("kind", po::value<std::string>()->required(), ("map kind: " + kinds).c_str())(
      "seed", seed_value(), "random seed")(
      "output,o", po::value<std::string>()->required(), "map file to write");
  po::positional_options_description positional;
  positional.add("kind", 1);
  po::variables_map vm;
  if (!parse_args(args, "vigil map generate KIND --seed S -o OUT", options, positional, vm)) return 0;
  const auto map = geometry::generate_map(vm["kind"].as<std::string>(), vm["seed"].as<Seed>().value);
  geometry::save_map(map, vm["output"].as<std::string>());
  std::cout << "written: " << vm["output"].as<std::string>() << "\n";
  return 0;
}

}  // namespace

int run_map(const Args& args) {
  return guarded("map", [&] {
    const std::string usage = "usage: vigil map info|filter|generate ... (--help on each)";
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      std::cout << usage << "\n";
      return args.empty() ? 2 : 0;
    }
    const Args rest(args.begin() + 1, args.end());
    if (args[0] == "info") return map_info(rest);
    if (args[0] == "filter") return map_filter(rest);
    if (args[0] == "generate") return map_generate(rest);
    throw UsageError("unknown map subcommand '" + args[0] + "'; " + usage);
  });
}

}  // namespace vigil::cli
