// Reading solution and guard files: JSON {"guards": [[x, y], ...]} in metres, the key the
// planners write; JSON syntax errors are reported with the file and line.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/kernel.hpp"
#include "geometry/visibility/range_model.hpp"

namespace vigil::cli {

// Throws InputError naming the file (and the line of a JSON syntax error).
nlohmann::json read_json_file(const std::filesystem::path& path);
// The same for text in memory; `source` names it in messages.
nlohmann::json parse_json_text(std::string_view text, const std::string& source);
// read_json_file + experiments::solution_guards.
std::vector<geometry::Point> load_guards(const std::filesystem::path& path);
// parse_json_text + experiments::solution_guards (tests, the fuzzer).
std::vector<geometry::Point> parse_guards(std::string_view text, const std::string& source);

}  // namespace vigil::cli
