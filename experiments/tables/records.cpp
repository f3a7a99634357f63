#include "experiments/tables/records.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "common/input_error.hpp"
#include "common/range_json.hpp"

namespace vigil::experiments::tables {

namespace {

using nlohmann::json;

// Field access that names the field and the problem in the error.
struct Fields {
  const json& j;
  const std::string& file;
  int line;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(file, line, "field \"" + key + "\": " + problem);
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
  double number(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "expected a number, got " + v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "not finite");
    return x;
  }
  double number(const std::string& key) const { return number(need(key), key); }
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
};

std::vector<PositionDisturbance> parse_position(const json& list, const Fields& outer) {
  if (!list.is_array()) outer.fail("disturbance.position", "expected an array");
  std::vector<PositionDisturbance> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "disturbance.position[" + std::to_string(i) + "]";
    if (!list[i].is_object()) outer.fail(at, "expected an object");
    const Fields f{list[i], outer.file, outer.line};
    auto get = [&](const char* key) { return f.number(list[i].contains(key) ? list[i][key] : json(), at + "." + key); };
    PositionDisturbance p;
    p.sigma_a = get("sigma_a");
    p.sigma_r = get("sigma_r");
    p.coverage_pct_mean = get("coverage_pct_mean");
    p.coverage_pct_sd = list[i].contains("coverage_pct_sd") ? get("coverage_pct_sd") : 0.0;
    p.mode = list[i].value("mode", std::string("per_guard"));
    p.outside = list[i].value("outside", std::string("nearest"));
    p.repetitions = list[i].contains("repetitions") ? static_cast<int>(f.integer(list[i]["repetitions"], at + ".repetitions", 1)) : 0;
    p.moved_into_w = list[i].contains("moved_into_w") ? static_cast<int>(f.integer(list[i]["moved_into_w"], at + ".moved_into_w", 0)) : 0;
    p.dropped = list[i].contains("dropped") ? static_cast<int>(f.integer(list[i]["dropped"], at + ".dropped", 0)) : 0;
    out.push_back(p);
  }
  return out;
}

std::vector<RangeReduction> parse_range_reduction(const json& list, const Fields& outer) {
  if (!list.is_array()) outer.fail("disturbance.range", "expected an array");
  std::vector<RangeReduction> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "disturbance.range[" + std::to_string(i) + "]";
    if (!list[i].is_object()) outer.fail(at, "expected an object");
    auto get = [&](const char* key) { return outer.number(list[i].contains(key) ? list[i][key] : json(), at + "." + key); };
    RangeReduction r;
    r.fraction = get("fraction");
    r.coverage_pct = get("coverage_pct");
    r.range = list[i].contains("range") ? get("range") : 0.0;
    if (r.fraction <= 0 || r.fraction > 1) outer.fail(at + ".fraction", "must lie in (0, 1]");
    out.push_back(r);
  }
  return out;
}

}  // namespace

namespace {
// nlohmann's message without its "[json.exception.out_of_range.406] " tag.
std::string without_tag(const std::string& what) {
  const auto end = what.find("] ");
  return what.rfind("[json.exception", 0) == 0 && end != std::string::npos ? what.substr(end + 2) : what;
}
}  // namespace

