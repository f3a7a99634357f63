// vigil report DIR [--out FILE] [--paper-dir D] [--maps-dir D]
// One self-contained HTML page of a sweep (DIR/report/index.html): provenance, every table of
// `vigil tables` with the paper's values beside ours, the Fig. 8 and Fig. 10 charts and, per
// map, one kept solution per algorithm drawn like the paper's Figs. 11-14.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <map>
#include <sstream>

#include "cli/cli_common.hpp"
#include "cli/guard_file.hpp"
#include "cli/sweep_figures.hpp"
#include "common/input_error.hpp"
#include "common/output_file.hpp"
#include "experiments/draw/draw.hpp"
#include "experiments/pipeline/pipeline.hpp"
#include "experiments/report/report.hpp"
#include "experiments/sweep/runner.hpp"
#include "experiments/tables/tables.hpp"
#include "geometry/visibility/coverage.hpp"

namespace vigil::cli {

namespace {

namespace fs = std::filesystem;
namespace tables = experiments::tables;
namespace draw = experiments::draw;
namespace report = experiments::report;

constexpr int kMapWidth = 600;  // SVG points; the page shows them 400 px wide, three in a row

std::string metres(double x) {
  std::ostringstream out;
  out.precision(4);
  out << x;
  return out.str();
}

std::string stem_of(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

// A JSON file of the sweep folder, or null when it is absent (an old or hand-made folder).
nlohmann::json optional_json(const fs::path& file) {
  if (!fs::exists(file)) return nullptr;
  return read_json_file(file);
}

// Per map, one drawing per algorithm: the kept solution with the lowest seed at the map's
// smallest finite range (the most guards; the paper's Figs. 11-14 show one solution each), with
// its tour and the pieces of W it leaves uncovered (exact verification, as `vigil draw --coverage`).
std::vector<report::MapFigures> map_figures(const fs::path& dir, const std::vector<experiments::JobRecord>& records, const fs::path& maps_dir,
                                            std::vector<std::string>& notes) {
  std::map<std::string, std::vector<const experiments::JobRecord*>> kept;
  for (const auto& r : records)
    if (r.ok && !r.solution_file.empty()) kept[r.map_label].push_back(&r);
  if (kept.empty()) {
    notes.push_back("No kept solutions in this sweep (config outputs.keep_solutions is false), so there is nothing to draw.");
    return {};
  }
  const auto order = tables::algorithm_order(records);
  std::map<std::tuple<std::string, double, double, bool>, std::shared_ptr<experiments::Environment>> environments;
  std::vector<report::MapFigures> out;
  for (const auto& [label, list] : kept) {
    double range = list.front()->range;
    for (const auto* r : list)
      if (std::isinf(range) || (!std::isinf(r->range) && r->range < range)) range = r->range;
    report::MapFigures figures{label, {}, {}};
    for (const auto& algorithm : order) {
      const experiments::JobRecord* chosen = nullptr;
      for (const auto* r : list)
        if (r->algorithm == algorithm && r->range == range && (chosen == nullptr || r->seed < chosen->seed)) chosen = r;
      if (chosen == nullptr) {
        bool any = false;
        for (const auto& r : records) any |= r.map_label == label && r.algorithm == algorithm;
        if (any) figures.notes.push_back(algorithm + ": no kept solution at d = " + tables::range_text(range) + " m");
        continue;
      }
      const fs::path file = dir / chosen->solution_file;
      if (!fs::exists(file)) {
        figures.notes.push_back(algorithm + ": " + chosen->solution_file + " (named by job " + chosen->job + ") is missing");
        std::cerr << "warning: " << file.string() << ": missing (named by job " << chosen->job << ")\n";
        continue;
      }
      const auto solution = experiments::solution_from_json(read_json_file(file), file.string());
      if (!solution.range) throw InputError(file.string(), 0, "no \"range\" (needed to draw its coverage)");
      // The W the guards hold in (Solution::held_in); the paper's r for a bare guard file.
      const auto free_space = solution.held_in().value_or(geometry::FreeSpaceOptions{experiments::kPaperRelevance, 0.0});
      auto& env = environments[{chosen->map, free_space.relevance, free_space.robot_radius, free_space.inside_filter}];
      try {
        if (!env) env = std::make_shared<experiments::Environment>(experiments::load_environment(chosen->map, maps_dir, free_space));
      } catch (const InputError& e) {
        // The tables do not need the map; say why the drawings are missing rather than fail.
        figures.notes.push_back("map " + chosen->map + " not drawn: " + e.what());
        std::cerr << "warning: " << e.what() << " (map drawings of " << label << " skipped)\n";
        break;
      }
      draw::MapScene scene;
      scene.workspace = env->workspace.polygons;
      scene.guards = solution.guards;
      for (std::size_t g = 0; g < scene.guards.size(); ++g)
        if (!env->index->contains(scene.guards[g]))
          throw InputError(file.string(), 0, "guards[" + std::to_string(g) + "] lies outside the workspace of " + chosen->map);
      scene.tour = solution.tour_path.value_or(std::vector<geometry::Point>{});
      const auto coverage =
          geometry::verify_coverage(env->workspace, *env->index, scene.guards, *solution.range, solution.area_tolerance());
      scene.uncovered = coverage.uncovered_pieces;
      std::string caption = label + ", " + algorithm + " (seed " + std::to_string(chosen->seed) + "): " +
                            std::to_string(scene.guards.size()) + " guards, d = " + tables::range_text(range) + " m";
      if (chosen->tour_length()) caption += ", tour " + metres(*chosen->tour_length()) + " m";
      caption += coverage.uncovered_pieces.empty() ? ", W covered"
                                                   : ", " + std::to_string(coverage.uncovered_pieces.size()) + " uncovered pieces (" +
                                                         metres(coverage.uncovered_area) + " m², orange)";
      scene.caption = caption;
      figures.figures.push_back({"map-" + stem_of(label) + "-" + stem_of(algorithm), caption,
                                 draw::render_map(scene, draw::ImageFormat::svg, kMapWidth), label, algorithm, tables::range_text(range)});
    }
    out.push_back(std::move(figures));
  }
  return out;
}

}  // namespace

int run_report(const Args& args) {
  return guarded("report", [&] {
    po::options_description options("vigil report");
    po::positional_options_description positional;
    options.add_options()("dir", po::value<std::string>()->required(), "sweep output directory (holds runs.jsonl)")(
        "out", po::value<std::string>(), "the page to write (default DIR/report/index.html)")(
        "maps-dir", po::value<std::string>(), "where the records' relative map paths are (default: the sweep's, from manifest.json)");
    add_paper_dir_option(options);
    positional.add("dir", 1);
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil report DIR [--out FILE] [--paper-dir D] [--maps-dir D]\n"
                    "Writes one self-contained HTML page (default DIR/report/index.html): provenance, every table of\n"
                    "vigil tables beside the paper's values, Figs. 8 and 10, and one kept solution per map and algorithm.",
                    options, positional, vm))
      return 0;
    const fs::path dir = vm["dir"].as<std::string>();
    if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "not a directory (expected a sweep output folder)");
    auto [paper, paper_note] = choose_paper_tables(vm);
    const auto records = tables::load_runs(dir / "runs.jsonl");
    const auto set = tables::build_tables(records, paper ? &*paper : nullptr, paper_note);

