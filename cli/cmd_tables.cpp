// vigil tables DIR [--paper-dir DIR]
// A sweep's runs.jsonl -> DIR/tables/*.md, *.csv (the paper's Tables 2, 3, 5-11, Fig. 10 data,
// failures), DIR/tables/comparison.md beside the paper's numbers, and the Fig. 8 bar charts in
// DIR/figures/.
#include <cstdlib>
#include <fstream>

#include "cli/cli_common.hpp"
#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "experiments/draw/draw.hpp"
#include "experiments/tables/tables.hpp"

namespace vigil::cli {

namespace {

namespace tables = experiments::tables;
namespace fs = std::filesystem;

void write_text(const fs::path& file, const std::string& text) { write_output_file(file, text); }

// Fig. 8: GR (or LR) bars per range, one per algorithm, with ± sample SD.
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

}  // namespace

int run_tables(const Args& args) {
  return guarded("tables", [&] {
    po::options_description options("vigil tables");
    po::positional_options_description positional;
    options.add_options()("dir", po::value<std::string>()->required(), "sweep output directory (holds runs.jsonl)")(
        "paper-dir", po::value<std::string>(),
        "the paper's tables: paper/tables/, the paper folder or the shared folder; default $VIGIL_SHARED_DIR");
    positional.add("dir", 1);
    po::variables_map vm;
    if (!parse_args(args, "vigil tables DIR [--paper-dir DIR]\nWrites DIR/tables/*.md, *.csv, comparison.md, index.md and DIR/figures/fig8_*, fig10_* (.svg, .png).",
                    options, positional, vm))
      return 0;
    const fs::path dir = vm["dir"].as<std::string>();
    if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "not a directory");

    std::optional<tables::PaperTables> paper;
    std::string paper_note;
    if (vm.count("paper-dir")) {
      const fs::path given = vm["paper-dir"].as<std::string>();
      const auto found = tables::paper_tables_dir(given);
      if (!found) throw UsageError("--paper-dir " + given.string() + ": no table5_rds_bp_by_range.csv there or in its tables/");
      paper = tables::load_paper_tables(*found);
    } else if (const char* shared = std::getenv("VIGIL_SHARED_DIR"); shared != nullptr && *shared != '\0') {
      if (const auto found = tables::paper_tables_dir(fs::path(shared) / "paper")) paper = tables::load_paper_tables(*found);
      else paper_note = std::string("no paper tables under VIGIL_SHARED_DIR=") + shared;
    } else {
      paper_note = "VIGIL_SHARED_DIR is unset and --paper-dir not given";
    }

    const auto records = tables::load_runs(dir / "runs.jsonl");
    const auto set = tables::build_tables(records, paper ? &*paper : nullptr, paper_note);

    const fs::path out = dir / "tables", figures = dir / "figures";
    fs::create_directories(out);
    fs::create_directories(figures);
    // DIR/tables belongs to this command (experiments/README.md): clear what an earlier run wrote,
    // so that a table whose data is gone does not linger.
    for (const auto& entry : fs::directory_iterator(out)) {
      const auto ext = entry.path().extension();
      if (entry.is_regular_file() && (ext == ".md" || ext == ".csv")) fs::remove(entry.path());
    }
    std::string index = "# Tables of the sweep in ../runs.jsonl\n\n";
    std::size_t failed = 0;
    for (const auto& r : records) failed += r.ok ? 0 : 1;
    index += std::to_string(records.size()) + " job records, " + std::to_string(failed) + " failed.\n\n";
    for (const auto* group : {&set.tables, &set.timing})
      for (const auto& t : *group) {
        write_text(out / (t.id + ".md"), tables::to_markdown(t));
        write_text(out / (t.id + ".csv"), tables::to_csv(t));
        index += "- [" + t.title + "](" + t.id + ".md)" + (group == &set.timing ? " (wall-clock times: differs between runs)" : "") + "\n";
      }
    std::string comparison = "# Comparison with the paper (Faigl, Kulich, Preucil 2011)\n\n";
    for (const auto& note : set.comparison_notes) comparison += note + "\n\n";
    for (const auto& t : set.comparison) {
      comparison += tables::to_markdown(t, 2) + "\n";
      write_text(out / (t.id + ".csv"), tables::to_csv(t));
    }
    write_text(out / "comparison.md", comparison);
    index += "- [Comparison with the paper](comparison.md)\n";
    if (!set.skipped.empty()) {
      index += "\nNot written (no data):\n\n";
      for (const auto& s : set.skipped) index += "- " + s + "\n";
    }

    const auto ratio_rows = tables::ratios_by_range(records, tables::compute_ratios(records));
    int charts = 0;
    index += "\nFigures:\n\n";
    if (!ratio_rows.empty()) {
      for (const bool length : {false, true}) {
        const auto chart = ratio_chart(ratio_rows, length);
        const std::string stem = length ? "fig8_lr" : "fig8_gr";
        for (const char* ext : {".svg", ".png"}) experiments::draw::draw_bar_chart(chart, figures / (stem + ext));
        charts += 2;
        index += std::string(length ? "- Fig. 8 LR" : "- Fig. 8 GR") + " bars per range: ../figures/" + stem + ".svg, .png\n";
      }
    }
    // Fig. 10: placement time against guards. Wall clock, so this figure differs between runs.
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
    if (has_positive) {
      for (const char* ext : {".svg", ".png"}) experiments::draw::draw_log_scatter(scatter, figures / (std::string("fig10_time_vs_guards") + ext));
      charts += 2;
      index += "- Fig. 10 placement time against guards (wall clock): ../figures/fig10_time_vs_guards.svg, .png\n";
    }
    if (charts == 0) index += "(none: no ratios and no timings)\n";
    write_text(out / "index.md", index);
    std::cout << records.size() << " records (" << failed << " failed) -> " << out.string() << " ("
              << set.tables.size() + set.timing.size() << " tables + comparison.md), " << charts << " figures in "
              << figures.string() << "\n";
    if (!paper) std::cout << "paper columns skipped: " << paper_note << "\n";
    return 0;
  });
}

}  // namespace vigil::cli
