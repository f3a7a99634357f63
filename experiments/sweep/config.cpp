#include "experiments/sweep/config.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/json_input.hpp"
#include "common/range_json.hpp"
#include "geometry/map/map_source.hpp"
#include "planners/registry.hpp"

namespace vigil::sweep {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using json = nlohmann::json;

// A value in the document with its JSON path, so that every complaint names where it is.
class Node {
 public:
  Node(const json& value, std::string path, const std::string& source) : v_(value), path_(std::move(path)), source_(source) {}

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(source_, 0, path_ + ": " + problem); }
  const json& value() const { return v_; }
  const std::string& path() const { return path_; }

  Node at(const std::string& key) const { return {v_.at(key), path_ + "." + key, source_}; }
  Node at(std::size_t i) const { return {v_.at(i), path_ + "[" + std::to_string(i) + "]", source_}; }
  bool has(const std::string& key) const { return v_.is_object() && v_.contains(key); }

  // An object whose keys all appear in `allowed`; `required` must be present.
  void object(const std::set<std::string>& allowed, const std::set<std::string>& required = {}) const {
    if (!v_.is_object()) fail("expected an object, got " + type());
    for (const auto& [key, value] : v_.items())
      if (!allowed.count(key)) {
        std::string known;
        for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
        fail("unknown key \"" + key + "\" (known: " + known + ")");
      }
    for (const auto& key : required)
      if (!v_.contains(key)) fail("missing required key \"" + key + "\"");
  }
  std::size_t nonempty_array() const {
    if (!v_.is_array()) fail("expected a list, got " + type());
    if (v_.empty()) fail("expected a non-empty list");
    return v_.size();
  }
  std::string string() const {
    if (!v_.is_string()) fail("expected a string, got " + type());
    return v_.get<std::string>();
  }
  bool boolean() const {
    if (!v_.is_boolean()) fail("expected true or false, got " + type());
    return v_.get<bool>();
  }
  double number(double min, bool strict, const std::string& what = "a number") const {
    if (!v_.is_number()) fail("expected " + what + ", got " + type());
    const double x = v_.get<double>();
    if (!std::isfinite(x) || (strict ? !(x > min) : !(x >= min)))
      fail("expected " + what + (strict ? " > " : " >= ") + fmt(min) + ", got " + v_.dump());
    return x;
  }
  long long integer(long long min, long long max = std::numeric_limits<long long>::max()) const {
    const std::string what = "integer >= " + std::to_string(min) +
                             (max < std::numeric_limits<long long>::max() ? " and <= " + std::to_string(max) : "");
    if (!v_.is_number_integer()) fail("expected " + what + ", got " + (v_.is_number() ? v_.dump() : type()));
    if (v_.is_number_unsigned() && v_.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) fail("expected " + what);
    const long long x = v_.get<long long>();
    if (x < min || x > max) fail("expected " + what + ", got " + v_.dump());
    return x;
  }
  std::uint64_t unsigned_integer() const {
    if (!v_.is_number_integer() || (v_.is_number_integer() && !v_.is_number_unsigned() && v_.get<long long>() < 0))
      fail("expected an integer >= 0, got " + (v_.is_number() ? v_.dump() : type()));
    return v_.get<std::uint64_t>();
  }
  // A visibility range: a positive number of metres or "inf".
  double range() const {
    if (const auto d = range_from_json(v_)) return *d;
    if (!v_.is_number()) fail("expected a positive number of metres or \"inf\", got " + v_.dump());
    return number(0, true, "a range in metres");  // fails with the bound
  }
  std::string type() const { return v_.type_name(); }

 private:
  static std::string fmt(double x) { return range_to_text(x); }
  const json& v_;
  std::string path_;
  const std::string& source_;
};

// Labels become path components of job ids and solution file names.
std::string label(const Node& node) {
  const std::string text = node.string();
  if (text.empty()) node.fail("expected a non-empty label");
  for (const char c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '+' || c == '=' ||
          c == ',' || c == '@'))
      node.fail("label \"" + text + "\" may only contain letters, digits and - _ . + = , @");
  if (text == "." || text == "..") node.fail("label \"" + text + "\" is reserved");
  return text;
}

