// Reading solution and guard files: JSON {"guards": [[x, y], ...]} in metres, the key the
// planners write; JSON syntax errors are reported with the file and line.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "geometry/kernel.hpp"

namespace vigil::cli {

// Throws InputError naming the file (and the line of a JSON syntax error).
nlohmann::json read_json_file(const std::filesystem::path& path);
// read_json_file + experiments::solution_guards.
std::vector<geometry::Point> load_guards(const std::filesystem::path& path);

}  // namespace vigil::cli
