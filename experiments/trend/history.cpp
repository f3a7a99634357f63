#include "experiments/trend/history.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/input_error.hpp"
#include "common/output_file.hpp"

namespace vigil::experiments::trend {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::set<std::string> kStringFields = {"benchmark", "commit", "commit_date", "date", "machine", "subset", "tree"};
const std::set<std::string> kNumberFields = {"load_start", "load_end", "median_s", "mad_s", "min_s", "max_s"};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file.string(), 0, "cannot read");
  return text.str();
}

// Google Benchmark writes a counter that is not a number as a bare NaN, Infinity or -Infinity
// (e.g. bm_tsp's gap_opt_pct without a known optimum), which JSON does not allow: outside strings
// those become null, which is what they mean here.
std::string without_non_finite(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) out += text[++i];
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    bool replaced = false;
    for (const std::string_view word : {"-Infinity", "Infinity", "NaN"})
      if (text.compare(i, word.size(), word) == 0) {
        out += "null";
        i += word.size() - 1;
        replaced = true;
        break;
      }
    if (!replaced) out += c;
  }
  return out;
}

json read_json(const fs::path& file) {
  try {
    return json::parse(without_non_finite(read_text(file)));
  } catch (const json::parse_error& e) {
    throw InputError(file.string(), 0, std::string("not JSON: ") + e.what());
  }
}

// Google Benchmark's time units.
double unit_seconds(const std::string& unit, const std::string& file, const std::string& name) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  throw InputError(file, 0, "benchmarks: " + name + ": unknown time_unit '" + unit + "'");
}

const json& member(const json& object, const std::string& key, const std::string& file, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) throw InputError(file, 0, where + ": missing \"" + key + "\"");
  return object[key];
}

std::string string_member(const json& object, const std::string& key, const std::string& file, const std::string& where) {
  const auto& v = member(object, key, file, where);
  if (!v.is_string()) throw InputError(file, 0, where + "." + key + ": expected a string");
  return v.get<std::string>();
}

double number_member(const json& object, const std::string& key, const std::string& file, const std::string& where) {
  const auto& v = member(object, key, file, where);
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(file, 0, where + "." + key + ": expected a number");
  return v.get<double>();
}

}  // namespace

std::string format_entry(const Entry& e) {
  // nlohmann::json objects keep their keys sorted: the same entry always gives the same line.
  json j = {{"benchmark", e.benchmark}, {"commit", e.commit},   {"commit_date", e.commit_date},
            {"date", e.date},           {"load_end", e.load_end}, {"load_start", e.load_start},
            {"machine", e.machine},     {"mad_s", e.mad_s},     {"max_s", e.max_s},
            {"median_s", e.median_s},   {"min_s", e.min_s},     {"repetitions", e.repetitions},
            {"subset", e.subset},       {"tree", e.tree}};
  return j.dump();
}

Entry parse_entry(std::string_view text, const std::string& file, int line) {
  auto fail = [&](const std::string& problem) { throw InputError(file, line, problem); };
  if (text.empty()) fail("empty line (one JSON object per line)");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    fail(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) fail("expected a JSON object");
  for (const auto& [key, value] : j.items())
    if (!kStringFields.count(key) && !kNumberFields.count(key) && key != "repetitions") fail("unknown field \"" + key + "\"");
  Entry e;
  std::map<std::string, std::string*> strings = {{"benchmark", &e.benchmark}, {"commit", &e.commit}, {"commit_date", &e.commit_date},
                                                 {"date", &e.date},           {"machine", &e.machine}, {"subset", &e.subset},
                                                 {"tree", &e.tree}};
  for (const auto& [key, target] : strings) {
    if (!j.contains(key)) fail("missing \"" + key + "\"");
    if (!j[key].is_string() || j[key].get<std::string>().empty()) fail("\"" + key + "\": expected a non-empty string");
    *target = j[key].get<std::string>();
  }
  std::map<std::string, double*> numbers = {{"load_start", &e.load_start}, {"load_end", &e.load_end}, {"median_s", &e.median_s},
                                            {"mad_s", &e.mad_s},           {"min_s", &e.min_s},       {"max_s", &e.max_s}};
  for (const auto& [key, target] : numbers) {
    if (!j.contains(key)) fail("missing \"" + key + "\"");
    if (!j[key].is_number() || !std::isfinite(j[key].get<double>()) || j[key].get<double>() < 0)
      fail("\"" + key + "\": expected a non-negative number");
    *target = j[key].get<double>();
  }
  if (!j.contains("repetitions")) fail("missing \"repetitions\"");
  if (!j["repetitions"].is_number_integer() || j["repetitions"].get<long long>() < 1 || j["repetitions"].get<long long>() > 1000000)
    fail("\"repetitions\": expected an integer >= 1");
  e.repetitions = static_cast<int>(j["repetitions"].get<long long>());
  if (e.subset != "quick" && e.subset != "full") fail("\"subset\": expected \"quick\" or \"full\", got \"" + e.subset + "\"");
  if (e.tree != "clean" && e.tree != "dirty") fail("\"tree\": expected \"clean\" or \"dirty\", got \"" + e.tree + "\"");
  if (!(e.min_s > 0 && e.min_s <= e.median_s && e.median_s <= e.max_s)) fail("times: expected 0 < min_s <= median_s <= max_s");
  return e;
}

