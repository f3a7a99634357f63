#include "experiments/draw/draw.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/output_file.hpp"

namespace vigil::experiments::draw {

namespace {

using geometry::Point;
using geometry::Ring;

// Cairo's stream callback: appends to the std::string `closure`.
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// A Cairo surface of the given format. Cairo writes into memory; finish() returns the bytes (the
// file functions hand them to write_output_file: temporary file, checked writes, fsync, rename).
class Canvas {
 public:
  // `what` names the picture in error messages (the output file, or the report figure).
  Canvas(ImageFormat format, int width, int height, std::string what) : what_(std::move(what)), format_(format) {
    switch (format_) {
      case ImageFormat::svg:
        surface_ = cairo_svg_surface_create_for_stream(append_bytes, &bytes_, width, height);
        break;
      case ImageFormat::pdf:
        surface_ = cairo_pdf_surface_create_for_stream(append_bytes, &bytes_, width, height);
        break;
      case ImageFormat::png:
        surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
        break;
    }
    check(cairo_surface_status(surface_));
    cr_ = cairo_create(surface_);
    check(cairo_status(cr_));
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
  }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  ~Canvas() {
    if (cr_) cairo_destroy(cr_);
    if (surface_) cairo_surface_destroy(surface_);
  }
  cairo_t* cr() const { return cr_; }

  std::string finish() {
    check(cairo_status(cr_));
    if (format_ == ImageFormat::png) check(cairo_surface_write_to_png_stream(surface_, append_bytes, &bytes_));
    cairo_surface_finish(surface_);  // vector surfaces emit their bytes here
    check(cairo_surface_status(surface_));
    return std::move(bytes_);
  }