std::string default_map_label(const std::string& spec) {
  const std::string prefix = "generated:";
  if (spec.rfind(prefix, 0) == 0) {
    std::string rest = spec.substr(prefix.size());
    for (char& c : rest)
      if (c == ':') c = '-';
    return rest;  // generated:office:1 -> office-1
  }
  return std::filesystem::path(spec).stem().string();
}

std::vector<std::uint64_t> seeds(const Node& node) {
  std::vector<std::uint64_t> out;
  if (node.value().is_number()) {
    const long long count = node.integer(1, 1000000);
    for (long long s = 1; s <= count; ++s) out.push_back(static_cast<std::uint64_t>(s));
    return out;
  }
  if (!node.value().is_array()) node.fail("expected a count (integer >= 1) or a list of seeds, got " + node.type());
  const std::size_t n = node.nonempty_array();
  std::set<std::uint64_t> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = node.at(i).unsigned_integer();
    if (!seen.insert(s).second) node.at(i).fail("duplicate seed " + std::to_string(s));
    out.push_back(s);
  }
  return out;
}

json seeds_json(const std::vector<std::uint64_t>& seeds) { return json(seeds); }

std::vector<BoundaryRule> boundary_rules(const Node& node) {
  if (!node.value().is_array()) node.fail("expected a list of {\"range\"|\"up_to\", \"b\"} rules, got " + node.type());
  std::vector<BoundaryRule> rules;
  for (std::size_t i = 0; i < node.value().size(); ++i) {
    const Node rule = node.at(i);
    rule.object({"range", "up_to", "b"}, {"b"});
    BoundaryRule r;
    if (rule.has("range") == rule.has("up_to")) rule.fail("expected exactly one of \"range\" and \"up_to\"");
    if (rule.has("range")) r.range = rule.at("range").range();
    if (rule.has("up_to")) r.up_to = rule.at("up_to").range();
    r.b = rule.at("b").number(0, true, "a boundary distance b in metres");
    rules.push_back(r);
  }
  return rules;
}

json boundary_json(const std::vector<BoundaryRule>& rules) {
  json out = json::array();
  for (const auto& r : rules) {
    json j = {{"b", r.b}};
    if (r.range) j["range"] = range_to_json(*r.range);
    if (r.up_to) j["up_to"] = range_to_json(*r.up_to);
    out.push_back(j);
  }
  return out;
}

// Checked against the planner's declarations (planners/params.hpp), each value at its own path.
json algorithm_params(const Node& node, const std::string& planner) {
  if (!node.value().is_object()) node.fail("expected an object of planner parameters, got " + node.type());
  const planners::ParamSpecs specs = planners::all_param_specs(*planners::make_planner(planner));
  json params = json::object();
  for (const auto& [key, value] : node.value().items()) {
    const Node p = node.at(key);
    const planners::ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      p.fail("planner \"" + planner + "\" has no parameter \"" + key + "\" (known: " + known + ")");
    }
    json v = value;
    const json& d = spec->default_value;
    // JSON has one number type; a float parameter written as 1 means 1.0.
    if (d.is_number_float() && v.is_number_integer()) v = v.get<double>();
    if (d.is_number_integer() && !v.is_number_integer())
      p.fail("expected an integer, got " + (v.is_number() ? v.dump() : std::string(v.type_name())));
    if (d.is_number_float() && !v.is_number()) p.fail("expected a number, got " + std::string(v.type_name()));
    if (d.is_boolean() && !v.is_boolean()) p.fail("expected true or false, got " + std::string(v.type_name()));
    if (d.is_string() && !v.is_string()) p.fail("expected a string, got " + std::string(v.type_name()));
    try {
      planners::check_value(*spec, v);
    } catch (const planners::ParamError& e) {
      p.fail(e.what());
    }
    params[key] = v;
  }
  try {  // the planner's checks across parameters
    planners::resolve_params(planner, params);
  } catch (const planners::ParamError& e) {
    node.fail(e.what());
  }
  return params;
}