History read_history(const fs::path& file) {
  const std::string text = read_text(file);
  History h;
  h.suite = file.stem().string();
  std::size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    ++line;
    h.entries.push_back(parse_entry(std::string_view(text).substr(begin, end - begin), file.string(), line));
    begin = end + 1;
  }
  return h;
}

std::vector<History> read_history_dir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), 0, "not a directory");
  std::vector<fs::path> files;
  for (const auto& item : fs::directory_iterator(dir))
    if (item.path().extension() == ".jsonl") files.push_back(item.path());
  std::sort(files.begin(), files.end());
  std::vector<History> out;
  for (const auto& f : files) out.push_back(read_history(f));
  return out;
}

std::vector<History> read_run(const fs::path& dir, std::vector<std::string>* skipped) {
  const fs::path run_file = dir / "run.json";
  const std::string rf = run_file.string();
  const json run = read_json(run_file);
  if (!run.is_object()) throw InputError(rf, 0, "expected a JSON object");
  Entry base;
  base.commit = string_member(run, "commit", rf, "run");
  base.commit_date = string_member(run, "commit_date", rf, "run");
  base.tree = string_member(run, "tree", rf, "run");
  base.machine = string_member(run, "machine", rf, "run");
  base.subset = string_member(run, "subset", rf, "run");
  if (string_member(run, "metric", rf, "run") != "cpu") throw InputError(rf, 0, "run.metric: only \"cpu\" is recorded");
  const json& suites = member(run, "suites", rf, "run");
  if (!suites.is_object() || suites.empty()) throw InputError(rf, 0, "run.suites: expected a non-empty object");
  std::vector<History> out;
  for (const auto& [suite, info] : suites.items()) {
    const std::string where = "run.suites." + suite;
    Entry meta = base;
    meta.date = string_member(info, "date", rf, where);
    meta.load_start = number_member(info, "load_start", rf, where);
    meta.load_end = number_member(info, "load_end", rf, where);
    const fs::path bm_file = dir / (suite + ".json");
    const std::string bf = bm_file.string();
    const json doc = read_json(bm_file);
    if (!doc.is_object() || !doc.contains("benchmarks") || !doc["benchmarks"].is_array())
      throw InputError(bf, 0, "not Google Benchmark JSON (no \"benchmarks\" list)");
    std::map<std::string, std::vector<double>> times;  // by name: sorted, whatever the interleaving
    for (std::size_t i = 0; i < doc["benchmarks"].size(); ++i) {
      const json& b = doc["benchmarks"][i];
      const std::string at = "benchmarks[" + std::to_string(i) + "]";
      const std::string name = b.is_object() && b.contains("run_name") ? string_member(b, "run_name", bf, at) : string_member(b, "name", bf, at);
      if (b.value("error_occurred", false)) {
        if (skipped) skipped->push_back(suite + ": " + name + ": " + b.value("error_message", std::string("error")));
        continue;
      }
      if (b.value("run_type", std::string("iteration")) != "iteration") continue;  // aggregates: recomputed here
      const double scale = unit_seconds(b.value("time_unit", std::string("ns")), bf, name);
      const double t = number_member(b, "cpu_time", bf, at) * scale;
      if (!(t > 0)) throw InputError(bf, 0, at + ".cpu_time: expected a positive time");
      times[name].push_back(t);
    }
    History h;
    h.suite = suite;
    for (auto& [name, xs] : times) {
      Entry e = meta;
      e.benchmark = name;
      e.median_s = median(xs);
      e.mad_s = mad(xs);
      e.min_s = *std::min_element(xs.begin(), xs.end());
      e.max_s = *std::max_element(xs.begin(), xs.end());
      e.repetitions = static_cast<int>(xs.size());
      h.entries.push_back(std::move(e));
    }
    out.push_back(std::move(h));
  }
  return out;
}

