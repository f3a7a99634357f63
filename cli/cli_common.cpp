#include "cli/cli_common.hpp"

#include <cmath>
#include <limits>

#include "common/input_error.hpp"

namespace vigil::cli {

bool parse_args(const Args& args, const std::string& usage, const po::options_description& options,
                const po::positional_options_description& positional, po::variables_map& vm) {
  po::options_description all(options);
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage << "\n\n" << all << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(std::string(e.what()) + " (see --help)");
  }
  return true;
}

double parse_range(const std::string& text, const std::string& option_name) {
  if (text == "inf") return std::numeric_limits<double>::infinity();
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value))
    throw UsageError("--" + option_name + ": expected a number of metres or 'inf', got '" + text + "'");
  if (value <= 0) throw UsageError("--" + option_name + ": the range must be positive, got " + text);
  return value;
}

nlohmann::json range_to_json(double range) {
  if (std::isinf(range)) return "inf";
  return range;
}

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "vigil " << command << ": " << e.what() << "\n";
    return 1;
  } catch (const UsageError& e) {
    std::cerr << "vigil " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vigil " << command << ": error: " << e.what() << "\n";
    return 3;
  }
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

}  // namespace vigil::cli
