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

// A solution's "range" ("inf" or metres) and "disk_vertices": the range model its guards were
// placed for (needed to redraw visibility or coverage). Throws InputError naming `path`.
geometry::RangeModel solution_range_model(const nlohmann::json& solution, const std::string& path);
// The closed path of a solution's "tour.path" ([[x, y], ...]); empty when it has no tour.
std::vector<geometry::Point> solution_tour_path(const nlohmann::json& solution, const std::string& path);

}  // namespace vigil::cli
