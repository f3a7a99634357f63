#include "experiments/record/job_record.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/input_error.hpp"
#include "common/range_json.hpp"

namespace vigil::experiments {

namespace {

using nlohmann::json;

// Field access that names the field and the problem in the error; `prefix` is the path of a
// nested object ("tour.", "disturbance.position[0].").
struct Fields {
  const json& j;
  const std::string& file;
  int line;
  std::string prefix;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(file, line, "field \"" + prefix + key + "\": " + problem);
  }
  const json& need(const std::string& key) const {
    if (!j.contains(key)) fail(key, "missing");
    return j.at(key);
  }
  std::string string(const std::string& key, bool non_empty = true) const {
    const auto& v = need(key);
    if (!v.is_string()) fail(key, "expected a string, got " + v.dump());
    if (non_empty && v.get<std::string>().empty()) fail(key, "must not be empty");
    return v.get<std::string>();
  }
  // A string that may be absent ("" then).
  std::string optional_string(const std::string& key) const {
    return j.contains(key) && !j[key].is_null() ? string(key, false) : std::string();
  }
  double number(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "expected a number, got " + v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "not finite");
    return x;
  }
  double number(const std::string& key) const { return number(need(key), key); }
  // A number where an absent key reads as null (so the message says "got null").
  double number_or_null(const std::string& key) const { return number(j.contains(key) ? j[key] : json(), key); }
  // An integer at least `min`, 0 when absent.
  std::int64_t count(const std::string& key, std::int64_t min) const {
    return j.contains(key) ? integer(j[key], key, min) : 0;
  }
  std::int64_t integer(const json& v, const std::string& key, std::int64_t min) const {
    if (!v.is_number_integer()) fail(key, "expected an integer, got " + v.dump());
    const auto x = v.get<std::int64_t>();
    if (x < min) fail(key, "must be at least " + std::to_string(min) + ", got " + std::to_string(x));
    return x;
  }
  std::int64_t integer(const std::string& key, std::int64_t min) const { return integer(need(key), key, min); }
  double range(const std::string& key) const { return range_value(need(key), key); }
  double range_value(const json& v, const std::string& key) const {
    if (const auto d = range_from_json(v)) return *d;
    if (v.is_number()) fail(key, "must be positive, got " + v.dump());
    fail(key, "expected a number or \"inf\", got " + v.dump());
  }
  // An object, or null when absent.
  json object(const std::string& key) const {
    if (!j.contains(key) || j[key].is_null()) return nullptr;
    if (!j[key].is_object()) fail(key, "expected an object or null");
    return j[key];
  }
};

std::vector<PositionDisturbance> parse_position(const json& list, const Fields& outer) {
  if (!list.is_array()) outer.fail("disturbance.position", "expected an array");
  std::vector<PositionDisturbance> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "disturbance.position[" + std::to_string(i) + "]";
    const json& e = list[i];
    if (!e.is_object()) outer.fail(at, "expected an object");
    const Fields f{e, outer.file, outer.line, at + "."};
    PositionDisturbance p;
    p.sigma_a = f.number_or_null("sigma_a");
    p.sigma_r = f.number_or_null("sigma_r");
    p.coverage_pct_mean = f.number_or_null("coverage_pct_mean");
    p.coverage_pct_sd = e.contains("coverage_pct_sd") ? f.number("coverage_pct_sd") : 0.0;
    if (e.contains("coverage_pct_min")) p.coverage_pct_min = f.number("coverage_pct_min");
    if (e.contains("coverage_pct")) {
      if (!e["coverage_pct"].is_array()) f.fail("coverage_pct", "expected an array");
      for (std::size_t k = 0; k < e["coverage_pct"].size(); ++k)
        p.coverage_pct.push_back(f.number(e["coverage_pct"][k], "coverage_pct[" + std::to_string(k) + "]"));
    }
    p.mode = e.value("mode", std::string("per_guard"));
    p.outside = e.value("outside", std::string("nearest"));
    p.repetitions = static_cast<int>(f.count("repetitions", 1));
    p.outside_w = static_cast<int>(f.count("outside_w", 0));
    p.moved_into_w = static_cast<int>(f.count("moved_into_w", 0));
    p.dropped = static_cast<int>(f.count("dropped", 0));
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<RangeReduction> parse_range_reduction(const json& list, const Fields& outer) {
  if (!list.is_array()) outer.fail("disturbance.range", "expected an array");
  std::vector<RangeReduction> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "disturbance.range[" + std::to_string(i) + "]";
    if (!list[i].is_object()) outer.fail(at, "expected an object");
    const Fields f{list[i], outer.file, outer.line, at + "."};
    RangeReduction r;
    r.fraction = f.number_or_null("fraction");
    r.coverage_pct = f.number_or_null("coverage_pct");
    r.range = list[i].contains("range") ? f.number("range") : 0.0;
    if (r.fraction <= 0 || r.fraction > 1) f.fail("fraction", "must lie in (0, 1]");
    out.push_back(r);
  }
  return out;
}