    report::ReportInput input;
    input.dir = dir.string();
    input.manifest = optional_json(dir / "manifest.json");
    input.config = optional_json(dir / "config.json");
    input.records = &records;
    input.tables = &set;

    const auto ratio_rows = tables::ratios_by_range(records, tables::compute_ratios(records));
    if (ratio_rows.empty()) {
      input.chart_notes.push_back("Fig. 8: no GR/LR (no CPP reference on any map and range).");
    } else {
      for (const bool length : {false, true}) {
        const auto chart = ratio_chart(ratio_rows, length);
        input.charts.push_back({length ? "fig8-lr" : "fig8-gr", chart.title + " (mean ± sample SD per range)",
                                draw::render_bar_chart(chart, draw::ImageFormat::svg), "", "", ""});
      }
    }
    if (const auto scatter = time_vs_guards_chart(records))
      input.charts.push_back({"fig10", scatter->title + " (wall clock of this run, log-log)",
                              draw::render_log_scatter(*scatter, draw::ImageFormat::svg), "", "", ""});
    else
      input.chart_notes.push_back("Fig. 10: no record has a positive placement time and guard count.");

    fs::path maps_dir = sweep::default_maps_dir();
    if (vm.count("maps-dir")) maps_dir = vm["maps-dir"].as<std::string>();
    else if (input.manifest.is_object() && input.manifest.contains("maps_dir") && input.manifest["maps_dir"].is_string())
      maps_dir = input.manifest["maps_dir"].get<std::string>();
    input.maps = map_figures(dir, records, maps_dir, input.map_notes);

    const fs::path out = vm.count("out") ? fs::path(vm["out"].as<std::string>()) : dir / "report" / "index.html";
    if (!vm.count("out")) {
      std::error_code ec;
      fs::create_directories(out.parent_path(), ec);
      if (ec) throw InputError(out.parent_path().string(), 0, "cannot create the report folder: " + ec.message());
    }
    const std::string html = report::render_report(input);
    write_output_file(out, html);
    std::size_t drawings = 0;
    for (const auto& m : input.maps) drawings += m.figures.size();
    std::cout << "report: " << out.string() << " (" << records.size() << " records, "
              << set.tables.size() + set.timing.size() + set.comparison.size() << " tables, " << input.charts.size() << " charts, "
              << drawings << " map drawings, " << html.size() / 1024 << " KiB)\n";
    if (!paper) std::cout << "paper columns skipped: " << paper_note << "\n";
    return 0;
  });
}

}  // namespace vigil::cli
