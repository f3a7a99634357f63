// The HTML report of a sweep (`vigil report DIR`): one self-contained page (no network, no
// external files; figures are SVG documents embedded as data: URIs) with the run's provenance,
// every table `vigil tables` writes, the paper's values beside ours with differences marked,
// and the figures. A pure function of its input, so the same sweep folder gives the same bytes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/tables/records.hpp"
#include "experiments/tables/tables.hpp"

namespace vigil::experiments::report {

// One picture: an SVG document and what the page says about it. `map`, `algorithm` and `range`
// (as range_text prints it) are the filter keys; empty ones do not take part in filtering.
struct Figure {
  std::string id;  // anchor in the page
  std::string caption;
  std::string svg;
  std::string map, algorithm, range;
};

// Per map, one solution drawing per algorithm (the pictures of the paper's Figs. 11-14).
struct MapFigures {
  std::string map;
  std::vector<Figure> figures;
  std::vector<std::string> notes;  // e.g. why an algorithm has no drawing
};

struct ReportInput {
  std::string dir;                         // the sweep folder as given (title, provenance)
  nlohmann::json manifest;                 // manifest.json, or null when absent
  nlohmann::json config;                   // config.json, or null when absent
  const std::vector<experiments::JobRecord>* records = nullptr;
  const tables::TableSet* tables = nullptr;
  std::vector<Figure> charts;              // Fig. 8 (GR, LR), Fig. 10
  std::vector<std::string> chart_notes;    // e.g. why a chart is missing
  std::vector<MapFigures> maps;
  std::vector<std::string> map_notes;      // e.g. "no solutions kept"
};

std::string render_report(const ReportInput& input);

// &, <, >, " and ' as character references: safe in text and in quoted attribute values.
std::string html_escape(std::string_view text);
// RFC 4648 base64 (with padding), for data: URIs.
std::string base64(std::string_view bytes);

}  // namespace vigil::experiments::report
