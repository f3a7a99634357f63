#include "cli/guard_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/json_input.hpp"
#include "experiments/pipeline/pipeline.hpp"

namespace vigil::cli {

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  return parse_json_input(std::string(text), source);
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  return parse_json_input(read_input_file(path), path.string());
}

std::vector<geometry::Point> parse_guards(std::string_view text, const std::string& source) {
  return experiments::solution_guards(parse_json_text(text, source), source);
}

std::vector<geometry::Point> load_guards(const std::filesystem::path& path) {
  return experiments::solution_guards(read_json_file(path), path.string());
}

}  // namespace vigil::cli