 private:
  void check(cairo_status_t status) const {
    if (status != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error("cannot draw " + what_ + ": " + cairo_status_to_string(status));
  }
  std::string what_;
  ImageFormat format_;
  std::string bytes_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

void set(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0.0, bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

// World (metres, y up) to device (y down).
struct View {
  double xmin, ymax, scale, pad;
  double x(Point p) const { return pad + (p.x - xmin) * scale; }
  double y(Point p) const { return pad + (ymax - p.y) * scale; }
};

void ring_path(cairo_t* cr, const View& v, const Ring& ring) {
  if (ring.empty()) return;
  cairo_move_to(cr, v.x(ring[0]), v.y(ring[0]));
  for (std::size_t i = 1; i < ring.size(); ++i) cairo_line_to(cr, v.x(ring[i]), v.y(ring[i]));
  cairo_close_path(cr);
}

void polygon_path(cairo_t* cr, const View& v, const geometry::PolygonWithHoles& p) {
  ring_path(cr, v, p.outer);
  for (const auto& h : p.holes) ring_path(cr, v, h);
}

const Rgb kObstacle{0.62, 0.62, 0.62};
const Rgb kWall{0.1, 0.1, 0.1};
const Rgb kVisibility{0.2, 0.55, 1.0};
const Rgb kUncovered{1.0, 0.55, 0.0};
const Rgb kTour{0.05, 0.3, 0.75};
const Rgb kText{0.0, 0.0, 0.0};
// The paper's six variants take the first six; the next six (greedy, the tour-aware planner, a
// robust variant, an external planner, ...) get colours of their own before any repeats.
const std::vector<Rgb> kSeries = {{0.35, 0.35, 0.35}, {0.12, 0.47, 0.71}, {0.17, 0.63, 0.17},
                                  {1.0, 0.5, 0.05},   {0.58, 0.4, 0.74},  {0.55, 0.34, 0.29}, {0.09, 0.75, 0.81},
                                  {0.84, 0.15, 0.16}, {0.89, 0.47, 0.76}, {0.74, 0.74, 0.13}, {0.1, 0.1, 0.45},
                                  {0.0, 0.45, 0.35}};

// The plot area of a chart, in device units.
struct PlotArea {
  double left, top, width, height;
};

// The two axes of a chart and their labels (Figs. 8 and 10 share the layout).
void axes(cairo_t* cr, const PlotArea& a, int height_px, const std::string& x_label, const std::string& y_label) {
  set(cr, kText);
  cairo_move_to(cr, a.left, a.top);
  cairo_line_to(cr, a.left, a.top + a.height);
  cairo_line_to(cr, a.left + a.width, a.top + a.height);
  cairo_stroke(cr);
  text(cr, a.left + a.width / 2, height_px - 14, x_label, 12, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 20, a.top + a.height / 2);
  cairo_rotate(cr, -M_PI / 2);
  text(cr, 0, 0, y_label, 12, 0.5);
  cairo_restore(cr);
}

// One legend row per series right of the plot: its marker (`mark` adds the path at the row's
// origin) in the series colour, then its label.
template <class Label, class Mark>
void legend(cairo_t* cr, const PlotArea& a, std::size_t series, Label label, Mark mark) {
  for (std::size_t s = 0; s < series; ++s) {
    const double y = a.top + 10 + s * 20;
    set(cr, kSeries[s % kSeries.size()]);
    mark(a.left + a.width, y);
    cairo_fill(cr);
    set(cr, kText);
    text(cr, a.left + a.width + 35, y + 2, label(s), 12);
  }
}

}  // namespace

ImageFormat format_of(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg") return ImageFormat::svg;
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".pdf") return ImageFormat::pdf;
  throw std::invalid_argument("cannot tell the image format of " + file.string() + ": use .svg, .png or .pdf");
}

std::string render_map(const MapScene& scene, ImageFormat format, int width_px) {
  if (width_px < 64 || width_px > 20000) throw std::invalid_argument("image width must lie in [64, 20000]");
  geometry::BBox box;
  for (const auto& p : scene.workspace)
    for (const auto& q : p.outer) box.add(q);
  for (const auto& g : scene.guards) box.add(g);
  if (box.empty() || box.width() <= 0 || box.height() <= 0) throw std::invalid_argument("nothing to draw: the workspace is empty");
  const double pad = std::max(8.0, width_px * 0.03);
  const double scale = (width_px - 2 * pad) / box.width();
  const double caption_h = scene.caption.empty() ? 0.0 : std::max(14.0, width_px * 0.025);
  const int height_px = static_cast<int>(std::ceil(box.height() * scale + 2 * pad + caption_h));
  const View v{box.xmin, box.ymax, scale, pad};
  Canvas canvas(format, width_px, height_px, "map " + scene.caption);
  cairo_t* cr = canvas.cr();
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);

  // Obstacles: everything in the bounding frame outside W (even-odd over W's rings).
  cairo_rectangle(cr, pad * 0.5, pad * 0.5, width_px - pad, box.height() * scale + pad);
  for (const auto& p : scene.workspace) polygon_path(cr, v, p);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  set(cr, kObstacle);
  cairo_fill(cr);

  for (const auto& region : scene.visibility) {
    ring_path(cr, v, region);
    set(cr, kVisibility, 0.12);
    cairo_fill_preserve(cr);
    set(cr, kVisibility, 0.5);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
  }
  for (const auto& piece : scene.uncovered) {
    polygon_path(cr, v, piece);
    set(cr, kUncovered, 0.85);
    cairo_fill(cr);
  }

  for (const auto& p : scene.workspace) polygon_path(cr, v, p);
  set(cr, kWall);
  cairo_set_line_width(cr, std::max(0.8, width_px / 1000.0));
  cairo_stroke(cr);

  if (scene.tour.size() >= 2) {
    cairo_move_to(cr, v.x(scene.tour[0]), v.y(scene.tour[0]));
    for (std::size_t i = 1; i < scene.tour.size(); ++i) cairo_line_to(cr, v.x(scene.tour[i]), v.y(scene.tour[i]));
    cairo_close_path(cr);
    set(cr, kTour, 0.9);
    cairo_set_line_width(cr, std::max(1.0, width_px / 600.0));
    cairo_stroke(cr);
  }

