#include "cli/sweep_figures.hpp"

#include <algorithm>
#include <cstdlib>

namespace vigil::cli {

namespace tables = experiments::tables;
namespace fs = std::filesystem;

void add_paper_dir_option(po::options_description& options) {
  options.add_options()("paper-dir", po::value<std::string>(),
                        "the paper's tables: paper/tables/, the paper folder or the shared folder; default $VIGIL_SHARED_DIR");
}

PaperChoice choose_paper_tables(const po::variables_map& vm) {
  PaperChoice choice;
  if (vm.count("paper-dir")) {
    const fs::path given = vm["paper-dir"].as<std::string>();
    const auto found = tables::paper_tables_dir(given);
    if (!found) throw UsageError("--paper-dir " + given.string() + ": no table5_rds_bp_by_range.csv there or in its tables/");
    choice.tables = tables::load_paper_tables(*found);
  } else if (const char* shared = std::getenv("VIGIL_SHARED_DIR"); shared != nullptr && *shared != '\0') {
    if (const auto found = tables::paper_tables_dir(fs::path(shared) / "paper")) choice.tables = tables::load_paper_tables(*found);
    else choice.note = std::string("no paper tables under VIGIL_SHARED_DIR=") + shared;
  } else {
    choice.note = "VIGIL_SHARED_DIR is unset and --paper-dir not given";
  }
  return choice;
}

experiments::draw::BarChart ratio_chart(const std::vector<tables::RatioRow>& rows, bool length) {
  experiments::draw::BarChart chart;
  chart.title = length ? "Fig. 8: length ratio LR against CPP" : "Fig. 8: guards ratio GR against CPP";
  chart.y_label = length ? "LR" : "GR";
  chart.x_label = "visibility range d [m]";
  std::vector<double> ranges;
  std::vector<std::string> algorithms;
  for (const auto& r : rows) {
    if (std::find(ranges.begin(), ranges.end(), r.range) == ranges.end()) ranges.push_back(r.range);
    if (std::find(algorithms.begin(), algorithms.end(), r.algorithm) == algorithms.end()) algorithms.push_back(r.algorithm);
  }
  std::sort(ranges.begin(), ranges.end(), tables::range_before);
  for (double d : ranges) chart.categories.push_back(tables::range_text(d));
  for (const auto& a : algorithms) {
    experiments::draw::BarSeries series{a, std::vector<std::optional<double>>(ranges.size()), std::vector<std::optional<double>>(ranges.size())};
    for (const auto& r : rows) {
      if (r.algorithm != a) continue;
      const auto& s = length ? r.lr : r.gr;
      if (s.n == 0) continue;
      const auto i = static_cast<std::size_t>(std::find(ranges.begin(), ranges.end(), r.range) - ranges.begin());
      series.values[i] = s.mean;
      series.errors[i] = s.sd;
    }
    chart.series.push_back(std::move(series));
  }
  return chart;
}

std::optional<experiments::draw::ScatterChart> time_vs_guards_chart(const std::vector<experiments::JobRecord>& records) {
  experiments::draw::ScatterChart scatter{"Fig. 10: guard placement time against the number of guards", "guards",
                                          "placement time [s] (wall clock)", {}};
  for (const auto& label : tables::algorithm_order(records)) {
    experiments::draw::ScatterSeries series{label, {}};
    for (const auto& r : records)
      if (r.ok && r.algorithm == label && r.timing.is_object() && r.timing.contains("plan") && r.timing["plan"].is_number())
        series.points.push_back({static_cast<double>(r.guards), r.timing["plan"].get<double>()});
    if (!series.points.empty()) scatter.series.push_back(std::move(series));
  }
  bool has_positive = false;
  for (const auto& s : scatter.series)
    for (const auto& p : s.points) has_positive |= p.x > 0 && p.y > 0;
  if (!has_positive) return std::nullopt;
  return scatter;
}

}  // namespace vigil::cli