RecordTour parse_tour(const json& t, const Fields& outer) {
  if (!t.is_object()) outer.fail("tour", "expected an object or null");
  const Fields f{t, outer.file, outer.line, "tour."};
  RecordTour tour;
  tour.length = f.number_or_null("length");
  if (tour.length < 0) f.fail("length", "must not be negative");
  if (t.contains("lower_bound") && !t["lower_bound"].is_null()) tour.lower_bound = f.number("lower_bound");
  tour.lower_bound_kind = f.optional_string("lower_bound_kind");
  tour.distances = f.optional_string("distances");
  if (t.contains("exact")) {
    if (!t["exact"].is_boolean()) f.fail("exact", "expected true or false");
    tour.exact = t["exact"].get<bool>();
  }
  tour.tsp_seed = static_cast<std::uint64_t>(f.count("tsp_seed", 0));
  tour.roadmap_nodes = static_cast<std::uint64_t>(f.count("roadmap_nodes", 0));
  tour.roadmap_edges = static_cast<std::uint64_t>(f.count("roadmap_edges", 0));
  return tour;
}

json position_json(const PositionDisturbance& p) {
  json e = {{"sigma_a", p.sigma_a},
            {"sigma_r", p.sigma_r},
            {"mode", p.mode},
            {"outside", p.outside},
            {"repetitions", p.repetitions},
            {"coverage_pct_mean", p.coverage_pct_mean},
            {"coverage_pct_sd", p.coverage_pct_sd},
            {"coverage_pct", p.coverage_pct},
            {"outside_w", p.outside_w},
            {"moved_into_w", p.moved_into_w},
            {"dropped", p.dropped}};
  if (p.coverage_pct_min) e["coverage_pct_min"] = *p.coverage_pct_min;
  return e;
}

json tour_json(const RecordTour& t) {
  return {{"length", t.length},
          {"lower_bound", t.lower_bound ? json(*t.lower_bound) : json(nullptr)},
          {"lower_bound_kind", t.lower_bound_kind},
          {"distances", t.distances},
          {"exact", t.exact},
          {"tsp_seed", t.tsp_seed},
          {"roadmap_nodes", t.roadmap_nodes},
          {"roadmap_edges", t.roadmap_edges}};
}

}  // namespace

std::optional<double> JobRecord::planned_range() const {
  if (!coverage.is_object() || !coverage.contains("range")) return std::nullopt;
  return range_from_json(coverage["range"]);  // validated when read
}

json to_json(const JobRecord& r) {
  json j = {{"job", r.job},
            {"map", r.map},
            {"map_label", r.map_label},
            {"range", range_to_json(r.range)},
            {"disk_vertices", r.disk_vertices},
            {"algorithm", r.algorithm},
            {"planner", r.planner},
            {"params", r.params},
            {"seed", r.seed},
            {"status", r.ok ? "ok" : "failed"}};
  if (r.command) j["command"] = *r.command;
  if (r.ok) {
    j["guards"] = r.guards;
    j["coverage"] = r.coverage;
    if (!r.raw_map.is_null()) j["raw_map"] = r.raw_map;
    if (r.tour) j["tour"] = tour_json(*r.tour);
    j["stats"] = r.stats;
    json position = json::array(), range = json::array();
    for (const auto& p : r.position) position.push_back(position_json(p));
    for (const auto& e : r.range_reduction)
      range.push_back({{"fraction", e.fraction}, {"range", e.range}, {"coverage_pct", e.coverage_pct}});
    j["disturbance"] = {{"position", position}, {"range", range}};
  } else {
    j["error_kind"] = r.error_kind;
    j["error"] = r.error;
    if (!r.error_stage.empty()) j["error_stage"] = r.error_stage;
    if (!r.error_stats.is_null()) j["error_stats"] = r.error_stats;
  }
  if (!r.log.is_null()) j["log"] = r.log;
  if (!r.map_properties.is_null()) j["map_properties"] = r.map_properties;
  j["solution_file"] = r.solution_file.empty() ? json(nullptr) : json(r.solution_file);
  if (!r.timing.is_null()) j["timing_s"] = r.timing;
  return j;
}