// An algorithm entry's "command" (a list of strings, relative paths resolved against the config's
// folder) and "timeout_s" (seconds > 0, external::kDefaultTimeout when absent).
external::Command external_command(const Node& entry, const std::filesystem::path& config_dir) {
  const Node command = entry.at("command");
  const std::size_t n = command.nonempty_array();
  std::vector<std::string> argv;
  for (std::size_t k = 0; k < n; ++k) argv.push_back(command.at(k).string());
  external::Command out;
  try {
    out.argv = external::resolve_command(argv, config_dir);
  } catch (const std::invalid_argument& e) {
    // "command[K]: problem" -> the node of word K
    const std::string what = e.what();
    const auto open = what.find('['), close = what.find("]: ");
    if (open != std::string::npos && close != std::string::npos)
      command.at(std::stoul(what.substr(open + 1, close - open - 1))).fail(what.substr(close + 3));
    command.fail(what);
  }
  if (entry.has("timeout_s")) {
    out.timeout_s = entry.at("timeout_s").number(0, true, "a time limit in seconds");
    if (out.timeout_s > 1e7) entry.at("timeout_s").fail("expected at most 1e7 seconds, got " + entry.at("timeout_s").value().dump());
  }
  return out;
}

const std::set<std::string> kPlannerNames = [] {
  const auto names = planners::planner_names();
  return std::set<std::string>(names.begin(), names.end());
}();

}  // namespace

tsp::LkOptions TspConfig::lk() const {
  tsp::LkOptions o;
  o.seed = seed;
  o.kicks = kicks;
  o.time_limit = time_limit;
  return o;
}

bool DisturbanceConfig::position_applies(double range) const {
  if (position.empty()) return false;
  if (position_ranges.empty()) return true;
  for (const double d : position_ranges)
    if (d == range) return true;
  return false;
}

const std::vector<double>* DisturbanceConfig::fractions_for(double range) const {
  for (const auto& r : range_reduction)
    if (r.range == range) return &r.fractions;
  return nullptr;
}

std::optional<double> SweepConfig::boundary_for(std::size_t map, double range) const {
  for (const auto& rule : maps.at(map).bp_boundary) {
    if (rule.range && *rule.range == range) return rule.b;
    if (rule.up_to && range <= *rule.up_to) return rule.b;
  }
  return std::nullopt;
}

std::vector<BoundaryRule> paper_boundary_rules(const std::string& label) {
  // Table 4 (d = inf falls in the "d > 2 m" column, experiment_setup.json's interpretation).
  auto table4 = [](double small, double large) {
    return std::vector<BoundaryRule>{{std::nullopt, 2.0, small}, {std::nullopt, kInf, large}};
  };
  if (label == "jh") return table4(1.0, 1.5);
  if (label == "ta") return table4(1.0, 3.0);
  if (label == "pb") return table4(1.0, 2.0);
  // Appendix B (appendixB_examples.csv) states b only at the range it shows.
  if (label == "dense") return {{4.0, std::nullopt, 0.5}};
  if (label == "potholes") return {{2.0, std::nullopt, 1.0}};
  return {};
}

