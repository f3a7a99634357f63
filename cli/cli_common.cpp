#include "cli/cli_common.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "common/input_error.hpp"
#include "common/parameter_error.hpp"
#include "common/range_json.hpp"
#include "geometry/map/map_source.hpp"

namespace vigil::cli {

bool parse_args(const Args& args, const std::string& usage, const po::options_description& options,
                const po::positional_options_description& positional, po::variables_map& vm,
                const std::string& epilog) {
  po::options_description all(options);
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage << "\n\n" << all << "\n";
      if (!epilog.empty()) std::cout << epilog << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    const bool bad_seed = dynamic_cast<const po::validation_error*>(&e) != nullptr &&
                          std::string(e.what()).find("seed") != std::string::npos;
    throw UsageError(std::string(e.what()) + (bad_seed ? " (a seed is an integer in [0, 2^64 - 1])" : "") + " (see --help)");
  }
  return true;
}

double parse_range(const std::string& text, const std::string& option_name) {
  if (const auto range = range_from_text(text)) return *range;
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc() && end == text.data() + text.size() && std::isfinite(value))
    throw UsageError("--" + option_name + ": the range must be positive, got " + text);
  throw UsageError("--" + option_name + ": expected a number of metres or 'inf', got '" + text + "'");
}

void add_workspace_options(po::options_description& options, po::positional_options_description& positional,
                           const std::string& relevance_default) {
  options.add_options()("map", po::value<std::string>()->required(), "map file or generated:KIND:SEED")(
      "maps-dir", po::value<std::string>()->default_value(""), "directory that relative map paths are in")(
      "relevance", po::value<double>()->default_value(0.0, relevance_default),
      "polygon filter threshold r in metres (0: off)")(
      "robot-radius", po::value<double>()->default_value(0.0), "shrink the free space by this radius (m)")(
      "filter", po::value<std::string>()->default_value("paper"),
      "polygon filter variant: paper (Algorithm 1) or inside (only removals that cut free space off, each "
      "within r of the original: the filtered free space lies inside the map's, not in its obstacles)");
  positional.add("map", 1);
}

bool inside_filter(const po::variables_map& vm) {
  const std::string mode = vm["filter"].as<std::string>();
  if (mode != "paper" && mode != "inside") throw UsageError("--filter: expected paper or inside, got '" + mode + "'");
  return mode == "inside";
}

geometry::FreeSpaceOptions free_space_options(const po::variables_map& vm, double default_relevance) {
  geometry::FreeSpaceOptions options;
  options.relevance = vm["relevance"].defaulted() ? default_relevance : vm["relevance"].as<double>();
  options.robot_radius = vm["robot-radius"].as<double>();
  options.inside_filter = inside_filter(vm);
  if (!(options.relevance >= 0) || !std::isfinite(options.relevance))
    throw UsageError("--relevance must be a non-negative number of metres");
  if (!(options.robot_radius >= 0) || !std::isfinite(options.robot_radius))
    throw UsageError("--robot-radius must be a non-negative number of metres");
  return options;
}

geometry::FreeSpaceOptions solution_free_space(const po::variables_map& vm, const experiments::Solution& solution,
                                               double default_relevance, bool held) {
  auto free_space = free_space_options(vm, default_relevance);
  if (!solution.workspace) return free_space;
  const auto own = held ? *solution.held_in() : solution.workspace->free_space;  // validated when read
  if (vm["relevance"].defaulted()) free_space.relevance = own.relevance;
  if (vm["robot-radius"].defaulted()) free_space.robot_radius = own.robot_radius;
  if (vm["filter"].defaulted()) free_space.inside_filter = own.inside_filter;
  return free_space;
}

geometry::Workspace load_workspace(const po::variables_map& vm) { return load_workspace(vm, free_space_options(vm, 0.0)); }

geometry::Workspace load_workspace(const po::variables_map& vm, const geometry::FreeSpaceOptions& options) {
  geometry::LoadReport report;
  const auto map = geometry::resolve_map(vm["map"].as<std::string>(), vm["maps-dir"].as<std::string>(), &report);
  for (const auto& w : report.warnings) std::cerr << "warning: " << w << "\n";
  return geometry::make_workspace(map, options);
}

void add_range_options(po::options_description& options) {
  options.add_options()("range", po::value<std::string>()->default_value("inf"), "visibility range d in metres, or inf")(
      "disk-vertices", po::value<int>()->default_value(24), "vertices k of the range polygon");
}

geometry::RangeModel range_model(const po::variables_map& vm) {
  geometry::RangeModel model;
  model.range = parse_range(vm["range"].as<std::string>(), "range");
  model.disk_vertices = vm["disk-vertices"].as<int>();
  if (model.disk_vertices < 3 || model.disk_vertices > 100000)
    throw UsageError("--disk-vertices must be between 3 and 100000");
  return model;
}

void validate(boost::any& out, const std::vector<std::string>& values, Seed*, int) {
  po::validators::check_first_occurrence(out);
  const std::string& text = po::validators::get_single_string(values);
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    throw po::validation_error(po::validation_error::invalid_option_value);
  out = Seed{v};
}

po::typed_value<Seed>* seed_value(std::uint64_t default_seed) {
  return po::value<Seed>()->default_value(Seed{default_seed}, std::to_string(default_seed));
}

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ExitError& e) {
    std::cerr << "vigil " << command << ": " << e.what() << "\n";
    return e.code;
  } catch (const InputError& e) {
    std::cerr << "vigil " << command << ": " << e.what() << "\n";
    return 1;
  } catch (const UsageError& e) {
    std::cerr << "vigil " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const ParameterError& e) {  // a value outside its bounds (README: "Command line")
    std::cerr << "vigil " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vigil " << command << ": error: " << e.what() << "\n";
    return 3;
  }
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

}  // namespace vigil::cli
