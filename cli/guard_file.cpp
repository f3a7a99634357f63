#include "cli/guard_file.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/input_error.hpp"

namespace vigil::cli {

std::vector<geometry::Point> load_guards(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(source, 0, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto upto = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw InputError(source, line, "invalid JSON: " + std::string(e.what()));
  }
  if (!j.is_object() || !j.contains("guards")) throw InputError(source, 0, "expected an object with key \"guards\"");
  const auto& guards = j["guards"];
  if (!guards.is_array()) throw InputError(source, 0, "\"guards\" must be an array of [x, y] pairs");
  std::vector<geometry::Point> points;
  for (std::size_t i = 0; i < guards.size(); ++i) {
    const auto& g = guards[i];
    if (!g.is_array() || g.size() != 2 || !g[0].is_number() || !g[1].is_number())
      throw InputError(source, 0, "guards[" + std::to_string(i) + "] must be a pair of numbers [x, y]");
    const geometry::Point p{g[0].get<double>(), g[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError(source, 0, "guards[" + std::to_string(i) + "] is not finite");
    points.push_back(p);
  }
  return points;
}

}  // namespace vigil::cli