SweepConfig parse_config(const json& document, const std::string& source, const std::filesystem::path& maps_dir) {
  SweepConfig c;
  c.source = source;
  const auto config_dir = std::filesystem::absolute(std::filesystem::path(source)).parent_path();
  const Node root(document, "$", c.source);
  root.object({"description", "maps", "ranges", "disk_vertices", "workspace", "algorithms", "seeds", "tsp",
               "disturbance", "outputs"},
              {"maps", "ranges", "algorithms", "seeds"});
  json resolved = json::object();
  if (root.has("description")) c.description = root.at("description").string();
  resolved["description"] = c.description;

  // Ranges first: map boundary tables and disturbance settings refer to them.
  const Node ranges = root.at("ranges");
  for (std::size_t i = 0, n = ranges.nonempty_array(); i < n; ++i) {
    const double d = ranges.at(i).range();
    for (const double seen : c.ranges)
      if (seen == d) ranges.at(i).fail("duplicate range " + range_to_text(d));
    c.ranges.push_back(d);
  }
  resolved["ranges"] = json::array();
  for (const double d : c.ranges) resolved["ranges"].push_back(range_to_json(d));

  if (root.has("disk_vertices")) c.disk_vertices = static_cast<int>(root.at("disk_vertices").integer(3, 100000));
  resolved["disk_vertices"] = c.disk_vertices;

  c.workspace.relevance = 0.05;  // the paper filters every map with r = 5 cm (Sect. 5)
  if (root.has("workspace")) {
    const Node w = root.at("workspace");
    w.object({"relevance", "robot_radius", "repair", "filter"});
    if (w.has("relevance")) c.workspace.relevance = w.at("relevance").number(0, false, "a relevance r in metres");
    if (w.has("robot_radius")) c.workspace.robot_radius = w.at("robot_radius").number(0, false, "a radius in metres");
    if (w.has("repair")) c.repair = w.at("repair").boolean();
    if (w.has("filter")) {
      const std::string mode = w.at("filter").string();
      if (mode != "paper" && mode != "inside") w.at("filter").fail("expected \"paper\" or \"inside\", got \"" + mode + "\"");
      c.workspace.inside_filter = mode == "inside";
    }
  }
  resolved["workspace"] = {{"relevance", c.workspace.relevance}, {"robot_radius", c.workspace.robot_radius}};
  // Written only when on, so that folders of sweeps from before the option still --resume.
  if (c.repair) resolved["workspace"]["repair"] = true;
  if (c.workspace.inside_filter) resolved["workspace"]["filter"] = "inside";

  const Node maps = root.at("maps");
  std::set<std::string> map_labels;
  resolved["maps"] = json::array();
  for (std::size_t i = 0, n = maps.nonempty_array(); i < n; ++i) {
    const Node m = maps.at(i);
    MapEntry entry;
    std::optional<Node> label_node, boundary_node;
    if (m.value().is_string()) {
      entry.spec = m.string();
    } else {
      m.object({"map", "label", "bp_boundary", "ranges"}, {"map"});
      entry.spec = m.at("map").string();
      if (m.has("label")) label_node.emplace(m.at("label"));
      if (m.has("bp_boundary")) boundary_node.emplace(m.at("bp_boundary"));
    }
    const Node spec_node = m.value().is_string() ? m : m.at("map");
    if (entry.spec.empty()) spec_node.fail("expected a map path or generated:KIND:SEED");
    entry.label = label_node ? label(*label_node) : default_map_label(entry.spec);
    if (!label_node) {
      try {
        label(Node(json(entry.label), spec_node.path(), c.source));
      } catch (const InputError&) {
        spec_node.fail("the map's file stem \"" + entry.label + "\" is not a valid label; give one with \"label\"");
      }
    }
    if (!map_labels.insert(entry.label).second)
      (label_node ? *label_node : spec_node).fail("duplicate map label \"" + entry.label + "\"");
    entry.bp_boundary = boundary_node ? boundary_rules(*boundary_node) : paper_boundary_rules(entry.label);
    // A map may run at a subset of the ranges (a 50,000 m^2 map at d = 1 m needs 10^4 guards).
    entry.ranges = c.ranges;
    if (m.has("ranges")) {
      const Node r = m.at("ranges");
      entry.ranges.clear();
      for (std::size_t k = 0, n = r.nonempty_array(); k < n; ++k) {
        const double d = r.at(k).range();
        if (std::find(c.ranges.begin(), c.ranges.end(), d) == c.ranges.end())
          r.at(k).fail("range " + range_to_text(d) + " is not one of $.ranges");
        if (std::find(entry.ranges.begin(), entry.ranges.end(), d) != entry.ranges.end())
          r.at(k).fail("duplicate range " + range_to_text(d));
        entry.ranges.push_back(d);
      }
    }
    json map_ranges = json::array();
    for (const double d : entry.ranges) map_ranges.push_back(range_to_json(d));
    try {  // parse it now: a missing or broken map must stop the sweep before it starts
      geometry::resolve_map(entry.spec, maps_dir);
    } catch (const InputError& e) {
      spec_node.fail(e.what());
    }
    resolved["maps"].push_back({{"map", entry.spec},
                                {"label", entry.label},
                                {"bp_boundary", boundary_json(entry.bp_boundary)},
                                {"ranges", map_ranges}});
    c.maps.push_back(std::move(entry));
  }

  c.seeds = seeds(root.at("seeds"));
  resolved["seeds"] = seeds_json(c.seeds);

  const Node algorithms = root.at("algorithms");
  std::set<std::string> algorithm_labels;
  resolved["algorithms"] = json::array();
  for (std::size_t i = 0, n = algorithms.nonempty_array(); i < n; ++i) {
    const Node a = algorithms.at(i);
    a.object({"label", "planner", "command", "timeout_s", "params", "seeds"}, {"label"});
    AlgorithmEntry entry;
    entry.label = label(a.at("label"));
    if (!algorithm_labels.insert(entry.label).second) a.at("label").fail("duplicate algorithm label \"" + entry.label + "\"");
    if (a.has("planner") == a.has("command"))
      a.fail("expected exactly one of \"planner\" (a built-in planner) and \"command\" (an external planner, "
             "planners/EXTERNAL.md)");
    if (a.has("command")) {
      entry.planner = "external";
      entry.command = external_command(a, config_dir);
      if (a.has("params")) {
        // Passed to the command as given: the harness does not know an external planner's params.
        if (!a.at("params").value().is_object()) a.at("params").fail("expected an object, got " + a.at("params").type());
        entry.params = a.at("params").value();
      }
    } else {
      if (a.has("timeout_s")) a.at("timeout_s").fail("applies to a \"command\" entry only");
      entry.planner = a.at("planner").string();
      if (!kPlannerNames.count(entry.planner)) {
        std::string known;
        for (const auto& p : kPlannerNames) known += (known.empty() ? "" : ", ") + p;
        a.at("planner").fail("unknown planner \"" + entry.planner + "\" (known: " + known + ")");
      }
      if (a.has("params")) entry.params = algorithm_params(a.at("params"), entry.planner);
    }
    entry.seeds = a.has("seeds") ? seeds(a.at("seeds")) : c.seeds;
    if (entry.command)
      resolved["algorithms"].push_back({{"label", entry.label},
                                        {"command", entry.command->argv},
                                        {"timeout_s", entry.command->timeout_s},
                                        {"params", entry.params},
                                        {"seeds", seeds_json(entry.seeds)}});
    else
      resolved["algorithms"].push_back(
          {{"label", entry.label}, {"planner", entry.planner}, {"params", entry.params}, {"seeds", seeds_json(entry.seeds)}});
    c.algorithms.push_back(std::move(entry));
  }

  if (root.has("tsp")) {
    const Node t = root.at("tsp");
    t.object({"seed", "kicks", "time_limit", "tangent_pruning"});
    if (t.has("seed")) c.tsp.seed = t.at("seed").unsigned_integer();
    if (t.has("kicks")) c.tsp.kicks = t.at("kicks").integer(-1);
    if (t.has("time_limit")) c.tsp.time_limit = t.at("time_limit").number(0, false, "a number of seconds");
    if (t.has("tangent_pruning")) c.tsp.tangent_pruning = t.at("tangent_pruning").boolean();
  }
  resolved["tsp"] = {{"seed", c.tsp.seed}, {"kicks", c.tsp.kicks}, {"time_limit", c.tsp.time_limit},
                     {"tangent_pruning", c.tsp.tangent_pruning}};

  auto known_range = [&](const Node& node) {
    const double d = node.range();
    for (const double r : c.ranges)
      if (r == d) return d;
    node.fail("range " + range_to_text(d) + " is not one of $.ranges");
  };
  json resolved_disturbance = {{"position", nullptr}, {"range_reduction", json::object()}};
  if (root.has("disturbance")) {
    const Node dist = root.at("disturbance");
    dist.object({"position", "range_reduction"});
    if (dist.has("position") && !dist.at("position").value().is_null()) {
      const Node p = dist.at("position");
      p.object({"sigmas", "unit", "repetitions", "mode", "outside", "ranges"}, {"sigmas", "unit"});
      const std::string unit = p.at("unit").string();
      if (unit != "m" && unit != "cm") p.at("unit").fail("expected \"m\" or \"cm\", got \"" + unit + "\"");
      disturbance::PositionSettings base;
      if (p.has("repetitions")) base.repetitions = static_cast<int>(p.at("repetitions").integer(1, 100000));
      if (p.has("mode")) {
        const auto mode = disturbance::parse_mode(p.at("mode").string());
        if (!mode) p.at("mode").fail("expected \"per_guard\" or \"per_solution_bias\"");
        base.mode = *mode;
      }
      if (p.has("outside")) {
        const auto policy = disturbance::parse_policy(p.at("outside").string());
        if (!policy) p.at("outside").fail("expected \"nearest\", \"sees_nothing\" or \"resample\"");
        base.outside = *policy;
      }
      const Node sigmas = p.at("sigmas");
      json resolved_sigmas = json::array();
      for (std::size_t i = 0, n = sigmas.nonempty_array(); i < n; ++i) {
        const Node s = sigmas.at(i);
        s.object({"sigma_a", "sigma_r"}, {"sigma_a", "sigma_r"});
        auto settings = base;
        // cm -> m by division, so that 14 cm reads back as exactly 0.14.
        const double scale = unit == "cm" ? 100.0 : 1.0;
        settings.sigma_a = s.at("sigma_a").number(0, false, "a standard deviation") / scale;
        settings.sigma_r = s.at("sigma_r").number(0, false, "a standard deviation") / scale;
        c.disturbance.position.push_back(settings);
        resolved_sigmas.push_back({{"sigma_a", settings.sigma_a}, {"sigma_r", settings.sigma_r}});
      }
      json resolved_ranges = "all";
      if (p.has("ranges") && !(p.at("ranges").value().is_string() && p.at("ranges").value() == "all")) {
        const Node r = p.at("ranges");
        if (!r.value().is_array()) r.fail("expected \"all\" or a list of ranges from $.ranges");
        resolved_ranges = json::array();
        for (std::size_t i = 0, n = r.nonempty_array(); i < n; ++i) {
          const double d = known_range(r.at(i));
          c.disturbance.position_ranges.push_back(d);
          resolved_ranges.push_back(range_to_json(d));
        }
      }
      resolved_disturbance["position"] = {{"sigmas", resolved_sigmas},
                                          {"unit", "m"},
                                          {"repetitions", base.repetitions},
                                          {"mode", disturbance::to_string(base.mode)},
                                          {"outside", disturbance::to_string(base.outside)},
                                          {"ranges", resolved_ranges}};
    }
    if (dist.has("range_reduction")) {
      const Node rr = dist.at("range_reduction");
      if (!rr.value().is_object()) rr.fail("expected an object {\"RANGE\": [fractions]}");
      for (const auto& [key, value] : rr.value().items()) {
        const Node fr = rr.at(key);
        // Keys are ranges written as JSON strings: "1", "5", "10".
        double d = 0;
        const auto res = std::from_chars(key.data(), key.data() + key.size(), d);
        if (res.ec != std::errc() || res.ptr != key.data() + key.size() || !(d > 0) || !std::isfinite(d))
          fr.fail("expected a finite range in metres as the key, got \"" + key + "\"");
        if (std::find(c.ranges.begin(), c.ranges.end(), d) == c.ranges.end())
          fr.fail("range " + key + " is not one of $.ranges");
        RangeFractions entry{d, {}};
        for (std::size_t i = 0, n = fr.nonempty_array(); i < n; ++i) {
          const Node f = fr.at(i);
          const double x = f.number(0, true, "a fraction of d");
          if (x > 1) f.fail("expected a fraction of d in (0, 1], got " + f.value().dump());
          entry.fractions.push_back(x);
        }
        resolved_disturbance["range_reduction"][range_to_text(d)] = entry.fractions;
        c.disturbance.range_reduction.push_back(std::move(entry));
      }
      for (std::size_t i = 0; i < c.disturbance.range_reduction.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (c.disturbance.range_reduction[i].range == c.disturbance.range_reduction[j].range)
            rr.fail("range " + range_to_text(c.disturbance.range_reduction[i].range) + " is given twice");
    }
  }
  resolved["disturbance"] = resolved_disturbance;

  if (root.has("outputs")) {
    const Node o = root.at("outputs");
    o.object({"keep_solutions"});
    if (o.has("keep_solutions")) c.keep_solutions = o.at("keep_solutions").boolean();
  }
  resolved["outputs"] = {{"keep_solutions", c.keep_solutions}};
  c.resolved = std::move(resolved);
  return c;
}

SweepConfig parse_config_text(std::string_view text, const std::string& source,
                              const std::filesystem::path& maps_dir) {
  // Syntax errors and numbers that overflow a double (1e400) name the file and line.
  const json document = parse_json_input(std::string(text), source);
  return parse_config(document, source, maps_dir);
}

SweepConfig load_config(const std::filesystem::path& path, const std::filesystem::path& maps_dir) {
  return parse_config_text(read_input_file(path), path.string(), maps_dir);
}

}  // namespace vigil::sweep
