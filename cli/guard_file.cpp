#include "cli/guard_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "experiments/pipeline/pipeline.hpp"

namespace vigil::cli {

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto upto = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw InputError(source, line, "invalid JSON: " + std::string(e.what()));
  }
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(source, 0, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_json_text(buffer.str(), source);
}

std::vector<geometry::Point> parse_guards(std::string_view text, const std::string& source) {
  return experiments::solution_guards(parse_json_text(text, source), source);
}

std::vector<geometry::Point> load_guards(const std::filesystem::path& path) {
  return experiments::solution_guards(read_json_file(path), path.string());
}

}  // namespace vigil::cli