std::size_t append_run(const fs::path& history_dir, const std::vector<History>& run) {
  std::error_code ec;
  if (!fs::is_directory(history_dir, ec)) throw InputError(history_dir.string(), 0, "not a directory");
  // Everything is checked before anything is written: a refused run leaves every file as it was.
  std::vector<std::pair<fs::path, std::string>> writes;
  std::size_t lines = 0;
  for (const auto& suite : run) {
    const fs::path file = history_dir / (suite.suite + ".jsonl");
    std::string text;
    if (fs::exists(file)) {
      const History old = read_history(file);
      for (std::size_t i = 0; i < old.entries.size(); ++i)
        for (const auto& e : suite.entries)
          if (old.entries[i].benchmark == e.benchmark && old.entries[i].commit == e.commit && old.entries[i].date == e.date)
            throw InputError(file.string(), static_cast<int>(i + 1),
                             "this run (" + e.commit + ", " + e.date + ") is already recorded here");
      text = read_text(file);
      if (!text.empty() && text.back() != '\n') text += '\n';
    }
    for (const auto& e : suite.entries) {
      text += format_entry(e) + "\n";
      ++lines;
    }
    writes.emplace_back(file, std::move(text));
  }
  for (const auto& [file, text] : writes) write_output_file(file, text);
  return lines;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mad(const std::vector<double>& values) {
  if (values.size() < 2) return 0;
  const double m = median(values);
  std::vector<double> d;
  for (double x : values) d.push_back(std::abs(x - m));
  return median(d);
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::ok: return "ok";
    case Verdict::regression: return "REGRESSION";
    case Verdict::faster: return "faster";
    case Verdict::too_few: return "too few entries";
  }
  return "?";
}

Check check(const std::vector<double>& previous_medians, double value, const Rule& rule) {
  Check c;
  c.value = value;
  const std::size_t take = std::min(rule.window, previous_medians.size());
  const std::vector<double> window(previous_medians.end() - static_cast<std::ptrdiff_t>(take), previous_medians.end());
  c.previous = window.size();
  if (window.size() < rule.min_entries) return c;
  c.centre = median(window);
  // 1.4826 * MAD is the standard deviation of normal noise, estimated robustly.
  c.half = std::max(rule.c * 1.4826 * mad(window), rule.floor * c.centre);
  const auto [lo, hi] = std::minmax_element(window.begin(), window.end());
  c.verdict = value > c.centre + c.half && value > *hi   ? Verdict::regression
              : value < c.centre - c.half && value < *lo ? Verdict::faster
                                                          : Verdict::ok;
  return c;
}

std::vector<BenchmarkCheck> check_history(const History& history, const Rule& rule) {
  std::map<std::string, std::vector<const Entry*>> by_name;
  for (const auto& e : history.entries) by_name[e.benchmark].push_back(&e);
  std::vector<BenchmarkCheck> out;
  for (const auto& [name, list] : by_name) {
    const Entry& newest = *list.back();
    std::vector<double> previous;
    for (std::size_t i = 0; i + 1 < list.size(); ++i)
      if (list[i]->subset == newest.subset) previous.push_back(list[i]->median_s);
    out.push_back({name, newest.commit, check(previous, newest.median_s, rule)});
  }
  return out;
}

std::vector<BenchmarkCheck> check_every_entry(const History& history, const Rule& rule) {
  std::vector<BenchmarkCheck> out;
  for (std::size_t i = 0; i < history.entries.size(); ++i) {
    const Entry& e = history.entries[i];
    std::vector<double> previous;
    for (std::size_t j = 0; j < i; ++j)
      if (history.entries[j].benchmark == e.benchmark && history.entries[j].subset == e.subset) previous.push_back(history.entries[j].median_s);
    out.push_back({e.benchmark, e.commit, check(previous, e.median_s, rule)});
  }
  return out;
}

}  // namespace vigil::experiments::trend
