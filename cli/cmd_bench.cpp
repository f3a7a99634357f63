// vigil bench record --history DIR RUN_DIR
// vigil bench trend --history DIR [--against RUN_DIR] [--out DIR]
// The benchmark history of issue 13 §2 (experiments/bench/history/README.md): `record` appends a
// scripts/bench run (RUN_DIR: run.json and bm_*.json) to the per-suite history files; `trend`
// checks each benchmark's newest value against the noise band of its previous entries (with
// --against: a fresh run, not appended, is the newest value), prints the verdict table and with
// --out draws one trend chart per suite (SVG and PNG) and a page showing them all.
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "cli/cli_common.hpp"
#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "experiments/draw/draw.hpp"
#include "experiments/report/report.hpp"
#include "experiments/trend/history.hpp"

namespace vigil::cli {

namespace {

namespace fs = std::filesystem;
namespace trend = experiments::trend;
namespace draw = experiments::draw;
using experiments::report::html_escape;

std::string fmt_time(double s) {
  char out[32];
  if (s >= 1) std::snprintf(out, sizeof out, "%.3g s", s);
  else if (s >= 1e-3) std::snprintf(out, sizeof out, "%.3g ms", s * 1e3);
  else if (s >= 1e-6) std::snprintf(out, sizeof out, "%.3g us", s * 1e6);
  else std::snprintf(out, sizeof out, "%.3g ns", s * 1e9);
  return out;
}

std::string fmt(const char* format, double x) {
  char out[32];
  std::snprintf(out, sizeof out, format, x);
  return out;
}

const trend::Rule kRule{};

std::string rule_text() {
  std::ostringstream out;
  out << "newest median against the median m of the previous " << kRule.window << " entries of the same subset (at least "
      << kRule.min_entries << "): REGRESSION above m + h and above all of them, faster below m - h and below all of them, h = max("
      << kRule.c << " x 1.4826 x MAD, " << static_cast<int>(kRule.floor * 100) << " % of m); CPU time";
  return out.str();
}

int record(const Args& args) {
  po::options_description options("vigil bench record");
  options.add_options()("history", po::value<std::string>()->required(), "history folder (experiments/bench/history)")(
      "run", po::value<std::string>()->required(), "output folder of one scripts/bench run (run.json, bm_*.json)");
  po::positional_options_description positional;
  positional.add("run", 1);
  po::variables_map vm;
  if (!parse_args(args, "vigil bench record --history DIR RUN_DIR", options, positional, vm)) return 0;
  std::vector<std::string> skipped;
  const auto run = trend::read_run(vm["run"].as<std::string>(), &skipped);
  for (const auto& s : skipped) std::cerr << "vigil bench record: not recorded (the benchmark failed): " << s << "\n";
  const std::size_t lines = trend::append_run(vm["history"].as<std::string>(), run);
  std::cout << "recorded " << lines << " benchmarks of " << run.size() << " suites at "
            << (run.empty() || run.front().entries.empty() ? std::string("?") : run.front().entries.front().commit) << " in "
            << vm["history"].as<std::string>() << "\n";
  return 0;
}

struct SuiteView {
  trend::History history;  // with the fresh run's entries last, when there is one
  std::vector<trend::BenchmarkCheck> checks;
};

draw::TrendChart chart_of(const SuiteView& view, const std::string& fresh_commit) {
  // Columns: the recorded runs of this suite in file order, one per (commit, date).
  std::vector<std::pair<std::string, std::string>> runs;
  std::map<std::pair<std::string, std::string>, std::size_t> column;
  for (const auto& e : view.history.entries) {
    const auto key = std::make_pair(e.commit, e.date);
    if (column.emplace(key, runs.size()).second) runs.push_back(key);
  }
  draw::TrendChart chart;
  chart.title = view.history.suite + ": CPU time per benchmark across recorded runs";
  chart.y_label = "time / the benchmark's median over the history (log2)";
  for (std::size_t c = 0; c < runs.size(); ++c)
    chart.columns.push_back(runs[c].first + (!fresh_commit.empty() && c + 1 == runs.size() ? "\n(new)" : ""));
  std::map<std::string, std::vector<const trend::Entry*>> by_name;
  for (const auto& e : view.history.entries) by_name[e.benchmark].push_back(&e);
  std::set<std::string> flagged;
  for (const auto& c : view.checks)
    if (c.check.verdict == trend::Verdict::regression) flagged.insert(c.benchmark);
  for (const auto& [name, list] : by_name) {
    std::vector<double> medians;
    for (const auto* e : list) medians.push_back(e->median_s);
    const double typical = trend::median(medians);
    draw::TrendSeries s;
    s.label = name;
    s.flagged = flagged.count(name) > 0;
    s.values.assign(runs.size(), std::nullopt);
    s.lows.assign(runs.size(), std::nullopt);
    s.highs.assign(runs.size(), std::nullopt);
    for (const auto* e : list) {
      const std::size_t c = column.at({e->commit, e->date});
      s.values[c] = e->median_s / typical;
      s.lows[c] = e->min_s / typical;
      s.highs[c] = e->max_s / typical;
    }
    chart.series.push_back(std::move(s));
  }
  return chart;
}

std::string page_of(const std::vector<SuiteView>& views, const std::string& history_dir, const std::string& fresh) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>vigil benchmark history</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em}"
       "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
       "td:first-child,th:first-child{text-align:left}.REGRESSION{background:#fcc}.faster{background:#cfc}"
       "img{max-width:100%;border:1px solid #eee}</style>\n</head>\n<body>\n<h1>vigil benchmark history</h1>\n"
    << "<p>From <code>" << html_escape(history_dir) << "</code>"
    << (fresh.empty() ? std::string() : ", with the run at <code>" + html_escape(fresh) + "</code> (not recorded) as the newest point")
    << ". Each chart has one line per benchmark: its median CPU time in each recorded run divided by its median over the whole history "
       "(so 1 is its typical time, 2 twice as slow), whiskers from the fastest to the slowest repetition of that run. "
       "The machine is a shared 2-core VM: the load average at each suite's start and end is in the history lines.</p>\n"
    << "<p>Rule: " << html_escape(rule_text()) << ".</p>\n";
  for (const auto& v : views) {
    const std::string& suite = v.history.suite;
    // The PNG in the page (the committed charts are PNGs; experiments/bench/history/charts ignores
    // *.svg), the SVG beside it for a sharper look where it was generated.
    h << "<h2 id=\"" << html_escape(suite) << "\">" << html_escape(suite) << "</h2>\n<p><img src=\"" << html_escape(suite)
      << ".png\" alt=\"trend chart of " << html_escape(suite) << "\"> (<a href=\"" << html_escape(suite)
      << ".svg\">SVG</a>, where generated)</p>\n<table>\n<caption>" << html_escape(suite)
      << ": newest value against the band</caption>\n<tr><th>benchmark</th><th>commit</th><th>newest</th><th>band</th><th>previous</th><th>verdict</th></tr>\n";
    for (const auto& c : v.checks) {
      const bool band = c.check.verdict != trend::Verdict::too_few;
      h << "<tr class=\"" << (c.check.verdict == trend::Verdict::regression ? "REGRESSION" : c.check.verdict == trend::Verdict::faster ? "faster" : "")
        << "\"><td>" << html_escape(c.benchmark) << "</td><td>" << html_escape(c.commit) << "</td><td>" << fmt_time(c.check.value)
        << "</td><td>" << (band ? fmt_time(c.check.centre) + " &plusmn; " + fmt_time(c.check.half) : "") << "</td><td>" << c.check.previous
        << "</td><td>" << trend::verdict_name(c.check.verdict) << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

int trend_command(const Args& args) {
  po::options_description options("vigil bench trend");
  options.add_options()("history", po::value<std::string>()->required(), "history folder (experiments/bench/history)")(
      "against", po::value<std::string>(), "a scripts/bench run folder checked as the newest point (not recorded)")(
      "out", po::value<std::string>(), "write OUT/<suite>.svg, OUT/<suite>.png and OUT/index.html")(
      "every", po::bool_switch(), "also judge every recorded entry against the ones before it and count the verdicts per commit");
  po::positional_options_description positional;
  po::variables_map vm;
  if (!parse_args(args, "vigil bench trend --history DIR [--against RUN_DIR] [--out DIR] [--every]", options, positional, vm)) return 0;
  const std::string history_dir = vm["history"].as<std::string>();
  std::vector<SuiteView> views;
  for (auto& h : trend::read_history_dir(history_dir)) views.push_back({std::move(h), {}});
  std::string fresh, fresh_commit;
  if (vm.count("against")) {
    fresh = vm["against"].as<std::string>();
    std::vector<std::string> skipped;
    for (auto& suite : trend::read_run(fresh, &skipped)) {
      auto it = std::find_if(views.begin(), views.end(), [&](const SuiteView& v) { return v.history.suite == suite.suite; });
      if (it == views.end()) it = views.insert(views.end(), {trend::History{suite.suite, {}}, {}});
      for (auto& e : suite.entries) {
        fresh_commit = e.commit;
        it->history.entries.push_back(std::move(e));
      }
    }
    for (const auto& s : skipped) std::cout << "not checked (the benchmark failed): " << s << "\n";
    std::sort(views.begin(), views.end(), [](const SuiteView& a, const SuiteView& b) { return a.history.suite < b.history.suite; });
  }
  if (views.empty()) throw InputError(history_dir, 0, "no *.jsonl history file here");

  std::cout << "rule: " << rule_text() << "\n";
  std::map<trend::Verdict, int> totals;
  std::vector<std::string> regressions;
  for (auto& v : views) {
    v.checks = trend::check_history(v.history, kRule);
    std::vector<std::array<std::string, 6>> rows = {{"benchmark", "commit", "newest", "band", "ratio", "verdict"}};
    for (const auto& c : v.checks) {
      const bool band = c.check.verdict != trend::Verdict::too_few;
      rows.push_back({c.benchmark, c.commit, fmt_time(c.check.value), band ? fmt_time(c.check.centre) + " +- " + fmt_time(c.check.half) : "",
                      band ? fmt("%.3f", c.check.value / c.check.centre) : "",
                      std::string(trend::verdict_name(c.check.verdict)) +
                          (band ? "" : " (" + std::to_string(c.check.previous) + " of " + std::to_string(kRule.min_entries) + ")")});
      ++totals[c.check.verdict];
      if (c.check.verdict == trend::Verdict::regression) regressions.push_back(v.history.suite + ":" + c.benchmark);
    }
    std::array<std::size_t, 6> w{};
    for (const auto& r : rows)
      for (std::size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], r[i].size());
    std::cout << "\n" << v.history.suite << "\n";
    for (const auto& r : rows) {
      std::string line = "  ";
      for (std::size_t i = 0; i < r.size(); ++i) {
        const std::string pad(w[i] - r[i].size(), ' ');
        line += (i == 0 || i == 1 || i == 5 ? r[i] + pad : pad + r[i]) + "  ";
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      std::cout << line << "\n";
    }
  }
  std::cout << "\n" << totals[trend::Verdict::ok] + totals[trend::Verdict::regression] + totals[trend::Verdict::faster] << " checked: "
            << totals[trend::Verdict::regression] << " REGRESSION, " << totals[trend::Verdict::faster] << " faster, "
            << totals[trend::Verdict::ok] << " ok; " << totals[trend::Verdict::too_few] << " with too few entries"
            << (regressions.empty() ? std::string() : "\nflagged:")
            << "\n";
  for (const auto& r : regressions) std::cout << "  " << r << "\n";

  if (vm["every"].as<bool>()) {
    // Per commit (in the order first recorded): how many of its entries the rule could judge and
    // what it said, over all suites.
    std::vector<std::string> order;
    std::map<std::string, std::map<trend::Verdict, int>> counts;
    std::map<std::string, std::vector<std::string>> flagged;
    for (const auto& v : views)
      for (const auto& c : trend::check_every_entry(v.history, kRule)) {
        if (!counts.count(c.commit)) order.push_back(c.commit);
        ++counts[c.commit][c.check.verdict];
        if (c.check.verdict == trend::Verdict::regression) flagged[c.commit].push_back(v.history.suite + ":" + c.benchmark);
      }
    std::cout << "\nevery entry against the ones before it:\n  commit   judged  REGRESSION  faster  too few\n";
    for (const auto& commit : order) {
      auto& n = counts[commit];
      char row[160];
      std::snprintf(row, sizeof row, "  %-7s  %6d  %10d  %6d  %7d", commit.c_str(), n[trend::Verdict::ok] + n[trend::Verdict::regression] + n[trend::Verdict::faster],
                    n[trend::Verdict::regression], n[trend::Verdict::faster], n[trend::Verdict::too_few]);
      std::cout << row;
      for (const auto& f : flagged[commit]) std::cout << "  " << f;
      std::cout << "\n";
    }
  }

  if (vm.count("out")) {
    const fs::path out = vm["out"].as<std::string>();
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError(out.string(), 0, "cannot create the folder: " + ec.message());
    for (const auto& v : views) {
      if (v.history.entries.empty()) continue;
      const auto chart = chart_of(v, fresh_commit);
      draw::draw_trend_chart(chart, out / (v.history.suite + ".svg"));
      draw::draw_trend_chart(chart, out / (v.history.suite + ".png"));
    }
    write_output_file(out / "index.html", page_of(views, history_dir, fresh));
    std::cout << "charts and page in " << (out / "index.html").string() << "\n";
  }
  return 0;
}

}  // namespace

int run_bench(const Args& args) {
  return guarded("bench", [&] {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
      (args.empty() ? std::cerr : std::cout) << "usage: vigil bench record --history DIR RUN_DIR\n"
                                                "       vigil bench trend --history DIR [--against RUN_DIR] [--out DIR]\n";
      if (args.empty()) throw UsageError("expected record or trend");
      return 0;
    }
    const Args rest(args.begin() + 1, args.end());
    if (args[0] == "record") return record(rest);
    if (args[0] == "trend") return trend_command(rest);
    throw UsageError("unknown action '" + args[0] + "' (expected record or trend)");
  });
}

}  // namespace vigil::cli
