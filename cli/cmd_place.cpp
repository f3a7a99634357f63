// vigil place MAP --algorithm cpp|rds [--range D|inf] [--seed S] [--samples M] [--reduce]
//             [--param KEY=VALUE ...] -o SOLUTION.json
// Stage 4, sensor placement (ALGORITHMS.md §3, §5, §6.8). The solution file is deterministic for
// a seed apart from wall-clock times, which live only under "timing_s" keys.
#include <chrono>
#include <fstream>

#include "cli/cli_common.hpp"
#include "common/input_error.hpp"
#include "geometry/map/map_source.hpp"
#include "planners/registry.hpp"

namespace vigil::cli {

namespace {

// The paper filters every map with r = 5 cm before placing guards (Sect. 5, ALGORITHMS.md §2).
constexpr double kPaperRelevance = 0.05;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// KEY=VALUE, VALUE read as JSON when it parses (5, true, "x"), else as a plain string.
void add_param(nlohmann::json& params, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError("--param expects KEY=VALUE, got '" + text + "'");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
  params[key] = parsed.is_discarded() ? nlohmann::json(value) : parsed;
}

}  // namespace

int run_place(const Args& args) {
  return guarded("place", [&] {
    po::options_description options("vigil place");
    po::positional_options_description positional;
    add_workspace_options(options, positional);
    add_range_options(options);
    std::string names;
    for (const auto& n : planners::planner_names()) names += (names.empty() ? "" : "|") + n;
    options.add_options()("algorithm,a", po::value<std::string>()->required(), ("placement algorithm: " + names).c_str())(
        "seed", po::value<std::uint64_t>()->default_value(1), "random seed (RDS)")(
        "samples", po::value<int>(), "RDS samples m (default 25)")(
        "reduce", po::bool_switch(), "run Part IV guard reduction afterwards (CPP-opt, RDS-opt)")(
        "no-reduce", po::bool_switch(), "no guard reduction (the default)")(
        "param", po::value<std::vector<std::string>>()->composing(), "algorithm parameter KEY=VALUE (repeatable)")(
        "output,o", po::value<std::string>(), "write the solution JSON here (default: standard output)");
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil place MAP --algorithm " + names +
                        " [--range D|inf] [--seed S] [--samples M] [--reduce|--no-reduce] [--param K=V] -o SOLUTION.json",
                    options, positional, vm))
      return 0;
    const auto total_start = std::chrono::steady_clock::now();
    const auto range = range_model(vm);
    const std::string algorithm = vm["algorithm"].as<std::string>();
    const std::uint64_t seed = vm["seed"].as<std::uint64_t>();
    if (vm["reduce"].as<bool>() && vm["no-reduce"].as<bool>()) throw UsageError("--reduce and --no-reduce conflict");

    nlohmann::json overrides = nlohmann::json::object();
    if (vm.count("param"))
      for (const auto& p : vm["param"].as<std::vector<std::string>>()) add_param(overrides, p);
    if (vm.count("samples")) overrides["samples"] = vm["samples"].as<int>();
    if (vm["reduce"].as<bool>()) overrides["reduce"] = true;
    if (vm["no-reduce"].as<bool>()) overrides["reduce"] = false;
    try {
      planners::resolve_params(algorithm, overrides);  // fail on bad parameters before loading the map
    } catch (const planners::ParamError& e) {
      throw UsageError(e.what());
    }

    // Workspace: as load_workspace, but the polygon filter defaults to the paper's r = 5 cm.
    geometry::FreeSpaceOptions free_space;
    free_space.relevance = vm["relevance"].defaulted() ? kPaperRelevance : vm["relevance"].as<double>();
    free_space.robot_radius = vm["robot-radius"].as<double>();
    if (!(free_space.relevance >= 0) || !std::isfinite(free_space.relevance))
      throw UsageError("--relevance must be a non-negative number of metres");
    if (!(free_space.robot_radius >= 0) || !std::isfinite(free_space.robot_radius))
      throw UsageError("--robot-radius must be a non-negative number of metres");
    auto start = std::chrono::steady_clock::now();
    geometry::LoadReport report;
    const std::string map_spec = vm["map"].as<std::string>();
    const auto map = geometry::resolve_map(map_spec, vm["maps-dir"].as<std::string>(), &report);
    for (const auto& w : report.warnings) std::cerr << "warning: " << w << "\n";
    const auto workspace = geometry::make_workspace(map, free_space);
    const double load_s = seconds_since(start);
    start = std::chrono::steady_clock::now();
    const geometry::VisibilityIndex index(workspace.polygons);
    const double index_s = seconds_since(start);

    start = std::chrono::steady_clock::now();
    planners::PlanResult result;
    try {
      result = planners::plan_guards(algorithm, {workspace, index, range, overrides, seed});
    } catch (const planners::ParamError& e) {
      throw UsageError(e.what());
    } catch (const planners::PlannerError& e) {
      std::cerr << "vigil place: planner stats so far: " << e.stats.dump() << "\n";
      throw;
    }
    const double plan_s = seconds_since(start);

    nlohmann::json guards = nlohmann::json::array();
    for (const auto& g : result.placement.guards) guards.push_back({g.x, g.y});
    const nlohmann::json solution = {
        {"map", map_spec},
        {"workspace", {{"relevance", free_space.relevance}, {"robot_radius", free_space.robot_radius}, {"area", workspace.area}}},
        {"range", range_to_json(range.range)},
        {"disk_vertices", range.disk_vertices},
        {"algorithm", algorithm},
        {"params", result.params},
        {"seed", seed},
        {"guards", guards},
        {"coverage", {{"covered_fraction", result.coverage.covered_fraction}, {"uncovered_area", result.coverage.uncovered_area}}},
        {"stats", result.placement.stats},
        {"timing_s", {{"load", load_s}, {"visibility_index", index_s}, {"plan", plan_s}, {"total", seconds_since(total_start)}}},
        {"version", VIGIL_VERSION}};
    if (vm.count("output")) {
      const std::string path = vm["output"].as<std::string>();
      std::ofstream out(path);
      if (!out) throw InputError(path, 0, "cannot open for writing");
      out << solution.dump(2) << "\n";
      if (!out) throw InputError(path, 0, "write failed");
      std::cout << algorithm << ": " << result.placement.guards.size() << " guards, covered fraction "
                << result.coverage.covered_fraction << " -> " << path << "\n";
    } else {
      print_json(solution);
    }
    return 0;
  });
}

}  // namespace vigil::cli
