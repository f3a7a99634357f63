// vigil tables DIR [--paper-dir DIR]
// A sweep's runs.jsonl -> DIR/tables/*.md, *.csv (the paper's Tables 2, 3, 5-11, Fig. 10 data,
// failures), DIR/tables/comparison.md beside the paper's numbers, and the Fig. 8 bar charts in
// DIR/figures/.
#include <cstdlib>
#include <fstream>

#include "cli/cli_common.hpp"
#include "cli/sweep_figures.hpp"
#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "experiments/draw/draw.hpp"
#include "experiments/tables/tables.hpp"

namespace vigil::cli {

namespace {

namespace tables = experiments::tables;
namespace fs = std::filesystem;

void write_text(const fs::path& file, const std::string& text) { write_output_file(file, text); }

}  // namespace

int run_tables(const Args& args) {
  return guarded("tables", [&] {
    po::options_description options("vigil tables");
    po::positional_options_description positional;
    options.add_options()("dir", po::value<std::string>()->required(), "sweep output directory (holds runs.jsonl)");
    add_paper_dir_option(options);
    positional.add("dir", 1);
    po::variables_map vm;
    if (!parse_args(args, "vigil tables DIR [--paper-dir DIR]\nWrites DIR/tables/*.md, *.csv, comparison.md, index.md and DIR/figures/fig8_*, fig10_* (.svg, .png).",
                    options, positional, vm))
      return 0;
    const fs::path dir = vm["dir"].as<std::string>();
    if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "not a directory");

    auto [paper, paper_note] = choose_paper_tables(vm);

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
    if (const auto scatter = time_vs_guards_chart(records)) {
      for (const char* ext : {".svg", ".png"}) experiments::draw::draw_log_scatter(*scatter, figures / (std::string("fig10_time_vs_guards") + ext));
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
