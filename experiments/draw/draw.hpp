// Pictures of plans, like the paper's Figs. 1, 6 and 11-14 (the workspace W with its holes, the
// guards, optionally their range-limited visibility regions or the uncovered pieces, the tour),
// and the GR/LR bar charts of Fig. 8, Fig. 10's time against guards, and the benchmark trend
// charts of scripts/bench-trend. Cairo renders them; the format follows the file extension.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/polygon.hpp"

namespace vigil::experiments::draw {

enum class ImageFormat { svg, png, pdf };
// By extension (.svg, .png, .pdf, any case); throws std::invalid_argument otherwise.
ImageFormat format_of(const std::filesystem::path& file);

struct Rgb {
  double r, g, b;
};
// Guard markers use this fill and nothing else does, so a picture's guards can be counted.
inline constexpr Rgb kGuardFill{0.8, 0.0, 0.0};

struct MapScene {
  std::vector<geometry::PolygonWithHoles> workspace;
  std::vector<geometry::Point> guards;
  std::vector<geometry::Ring> visibility;             // one region per guard, drawn translucent
  std::vector<geometry::PolygonWithHoles> uncovered;  // pieces of W no guard sees
  std::vector<geometry::Point> tour;                  // closed path through the guards; may be empty
  std::string caption;                                // one line under the map
};

// `width_px`: image width (PNG pixels, SVG/PDF points); the height follows the map's aspect.
// Throws std::runtime_error when Cairo fails, InputError (common/output_file.hpp) when the file
// cannot be written.
void draw_map(const MapScene& scene, const std::filesystem::path& out, int width_px = 1000);
// The same picture as bytes in memory (an SVG document, a PNG or PDF file), e.g. to embed in a page.
std::string render_map(const MapScene& scene, ImageFormat format, int width_px = 1000);

// Fig. 8: one group of bars per category (visibility range), one bar per series (algorithm),
// whiskers of ± one sample SD where given.
struct BarSeries {
  std::string label;
  std::vector<std::optional<double>> values;  // one per category; nullopt = no bar
  std::vector<std::optional<double>> errors;  // same size, or empty
};
struct BarChart {
  std::string title, y_label, x_label;
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
};
void draw_bar_chart(const BarChart& chart, const std::filesystem::path& out, int width_px = 900, int height_px = 500);
std::string render_bar_chart(const BarChart& chart, ImageFormat format, int width_px = 900, int height_px = 500);

// Fig. 10: computing time against the number of guards, one marker colour per series, on
// log-log axes (points with a non-positive coordinate cannot be shown and are skipped).
struct ScatterSeries {
  std::string label;
  std::vector<geometry::Point> points;  // (x, y)
};
struct ScatterChart {
  std::string title, x_label, y_label;
  std::vector<ScatterSeries> series;
};
void draw_log_scatter(const ScatterChart& chart, const std::filesystem::path& out, int width_px = 900, int height_px = 500);
std::string render_log_scatter(const ScatterChart& chart, ImageFormat format, int width_px = 900, int height_px = 500);

// A benchmark suite's history (scripts/bench-trend): one line per benchmark across the recorded
// runs (columns, oldest left), each value relative to that benchmark's own typical time so that
// nanosecond and second benchmarks share a log2 axis; whiskers from the run's fastest to slowest
// repetition; a ring around a flagged newest point.
struct TrendSeries {
  std::string label;
  std::vector<std::optional<double>> values;  // one per column; nullopt = not measured in that run
  std::vector<std::optional<double>> lows, highs;  // same size, or empty
  bool flagged = false;  // the newest value is a regression by the history's rule
};
struct TrendChart {
  std::string title, y_label;
  std::vector<std::string> columns;  // x tick labels, e.g. the commits
  std::vector<TrendSeries> series;
};
// Series lines use this width and nothing else does, so that a chart's series can be counted in
// its SVG ("stroke-width:1.75"): exactly one stroked path per series.
inline constexpr double kTrendLineWidth = 1.75;
// The height follows the number of series (the legend lists them all).
void draw_trend_chart(const TrendChart& chart, const std::filesystem::path& out, int width_px = 1000);
std::string render_trend_chart(const TrendChart& chart, ImageFormat format, int width_px = 1000);

}  // namespace vigil::experiments::draw