  // One fill per guard: the SVG then holds exactly one kGuardFill path per guard.
  const double radius = std::max(2.0, width_px / 300.0);
  set(cr, kGuardFill);
  for (const auto& g : scene.guards) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, v.x(g), v.y(g), radius, 0, 2 * M_PI);
    cairo_fill(cr);
  }

  if (!scene.caption.empty()) {
    set(cr, kText);
    text(cr, pad, height_px - pad * 0.5, scene.caption, caption_h * 0.8);
  }
  return canvas.finish();
}

std::string render_bar_chart(const BarChart& chart, ImageFormat format, int width_px, int height_px) {
  if (chart.categories.empty() || chart.series.empty()) throw std::invalid_argument("bar chart without data: " + chart.title);
  double top = 0;
  for (const auto& s : chart.series)
    for (std::size_t i = 0; i < s.values.size(); ++i)
      if (s.values[i]) top = std::max(top, *s.values[i] + (i < s.errors.size() && s.errors[i] ? *s.errors[i] : 0.0));
  // Ratios live in [0, ~1.2]: a tick every 0.2 keeps the paper's look.
  const double step = top <= 1.5 ? 0.2 : std::pow(10.0, std::floor(std::log10(top)));
  // 5 % headroom, so that CPP's bars at exactly 1.0 do not touch the frame.
  const double y_max = std::max(step, std::ceil(top * 1.05 / step - 1e-9) * step);

  Canvas canvas(format, width_px, height_px, chart.title);
  cairo_t* cr = canvas.cr();
  const double left = 70, right = 20 + 120, top_margin = 40, bottom = 60;
  const double plot_w = width_px - left - right, plot_h = height_px - top_margin - bottom;
  auto y_of = [&](double value) { return top_margin + plot_h * (1.0 - value / y_max); };

  set(cr, kText);
  text(cr, width_px / 2.0, 24, chart.title, 16, 0.5, true);
  cairo_set_line_width(cr, 1.0);
  for (int k = 0; k * step <= y_max + 1e-9; ++k) {
    const double value = k * step, y = std::round(y_of(value)) + 0.5;
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, left + plot_w, y);
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, step < 1 ? "%.1f" : "%.0f", value);
    set(cr, kText);
    text(cr, left - 8, y + 4, label, 11, 1.0);
  }
  const std::size_t n_cat = chart.categories.size(), n_ser = chart.series.size();
  const double group_w = plot_w / n_cat, bar_w = group_w * 0.8 / n_ser;
  for (std::size_t c = 0; c < n_cat; ++c) {
    const double x0 = left + c * group_w + group_w * 0.1;
    for (std::size_t s = 0; s < n_ser; ++s) {
      const auto& series = chart.series[s];
      if (c >= series.values.size() || !series.values[c]) continue;
      const double value = *series.values[c], x = x0 + s * bar_w;
      set(cr, kSeries[s % kSeries.size()]);
      cairo_rectangle(cr, x, y_of(value), bar_w * 0.92, y_of(0) - y_of(value));
      cairo_fill(cr);
      if (c < series.errors.size() && series.errors[c] && *series.errors[c] > 0) {
        const double e = *series.errors[c], xm = x + bar_w * 0.46;
        set(cr, kText);
        cairo_move_to(cr, xm, y_of(std::max(0.0, value - e)));
        cairo_line_to(cr, xm, y_of(value + e));
        cairo_move_to(cr, xm - bar_w * 0.2, y_of(value + e));
        cairo_line_to(cr, xm + bar_w * 0.2, y_of(value + e));
        cairo_move_to(cr, xm - bar_w * 0.2, y_of(std::max(0.0, value - e)));
        cairo_line_to(cr, xm + bar_w * 0.2, y_of(std::max(0.0, value - e)));
        cairo_stroke(cr);
      }
    }
    set(cr, kText);
    text(cr, left + (c + 0.5) * group_w, top_margin + plot_h + 18, chart.categories[c], 12, 0.5);
  }
  axes(cr, {left, top_margin, plot_w, plot_h}, height_px, chart.x_label, chart.y_label);
  legend(cr, {left, top_margin, plot_w, plot_h}, n_ser, [&](std::size_t s) { return chart.series[s].label; },
         [&](double x, double y) {
           cairo_rectangle(cr, x + 15, y - 10, 14, 14);
         });
  return canvas.finish();
}

