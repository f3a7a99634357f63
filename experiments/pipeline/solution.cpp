#include "experiments/pipeline/solution.hpp"

#include <cmath>

#include "common/input_error.hpp"
#include "common/range_json.hpp"
#include "geometry/visibility/coverage.hpp"

namespace vigil::experiments {

namespace {

const char* const kTyped[] = {"map", "workspace", "range", "disk_vertices", "algorithm", "params", "seed", "guards"};

std::vector<geometry::Point> points(const nlohmann::json& list, const std::string& key, const std::string& source) {
  if (!list.is_array()) throw InputError(source, 0, "\"" + key + "\" must be an array of [x, y] pairs");
  std::vector<geometry::Point> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& g = list[i];
    if (!g.is_array() || g.size() != 2 || !g[0].is_number() || !g[1].is_number())
      throw InputError(source, 0, key + "[" + std::to_string(i) + "] must be a pair of numbers [x, y]");
    const geometry::Point p{g[0].get<double>(), g[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError(source, 0, key + "[" + std::to_string(i) + "] is not finite");
    out.push_back(p);
  }
  return out;
}

nlohmann::json points_json(const std::vector<geometry::Point>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : list) out.push_back({p.x, p.y});
  return out;
}

SolutionWorkspace workspace_from_json(const nlohmann::json& w, const std::string& source) {
  if (!w.is_object()) throw InputError(source, 0, "\"workspace\" must be an object");
  SolutionWorkspace out;
  auto length = [&](const char* key, double& into) {
    if (!w.contains(key)) return;
    const auto& v = w[key];
    if (!v.is_number() || !(v.get<double>() >= 0))
      throw InputError(source, 0, std::string("\"workspace.") + key + "\" must be a number >= 0, got " + v.dump());
    into = v.get<double>();
  };
  length("relevance", out.free_space.relevance);
  length("robot_radius", out.free_space.robot_radius);
  length("area", out.area);
  if (w.contains("filter")) {
    const auto& f = w["filter"];
    if (!f.is_string() || (f != "paper" && f != "inside"))
      throw InputError(source, 0, "\"workspace.filter\" must be \"paper\" or \"inside\"");
    out.free_space.inside_filter = f == "inside";
  }
  if (w.contains("repair")) {
    if (!w["repair"].is_boolean()) throw InputError(source, 0, "\"workspace.repair\" must be true or false");
    out.repair = w["repair"].get<bool>();
  }
  return out;
}

}  // namespace

double Solution::area_tolerance() const {
  if (!params.is_object()) return geometry::kDefaultAreaTolerance;
  const auto t = params.find("area_tolerance");
  return t != params.end() && t->is_number() ? t->get<double>() : geometry::kDefaultAreaTolerance;
}

std::optional<geometry::FreeSpaceOptions> Solution::held_in() const {
  if (!workspace) return std::nullopt;
  auto options = workspace->free_space;
  if (workspace->repair) options.relevance = 0;
  return options;
}


Solution solution_from_json(const nlohmann::json& document, const std::string& source) {
  if (!document.is_object() || !document.contains("guards"))
    throw InputError(source, 0, "expected an object with key \"guards\"");
  Solution s;
  s.guards = points(document["guards"], "guards", source);
  if (document.contains("map")) {
    if (!document["map"].is_string()) throw InputError(source, 0, "\"map\" must be a string");
    s.map = document["map"].get<std::string>();
  }
  if (document.contains("workspace")) s.workspace = workspace_from_json(document["workspace"], source);
  if (document.contains("range")) {
    const auto d = range_from_json(document["range"]);
    if (!d) throw InputError(source, 0, "\"range\" must be a positive number or \"inf\", got " + document["range"].dump());
    geometry::RangeModel model;
    model.range = *d;
    s.range = model;
  }
  if (document.contains("disk_vertices")) {
    const auto& k = document["disk_vertices"];
    if (!k.is_number_integer() || k.get<long long>() < 3 || k.get<long long>() > 100000)
      throw InputError(source, 0, "\"disk_vertices\" must be an integer between 3 and 100000, got " + k.dump());
    if (!s.range) throw InputError(source, 0, "\"disk_vertices\" without \"range\"");
    s.range->disk_vertices = k.get<int>();
  }
  if (document.contains("algorithm")) {
    if (!document["algorithm"].is_string()) throw InputError(source, 0, "\"algorithm\" must be a string");
    s.algorithm = document["algorithm"].get<std::string>();
  }
  if (document.contains("params")) {
    if (!document["params"].is_object()) throw InputError(source, 0, "\"params\" must be an object");
    s.params = document["params"];
    if (s.params.contains("area_tolerance") && !s.params["area_tolerance"].is_number())
      throw InputError(source, 0, "\"params.area_tolerance\" must be a number");
  }
  if (document.contains("seed")) {
    if (!document["seed"].is_number_unsigned()) throw InputError(source, 0, "\"seed\" must be an integer >= 0");
    s.seed = document["seed"].get<std::uint64_t>();
  }
  for (const auto& [key, value] : document.items()) {
    bool typed = false;
    for (const char* t : kTyped) typed = typed || key == t;
    if (!typed) s.rest[key] = value;
  }
  if (auto tour = s.rest.find("tour"); tour != s.rest.end() && tour->is_object() && tour->contains("path")) {
    s.tour_path = points((*tour)["path"], "tour.path", source);
    tour->erase("path");
  }
  return s;
}

nlohmann::json to_json(const Solution& s) {
  nlohmann::json out = s.rest.is_object() ? s.rest : nlohmann::json::object();
  if (!s.map.empty()) out["map"] = s.map;
  if (s.workspace)
    out["workspace"] = {{"relevance", s.workspace->free_space.relevance},
                        {"filter", s.workspace->free_space.inside_filter ? "inside" : "paper"},
                        {"robot_radius", s.workspace->free_space.robot_radius},
                        {"area", s.workspace->area},
                        {"repair", s.workspace->repair}};
  if (s.range) {
    out["range"] = range_to_json(s.range->range);
    out["disk_vertices"] = s.range->disk_vertices;
  }
  if (!s.algorithm.empty()) out["algorithm"] = s.algorithm;
  if (!s.params.is_null()) out["params"] = s.params;
  if (s.seed) out["seed"] = *s.seed;
  out["guards"] = points_json(s.guards);
  if (s.tour_path) {
    if (!out.contains("tour") || !out["tour"].is_object()) out["tour"] = nlohmann::json::object();
    out["tour"]["path"] = points_json(*s.tour_path);
  }
  return out;
}

}  // namespace vigil::experiments