JobRecord job_record_from_json(const json& j, const std::string& file, int line) {
  if (!j.is_object()) throw InputError(file, line, "expected a JSON object (one job record per line)");
  const Fields f{j, file, line, ""};
  JobRecord r;
  r.source = file + ":" + std::to_string(line);
  r.job = f.string("job");
  r.map = f.string("map");
  r.map_label = f.string("map_label");
  r.range = f.range("range");
  r.disk_vertices = static_cast<int>(f.integer("disk_vertices", 3));
  r.algorithm = f.string("algorithm");
  r.planner = f.string("planner");
  r.params = f.need("params");
  if (!r.params.is_object()) f.fail("params", "expected an object");
  r.seed = static_cast<std::uint64_t>(f.integer("seed", 0));
  if (j.contains("command") && !j["command"].is_null()) {
    const auto& c = j["command"];
    if (!c.is_array() || c.empty() || !std::all_of(c.begin(), c.end(), [](const json& w) { return w.is_string(); }))
      f.fail("command", "expected a non-empty array of strings");
    r.command = c.get<std::vector<std::string>>();
  }
  const std::string status = f.string("status");
  if (status == "failed") {
    r.ok = false;
    r.error = j.contains("error") && j["error"].is_string() ? j["error"].get<std::string>() : "(no error message)";
    r.error_kind = f.optional_string("error_kind");
    r.error_stage = f.optional_string("error_stage");
    if (j.contains("error_stats")) r.error_stats = j["error_stats"];
  } else if (status == "ok") {
    r.ok = true;
    r.guards = static_cast<int>(f.integer("guards", 0));
    r.coverage = f.object("coverage");
    if (r.coverage.is_object() && r.coverage.contains("range"))
      f.range_value(r.coverage["range"], "coverage.range");
    r.raw_map = f.object("raw_map");
    if (j.contains("tour") && !j["tour"].is_null()) r.tour = parse_tour(j["tour"], f);
    if (j.contains("stats")) r.stats = j["stats"];
    if (j.contains("disturbance") && !j["disturbance"].is_null()) {
      const auto& d = j["disturbance"];
      if (!d.is_object()) f.fail("disturbance", "expected an object or null");
      if (d.contains("position") && !d["position"].is_null()) r.position = parse_position(d["position"], f);
      if (d.contains("range") && !d["range"].is_null()) r.range_reduction = parse_range_reduction(d["range"], f);
    }
  } else {
    f.fail("status", "expected \"ok\" or \"failed\", got \"" + status + "\"");
  }
  if (j.contains("log")) r.log = j["log"];
  if (j.contains("solution_file") && !j["solution_file"].is_null()) {
    if (!j["solution_file"].is_string()) f.fail("solution_file", "expected a string or null");
    const std::filesystem::path path = j["solution_file"].get<std::string>();
    // Relative to the sweep folder and inside it (experiments/README.md: "solutions/JOB.json").
    if (path.empty() || path.is_absolute() || std::find(path.begin(), path.end(), "..") != path.end())
      f.fail("solution_file", "expected a path inside the sweep folder, got \"" + path.string() + "\"");
    if (r.ok) r.solution_file = path.string();
  }
  r.map_properties = f.object("map_properties");
  if (j.contains("timing_s") && j["timing_s"].is_object()) r.timing = j["timing_s"];
  return r;
}

}  // namespace vigil::experiments