std::string render_log_scatter(const ScatterChart& chart, ImageFormat format, int width_px, int height_px) {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const auto& s : chart.series)
    for (const auto& p : s.points)
      if (p.x > 0 && p.y > 0 && std::isfinite(p.x) && std::isfinite(p.y)) {
        x_lo = std::min(x_lo, std::log10(p.x)), x_hi = std::max(x_hi, std::log10(p.x));
        y_lo = std::min(y_lo, std::log10(p.y)), y_hi = std::max(y_hi, std::log10(p.y));
      }
  if (!(x_lo <= x_hi)) throw std::invalid_argument("scatter chart without positive points: " + chart.title);
  // Whole decades around the data.
  x_lo = std::floor(x_lo), x_hi = std::max(x_lo + 1, std::ceil(x_hi));
  y_lo = std::floor(y_lo), y_hi = std::max(y_lo + 1, std::ceil(y_hi));

  Canvas canvas(format, width_px, height_px, chart.title);
  cairo_t* cr = canvas.cr();
  const double left = 80, right = 20 + 120, top_margin = 40, bottom = 60;
  const double plot_w = width_px - left - right, plot_h = height_px - top_margin - bottom;
  auto x_of = [&](double v) { return left + plot_w * (std::log10(v) - x_lo) / (x_hi - x_lo); };
  auto y_of = [&](double v) { return top_margin + plot_h * (1.0 - (std::log10(v) - y_lo) / (y_hi - y_lo)); };
  auto decade = [](double e) {
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::pow(10.0, e));
    return std::string(label);
  };
  set(cr, kText);
  text(cr, width_px / 2.0, 24, chart.title, 16, 0.5, true);
  cairo_set_line_width(cr, 1.0);
  for (double e = x_lo; e <= x_hi + 1e-9; e += 1) {
    const double x = std::round(x_of(std::pow(10.0, e))) + 0.5;
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x, top_margin);
    cairo_line_to(cr, x, top_margin + plot_h);
    cairo_stroke(cr);
    set(cr, kText);
    text(cr, x, top_margin + plot_h + 18, decade(e), 11, 0.5);
  }
  for (double e = y_lo; e <= y_hi + 1e-9; e += 1) {
    const double y = std::round(y_of(std::pow(10.0, e))) + 0.5;
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, left + plot_w, y);
    cairo_stroke(cr);
    set(cr, kText);
    text(cr, left - 8, y + 4, decade(e), 11, 1.0);
  }
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    set(cr, kSeries[s % kSeries.size()], 0.85);
    for (const auto& p : chart.series[s].points) {
      if (!(p.x > 0 && p.y > 0 && std::isfinite(p.x) && std::isfinite(p.y))) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, x_of(p.x), y_of(p.y), 3.0, 0, 2 * M_PI);
    }
    cairo_fill(cr);
  }
  axes(cr, {left, top_margin, plot_w, plot_h}, height_px, chart.x_label, chart.y_label);
  legend(cr, {left, top_margin, plot_w, plot_h}, chart.series.size(), [&](std::size_t s) { return chart.series[s].label; },
         [&](double x, double y) {
           cairo_arc(cr, x + 22, y - 3, 5, 0, 2 * M_PI);
         });
  return canvas.finish();
}