JobRecord parse_record(const json& j, const std::string& file, int line) {
  if (!j.is_object()) throw InputError(file, line, "expected a JSON object (one job record per line)");
  const Fields f{j, file, line};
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
  const std::string status = f.string("status");
  if (status == "failed") {
    r.ok = false;
    r.error = j.contains("error") && j["error"].is_string() ? j["error"].get<std::string>() : "(no error message)";
    r.error_kind = j.contains("error_kind") && j["error_kind"].is_string() ? j["error_kind"].get<std::string>() : "";
    r.error_stage = j.contains("error_stage") && j["error_stage"].is_string() ? j["error_stage"].get<std::string>() : "";
  } else if (status == "ok") {
    r.ok = true;
    r.guards = static_cast<int>(f.integer("guards", 0));
    if (j.contains("tour") && !j["tour"].is_null()) {
      if (!j["tour"].is_object()) f.fail("tour", "expected an object or null");
      const double length = f.number(j["tour"].contains("length") ? j["tour"]["length"] : json(), "tour.length");
      if (length < 0) f.fail("tour.length", "must not be negative");
      r.tour_length = length;
    }
    if (j.contains("coverage") && j["coverage"].is_object() && j["coverage"].contains("range"))
      r.planned_range = f.range_value(j["coverage"]["range"], "coverage.range");
    if (j.contains("solution_file") && !j["solution_file"].is_null()) {
      if (!j["solution_file"].is_string()) f.fail("solution_file", "expected a string or null");
      const std::filesystem::path file = j["solution_file"].get<std::string>();
      // Relative to the sweep folder and inside it (experiments/README.md: "solutions/JOB.json").
      if (file.empty() || file.is_absolute() || std::find(file.begin(), file.end(), "..") != file.end())
        f.fail("solution_file", "expected a path inside the sweep folder, got \"" + file.string() + "\"");
      r.solution_file = file.string();
    }
    if (j.contains("disturbance") && !j["disturbance"].is_null()) {
      const auto& d = j["disturbance"];
      if (!d.is_object()) f.fail("disturbance", "expected an object or null");
      if (d.contains("position") && !d["position"].is_null()) r.position = parse_position(d["position"], f);
      if (d.contains("range") && !d["range"].is_null()) r.range_reduction = parse_range_reduction(d["range"], f);
    }
  } else {
    f.fail("status", "expected \"ok\" or \"failed\", got \"" + status + "\"");
  }
  if (j.contains("map_properties") && !j["map_properties"].is_null()) {
    if (!j["map_properties"].is_object()) f.fail("map_properties", "expected an object or null");
    r.map_properties = j["map_properties"];
  }
  if (j.contains("timing_s") && j["timing_s"].is_object()) r.timing = j["timing_s"];
  return r;
}

std::vector<JobRecord> load_runs(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "cannot open (is this a sweep output directory?)");
  std::vector<JobRecord> records;
  std::map<std::string, int> first_line;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    // getline stops at end of file without a newline only on the last, unterminated line: what
    // a writer killed mid-line leaves behind.
    const bool unterminated = in.eof();
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    json j;
    try {
      j = json::parse(text);
    } catch (const json::parse_error& e) {
      throw InputError(file.string(), line,
                       std::string(unterminated ? "torn last line (a sweep killed mid-write?): " : "invalid JSON: ") + e.what());
    } catch (const json::exception& e) {  // out_of_range.406: a number such as 1e400
      throw InputError(file.string(), line, "invalid JSON (numbers must fit a double): " + without_tag(e.what()));
    }
    JobRecord record;
    try {
      record = parse_record(j, file.string(), line);
    } catch (const json::exception& e) {  // a field of the wrong JSON type that no check above named
      throw InputError(file.string(), line, "malformed job record: " + without_tag(e.what()));
    }
    const auto [it, inserted] = first_line.emplace(record.job, line);
    if (!inserted)
      throw InputError(file.string(), line, "duplicate job id \"" + record.job + "\" (first on line " + std::to_string(it->second) + ")");
    records.push_back(std::move(record));
  }
  if (records.empty()) throw InputError(file.string(), 0, "no job records");
  std::sort(records.begin(), records.end(), [](const JobRecord& a, const JobRecord& b) { return a.job < b.job; });
  return records;
}

bool is_cpp_reference(const JobRecord& r) {
  if (r.planner != "cpp") return false;
  const auto it = r.params.find("reduce");
  return it == r.params.end() || (it->is_boolean() && !it->get<bool>());
}

std::string cpp_partition(const JobRecord& r) {
  const auto it = r.params.find("partition");
  return it != r.params.end() && it->is_string() ? it->get<std::string>() : "not recorded";
}

std::optional<int> rds_samples(const JobRecord& r) {
  if (r.planner != "rds") return std::nullopt;
  const auto reduce = r.params.find("reduce");
  if (reduce != r.params.end() && reduce->is_boolean() && reduce->get<bool>()) return std::nullopt;
  const auto m = r.params.find("samples");
  if (m == r.params.end() || !m->is_number_integer()) return std::nullopt;
  return m->get<int>();
}

}  // namespace vigil::experiments::tables
