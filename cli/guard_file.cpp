#include "cli/guard_file.hpp"

#include <algorithm>
#include <limits>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/json_input.hpp"
#include "common/range_json.hpp"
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

geometry::RangeModel solution_range_model(const nlohmann::json& s, const std::string& path) {
  geometry::RangeModel range;
  if (!s.contains("range")) throw InputError(path, 0, "no \"range\" (needed for --visibility and --coverage)");
  const auto d = range_from_json(s["range"]);
  if (!d) throw InputError(path, 0, "\"range\" must be a positive number or \"inf\", got " + s["range"].dump());
  range.range = *d;
  if (s.contains("disk_vertices")) {
    if (!s["disk_vertices"].is_number_integer() || s["disk_vertices"].get<int>() < 3)
      throw InputError(path, 0, "\"disk_vertices\" must be an integer >= 3");
    range.disk_vertices = s["disk_vertices"].get<int>();
  }
  return range;
}

std::vector<geometry::Point> solution_tour_path(const nlohmann::json& s, const std::string& path) {
  std::vector<geometry::Point> points;
  if (!s.contains("tour") || !s["tour"].is_object() || !s["tour"].contains("path")) return points;
  const auto& p = s["tour"]["path"];
  if (!p.is_array()) throw InputError(path, 0, "\"tour.path\" must be an array of [x, y] pairs");
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p[i].is_array() || p[i].size() != 2 || !p[i][0].is_number() || !p[i][1].is_number())
      throw InputError(path, 0, "tour.path[" + std::to_string(i) + "] must be a pair of numbers");
    points.push_back({p[i][0].get<double>(), p[i][1].get<double>()});
  }
  return points;
}

}  // namespace vigil::cli