std::string render_trend_chart(const TrendChart& chart, ImageFormat format, int width_px) {
  const std::size_t n_col = chart.columns.size(), n_ser = chart.series.size();
  if (n_col == 0 || n_ser == 0) throw std::invalid_argument("trend chart without data: " + chart.title);
  double lo = INFINITY, hi = -INFINITY;
  auto extend = [&](const std::optional<double>& v) {
    if (v && *v > 0 && std::isfinite(*v)) lo = std::min(lo, std::log2(*v)), hi = std::max(hi, std::log2(*v));
  };
  for (const auto& s : chart.series) {
    for (const auto& v : s.values) extend(v);
    for (const auto& v : s.lows) extend(v);
    for (const auto& v : s.highs) extend(v);
  }
  if (!(lo <= hi)) throw std::invalid_argument("trend chart without positive values: " + chart.title);
  // Whole powers of two around the data, at least 0.5 .. 2.
  lo = std::min(-1.0, std::floor(lo)), hi = std::max(1.0, std::ceil(hi));

  const double legend_w = 330, left = 70, top_margin = 40, bottom = 60;
  const int height_px = static_cast<int>(std::max(420.0, top_margin + bottom + 20.0 + 18.0 * n_ser));
  Canvas canvas(format, width_px, height_px, chart.title);
  cairo_t* cr = canvas.cr();
  const double plot_w = width_px - left - legend_w, plot_h = height_px - top_margin - bottom;
  const double col_w = plot_w / n_col;
  auto x_of = [&](std::size_t c, std::size_t s) {
    // Series sit a little apart within a column, so that equal values do not hide each other.
    return left + (c + 0.5) * col_w + (static_cast<double>(s) - 0.5 * (n_ser - 1)) * std::min(2.0, 0.4 * col_w / n_ser);
  };
  auto y_of = [&](double v) { return top_margin + plot_h * (1.0 - (std::log2(v) - lo) / (hi - lo)); };
  set(cr, kText);
  text(cr, (left + plot_w / 2.0), 24, chart.title, 16, 0.5, true);
  cairo_set_line_width(cr, 1.0);
  for (double e = lo; e <= hi + 1e-9; e += 1) {
    const double y = std::round(y_of(std::exp2(e))) + 0.5;
    if (e == 0) cairo_set_source_rgb(cr, 0.6, 0.6, 0.6); else cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, left + plot_w, y);
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, "%g", std::exp2(e));
    set(cr, kText);
    text(cr, left - 8, y + 4, label, 11, 1.0);
  }
  // Tick labels: one line per '\n'-separated part; with many runs only every step-th, counted
  // back from the newest (always labelled), so that labels never overlap.
  auto lines_of = [](const std::string& label) {
    std::vector<std::string> lines;
    std::size_t begin = 0;
    for (std::size_t end; (end = label.find('\n', begin)) != std::string::npos; begin = end + 1) lines.push_back(label.substr(begin, end - begin));
    lines.push_back(label.substr(begin));
    return lines;
  };
  double widest = 0;
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  for (const auto& label : chart.columns)
    for (const auto& l : lines_of(label)) {
      cairo_text_extents_t e;
      cairo_text_extents(cr, l.c_str(), &e);
      widest = std::max(widest, e.x_advance);
    }
  const std::size_t step = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((widest + 8) / col_w)));
  for (std::size_t c = 0; c < n_col; ++c) {
    if ((n_col - 1 - c) % step != 0) continue;
    set(cr, kText);
    const auto lines = lines_of(chart.columns[c]);
    for (std::size_t i = 0; i < lines.size(); ++i) text(cr, left + (c + 0.5) * col_w, top_margin + plot_h + 16 + 12 * i, lines[i], 11, 0.5);
  }
  auto style = [&](std::size_t s, double alpha = 1.0) {
    set(cr, kSeries[s % kSeries.size()], alpha);
    // Past the palette, the same colours again dashed, then dotted.
    const std::size_t round = (s / kSeries.size()) % 3;
    const double dashes[2][2] = {{6, 3}, {1.5, 2.5}};
    if (round == 0) cairo_set_dash(cr, nullptr, 0, 0);
    else cairo_set_dash(cr, dashes[round - 1], 2, 0);
  };
  for (std::size_t s = 0; s < n_ser; ++s) {
    const auto& series = chart.series[s];
    // Whiskers: the run's fastest to slowest repetition.
    style(s, 0.45);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, 1.0);
    for (std::size_t c = 0; c < n_col && c < series.lows.size() && c < series.highs.size(); ++c)
      if (series.lows[c] && series.highs[c] && *series.lows[c] > 0 && *series.highs[c] > 0) {
        cairo_move_to(cr, x_of(c, s), y_of(*series.lows[c]));
        cairo_line_to(cr, x_of(c, s), y_of(*series.highs[c]));
      }
    cairo_stroke(cr);
    // The line: one stroke per series (broken where a run did not measure it). A benchmark with a
    // single point still gets a short stroke, so that every series is one path.
    style(s);
    cairo_set_line_width(cr, kTrendLineWidth);
    bool open = false;
    std::size_t points = 0, last = 0;
    for (std::size_t c = 0; c < n_col && c < series.values.size(); ++c) {
      if (!series.values[c] || !(*series.values[c] > 0)) {
        open = false;
        continue;
      }
      const double x = x_of(c, s), y = y_of(*series.values[c]);
      if (open) cairo_line_to(cr, x, y); else cairo_move_to(cr, x, y);
      open = true;
      ++points;
      last = c;
    }
    if (points == 1) {
      const double y = y_of(*series.values[last]);
      cairo_move_to(cr, x_of(last, s) - 4, y);
      cairo_line_to(cr, x_of(last, s) + 4, y);
    }
    if (points == 0) {  // nothing measured: still one (invisible) path, so the count holds
      cairo_move_to(cr, left, top_margin);
      cairo_line_to(cr, left, top_margin);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    set(cr, kSeries[s % kSeries.size()]);
    for (std::size_t c = 0; c < n_col && c < series.values.size(); ++c)
      if (series.values[c] && *series.values[c] > 0) {
        cairo_new_sub_path(cr);
        cairo_arc(cr, x_of(c, s), y_of(*series.values[c]), 2.5, 0, 2 * M_PI);
      }
    cairo_fill(cr);
    if (series.flagged && points > 0) {
      set(cr, kText);
      cairo_set_line_width(cr, 1.25);
      cairo_new_sub_path(cr);
      cairo_arc(cr, x_of(last, s), y_of(*series.values[last]), 6.0, 0, 2 * M_PI);
      cairo_stroke(cr);
    }
  }
  cairo_set_line_width(cr, 1.0);
  axes(cr, {left, top_margin, plot_w, plot_h}, height_px, "recorded runs (commit), oldest left", chart.y_label);
  for (std::size_t s = 0; s < n_ser; ++s) {
    const double y = top_margin + 10 + s * 18;
    style(s);
    // Colour and dash of the line, drawn wider: only the series lines carry kTrendLineWidth.
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, left + plot_w + 12, y - 4);
    cairo_line_to(cr, left + plot_w + 34, y - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    set(cr, kText);
    const auto& label = chart.series[s].label;
    text(cr, left + plot_w + 40, y + 2, chart.series[s].flagged ? label + "  (REGRESSION)" : label, 11);
  }
  return canvas.finish();
}

void draw_map(const MapScene& scene, const std::filesystem::path& out, int width_px) {
  write_output_file(out, render_map(scene, format_of(out), width_px));
}

void draw_bar_chart(const BarChart& chart, const std::filesystem::path& out, int width_px, int height_px) {
  write_output_file(out, render_bar_chart(chart, format_of(out), width_px, height_px));
}

void draw_log_scatter(const ScatterChart& chart, const std::filesystem::path& out, int width_px, int height_px) {
  write_output_file(out, render_log_scatter(chart, format_of(out), width_px, height_px));
}

void draw_trend_chart(const TrendChart& chart, const std::filesystem::path& out, int width_px) {
  write_output_file(out, render_trend_chart(chart, format_of(out), width_px));
}

}  // namespace vigil::experiments::draw
