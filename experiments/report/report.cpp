#include "experiments/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <map>
#include <set>

namespace vigil::experiments::report {

namespace {

using experiments::JobRecord;
using tables::Table;

// Everything the page needs besides its data: no external stylesheet, font or script, and a
// Content-Security-Policy that lets the browser load nothing but the page itself and its data:
// images, so a report can never reach the network.
const char* kHead = R"(<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src data:; style-src 'unsafe-inline'; script-src 'unsafe-inline'">
<style>
body { font-family: "DejaVu Sans", Verdana, sans-serif; font-size: 14px; margin: 1.5em auto; max-width: 1400px; padding: 0 1em; color: #111; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { border-bottom: 2px solid #345; margin-top: 2em; } h3 { margin-bottom: 0.3em; }
nav a { margin-right: 1em; }
table { border-collapse: collapse; margin: 0.8em 0 0.3em; }
caption { caption-side: top; text-align: left; font-weight: bold; padding: 0.3em 0; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; }
th { background: #e8edf3; } table.sortable th { cursor: pointer; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.paper { color: #555; background: #f6f6f6; }
td.off, span.off { background: #ffc9c9; font-weight: bold; }
dl.provenance { display: grid; grid-template-columns: max-content auto; gap: 0.2em 1em; }
dl.provenance dt { font-weight: bold; } dl.provenance dd { margin: 0; word-break: break-all; }
ul.notes { font-size: 0.9em; color: #333; margin-top: 0; }
.maps { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0.5em 0; } figure img { max-width: 100%; border: 1px solid #ccc; }
.maps figure { width: 400px; } .maps figure img { width: 400px; }
.charts figure img { width: 900px; }
#filter { background: #eef3f8; border: 1px solid #bcd; padding: 0.5em; position: sticky; top: 0; }
#filter label { margin-right: 1em; }
</style>
)";

// Sorting (click a column heading; again to reverse) and the filter by map, algorithm and range
// (elements with data-filter and a data-map / data-algorithm / data-range that differs from the
// chosen value are hidden). Without JavaScript the form stays hidden and everything is shown.
const char* kScript = R"(<script>
(function () {
  var form = document.getElementById('filter');
  form.hidden = false;
  function apply() {
    var keys = ['map', 'algorithm', 'range'];
    document.querySelectorAll('[data-filter]').forEach(function (el) {
      el.hidden = keys.some(function (k) {
        var want = form.elements[k].value, have = el.getAttribute('data-' + k);
        return want !== '' && have !== null && have !== want;
      });
    });
  }
  form.addEventListener('change', apply);
  function key(cell) {
    var t = cell.textContent.trim(), x = t === 'inf' ? Infinity : parseFloat(t);
    return isNaN(x) ? [1, t] : [0, x];
  }
  document.querySelectorAll('table.sortable th').forEach(function (th) {
    th.title = 'sort';
    th.addEventListener('click', function () {
      var body = th.closest('table').tBodies[0], i = th.cellIndex, dir = th.dataset.dir === 'up' ? -1 : 1;
      th.dataset.dir = dir === 1 ? 'up' : 'down';
      Array.from(body.rows).sort(function (a, b) {
        var p = key(a.cells[i]), q = key(b.cells[i]);
        return dir * (p[0] - q[0] || (p[1] < q[1] ? -1 : p[1] > q[1] ? 1 : 0));
      }).forEach(function (row) { body.appendChild(row); });
    });
  });
})();
</script>
)";

std::string e(std::string_view text) { return html_escape(text); }

bool numeric_cell(const std::string& cell) {
  if (cell.empty()) return false;
  if (cell == "n/a" || cell == "inf") return true;
  return tables::paper_number(cell[0] == '+' ? cell.substr(1) : cell).has_value();
}

std::string json_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

// A number as the page prints thresholds and differences: up to 4 significant digits.
std::string short_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

// Filter attributes of a row from the table's columns named map, algorithm and d [m].
struct FilterColumns {
  std::optional<std::size_t> map, algorithm, range;
  bool any() const { return map || algorithm || range; }
};
FilterColumns filter_columns(const Table& t) {
  FilterColumns f;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == "map" && !f.map) f.map = i;
    if (t.columns[i] == "algorithm" && !f.algorithm) f.algorithm = i;
    if (t.columns[i] == "d [m]" && !f.range) f.range = i;
  }
  return f;
}

// The map of a per-map table (Tables 9-11 are one table per map and name it in the title:
// "... on LABEL (means over runs)"), so that the map filter hides the whole table.
std::string table_map(const Table& t, const std::set<std::string>& maps) {
  if (t.id.rfind("table9_11_", 0) != 0) return "";
  for (const auto& m : maps)
    if (t.title.find(" on " + m + " (") != std::string::npos) return m;
  return "";
}

void render_table(std::string& out, const Table& t, const std::set<std::string>& maps) {
  const auto filter = filter_columns(t);
  const std::string map = table_map(t, maps);
  out += "<section class=\"table\" id=\"" + e(t.id) + "\"";
  if (!map.empty()) out += " data-filter data-map=\"" + e(map) + "\"";
  out += ">\n<table class=\"data sortable\">\n<caption>" + e(t.title) + "</caption>\n<thead><tr>";
  for (const auto& c : t.columns) out += "<th>" + e(c) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  // Cells of ours and of the paper that PaperDelta pairs, by (row, column).
  std::map<std::pair<std::size_t, std::size_t>, const tables::PaperDelta*> ours_cells;
  std::set<std::pair<std::size_t, std::size_t>> paper_cells;
  std::size_t marked = 0;
  for (const auto& d : t.paper_deltas) {
    ours_cells[{d.row, d.ours_column}] = &d;
    paper_cells.insert({d.row, d.paper_column});
    marked += d.differs() ? 1 : 0;
  }
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    out += "<tr";
    if (filter.any()) {
      out += " data-filter";
      if (filter.map && *filter.map < row.size()) out += " data-map=\"" + e(row[*filter.map]) + "\"";
      if (filter.algorithm && *filter.algorithm < row.size()) out += " data-algorithm=\"" + e(row[*filter.algorithm]) + "\"";
      if (filter.range && *filter.range < row.size()) out += " data-range=\"" + e(row[*filter.range]) + "\"";
    }
    out += ">";
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::vector<std::string> classes;
      if (numeric_cell(row[c])) classes.push_back("num");
      std::string title;
      if (paper_cells.count({r, c})) classes.push_back("paper");
      if (const auto it = ours_cells.find({r, c}); it != ours_cells.end()) {
        const auto& d = *it->second;
        classes.push_back(d.differs() ? "off" : "within");
        title = "|ours - paper| = " + short_number(std::fabs(d.ours - d.paper)) + (d.differs() ? " > " : " <= ") +
                short_number(d.tolerance) + " (" + d.tolerance_basis + ")";
      }
      out += "<td";
      if (!classes.empty()) {
        out += " class=\"";
        for (std::size_t k = 0; k < classes.size(); ++k) out += (k ? " " : "") + classes[k];
        out += "\"";
      }
      if (!title.empty()) out += " title=\"" + e(title) + "\"";
      out += '>';
      out += e(row[c]);
      out += "</td>";
    }
    out += "</tr>\n";
  }
  out += "</tbody>\n</table>\n";
  std::vector<std::string> notes = t.notes;
  if (t.rows.empty()) notes.insert(notes.begin(), "(no rows)");
  if (!t.paper_deltas.empty())
    notes.push_back(std::to_string(marked) + " of " + std::to_string(t.paper_deltas.size()) +
                    " values of ours beside the paper's differ by more than their threshold (marked).");
  if (!notes.empty()) {
    out += "<ul class=\"notes\">\n";
    for (const auto& n : notes) out += "<li>" + e(n) + "</li>\n";
    out += "</ul>\n";
  }
  out += "</section>\n";
}

void render_figure(std::string& out, const Figure& f) {
  out += "<figure id=\"" + e(f.id) + "\"";
  if (!f.map.empty() || !f.algorithm.empty() || !f.range.empty()) {
    out += " data-filter";
    if (!f.map.empty()) out += " data-map=\"" + e(f.map) + "\"";
    if (!f.algorithm.empty()) out += " data-algorithm=\"" + e(f.algorithm) + "\"";
    if (!f.range.empty()) out += " data-range=\"" + e(f.range) + "\"";
  }
  out += "><img alt=\"" + e(f.caption) + "\" src=\"data:image/svg+xml;base64," + base64(f.svg) + "\">";
  out += "<figcaption>" + e(f.caption) + "</figcaption></figure>\n";
}

void render_notes(std::string& out, const std::vector<std::string>& notes) {
  if (notes.empty()) return;
  out += "<ul class=\"notes\">\n";
  for (const auto& n : notes) out += "<li>" + e(n) + "</li>\n";
  out += "</ul>\n";
}

void provenance_item(std::string& out, const std::string& name, const std::string& value) {
  if (value.empty()) return;
  out += "<dt>" + e(name) + "</dt><dd>" + e(value) + "</dd>\n";
}

void render_provenance(std::string& out, const ReportInput& in, const Table* failures) {
  const auto& m = in.manifest.is_object() ? in.manifest : nlohmann::json::object();
  const auto& records = *in.records;
  std::size_t failed = 0;
  for (const auto& r : records) failed += r.ok ? 0 : 1;
  out += "<section id=\"provenance\">\n<h2>Provenance</h2>\n<dl class=\"provenance\">\n";
  provenance_item(out, "sweep folder", in.dir);
  provenance_item(out, "config", m.contains("config") ? json_text(m["config"]) : "");
  if (in.config.is_object() && in.config.contains("description")) provenance_item(out, "description", json_text(in.config["description"]));
  std::string commit = m.contains("git_commit") ? json_text(m["git_commit"]) : "";
  if (!commit.empty() && m.contains("git_dirty") && m["git_dirty"].is_boolean())
    commit += m["git_dirty"].get<bool>() ? " (working tree dirty)" : " (clean)";
  provenance_item(out, "commit", commit);
  provenance_item(out, "vigil version", m.contains("version") ? json_text(m["version"]) : "");
  std::string machine = m.contains("host") ? "host " + json_text(m["host"]) : "";
  if (m.contains("compiler")) machine += (machine.empty() ? "" : ", ") + std::string("compiler ") + json_text(m["compiler"]);
  if (m.contains("dependencies") && m["dependencies"].is_object())
    for (const auto& [name, version] : m["dependencies"].items()) machine += ", " + name + " " + json_text(version);
  provenance_item(out, "machine", machine);
  provenance_item(out, "started", m.contains("start_time") ? json_text(m["start_time"]) : "");
  if (m.contains("resumed") && m["resumed"].is_array() && !m["resumed"].empty()) {
    std::string resumed;
    for (const auto& r : m["resumed"]) resumed += (resumed.empty() ? "" : "; ") + (r.is_object() && r.contains("start_time") ? json_text(r["start_time"]) : json_text(r));
    provenance_item(out, "resumed", resumed);
  }
  provenance_item(out, "command", m.contains("command") ? json_text(m["command"]) : "");
  std::string workers = m.contains("workers") ? json_text(m["workers"]) : "";
  if (m.contains("shard") && !m["shard"].is_null()) workers += ", shard " + json_text(m["shard"]);
  provenance_item(out, "workers", workers);
  provenance_item(out, "maps folder", m.contains("maps_dir") ? json_text(m["maps_dir"]) : "");
  std::string jobs = std::to_string(records.size()) + " records: " + std::to_string(records.size() - failed) + " ok, " +
                     std::to_string(failed) + " failed";
  if (m.contains("jobs_in_shard") && m["jobs_in_shard"].is_number_integer()) {
    const auto planned = m["jobs_in_shard"].get<long long>();
    jobs += " (" + std::to_string(planned) + " jobs planned";
    if (planned > static_cast<long long>(records.size())) jobs += ", " + std::to_string(planned - static_cast<long long>(records.size())) + " not recorded";
    jobs += ")";
  }
  provenance_item(out, "jobs", jobs);
  if (!in.manifest.is_object()) provenance_item(out, "manifest", "no manifest.json in the sweep folder");
  out += "</dl>\n";
  if (failures != nullptr) render_table(out, *failures, {});
  out += "</section>\n";
}

}  // namespace

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 | static_cast<unsigned char>(bytes[i + 2]);
    out += digits[v >> 18 & 63], out += digits[v >> 12 & 63], out += digits[v >> 6 & 63], out += digits[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += digits[v >> 18 & 63], out += digits[v >> 12 & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += digits[v >> 18 & 63], out += digits[v >> 12 & 63], out += digits[v >> 6 & 63], out += '=';
  }
  return out;
}

std::string render_report(const ReportInput& in) {
  const auto& records = *in.records;
  const auto& set = *in.tables;
  std::set<std::string> maps;
  for (const auto& r : records) maps.insert(r.map_label);
  std::set<double> range_set;
  for (const auto& r : records) range_set.insert(r.range);
  std::vector<double> ranges(range_set.begin(), range_set.end());
  std::sort(ranges.begin(), ranges.end(), tables::range_before);

  std::string name = in.dir;
  if (in.manifest.is_object() && in.manifest.contains("config")) name = json_text(in.manifest["config"]);
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n";
  out += kHead;
  out += "<title>vigil report: " + e(name) + "</title>\n</head>\n<body>\n";
  out += "<h1>vigil report: " + e(name) + "</h1>\n";
  out += "<p>Inspection planning after Faigl, Kulich and Přeučil (2011): the sweep's tables beside the paper's, its "
         "figures and one solution per algorithm and map. Generated by <code>vigil report</code> from the sweep folder "
         "alone; the same folder gives the same page.</p>\n";
  out += "<nav><a href=\"#provenance\">Provenance</a><a href=\"#comparison\">Comparison with the paper</a>"
         "<a href=\"#tables\">Tables</a><a href=\"#figures\">Figures</a><a href=\"#maps\">Solutions per map</a></nav>\n";

  // The filter: hidden until the script shows it (it does nothing without JavaScript).
  out += "<form id=\"filter\" hidden>Filter: ";
  auto select = [&](const std::string& key, const std::string& label, const std::vector<std::string>& values) {
    out += "<label>" + e(label) + " <select name=\"" + key + "\"><option value=\"\">all</option>";
    for (const auto& v : values) out += "<option>" + e(v) + "</option>";
    out += "</select></label>";
  };
  select("map", "map", {maps.begin(), maps.end()});
  select("algorithm", "algorithm", tables::algorithm_order(records));
  std::vector<std::string> range_texts;
  for (double d : ranges) range_texts.push_back(tables::range_text(d));
  select("range", "d [m]", range_texts);
  out += " <small>(click a column heading to sort)</small></form>\n";

  const Table* failures = nullptr;
  for (const auto& t : set.tables)
    if (t.id == "failures") failures = &t;
  render_provenance(out, in, failures);

  out += "<section id=\"comparison\">\n<h2>Comparison with the paper</h2>\n";
  std::vector<std::string> notes = set.comparison_notes;
  notes.push_back(tables::paper_delta_rule());
  render_notes(out, notes);
  out += "<p>Legend: <span class=\"off\">value of ours beyond its threshold</span>; paper's values in grey; "
         "Δ = ours - paper at the printed precision.</p>\n";
  for (const auto& t : set.comparison) render_table(out, t, maps);
  if (set.comparison.empty()) out += "<p>(no comparison tables: no data the paper's tables cover)</p>\n";
  out += "</section>\n";

  out += "<section id=\"tables\">\n<h2>Tables</h2>\n<p>Every table <code>vigil tables</code> writes (DIR/tables/*.md, *.csv), "
         "from the same records. The failed jobs are listed under Provenance.</p>\n";
  for (const auto& t : set.tables)
    if (&t != failures) render_table(out, t, maps);
  for (const auto& t : set.timing) render_table(out, t, maps);
  if (!set.skipped.empty()) {
    out += "<p>Not written (no data):</p>\n";
    render_notes(out, set.skipped);
  }
  out += "</section>\n";

  out += "<section id=\"figures\">\n<h2>Figures</h2>\n<div class=\"charts\">\n";
  for (const auto& f : in.charts) render_figure(out, f);
  out += "</div>\n";
  render_notes(out, in.chart_notes);
  out += "</section>\n";

  out += "<section id=\"maps\">\n<h2>Solutions per map (Figs. 11-14)</h2>\n";
  render_notes(out, in.map_notes);
  for (const auto& m : in.maps) {
    out += "<section class=\"map\" data-filter data-map=\"" + e(m.map) + "\">\n<h3>" + e(m.map) + "</h3>\n<div class=\"maps\">\n";
    for (const auto& f : m.figures) render_figure(out, f);
    out += "</div>\n";
    render_notes(out, m.notes);
    out += "</section>\n";
  }
  out += "</section>\n";
  out += kScript;
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace vigil::experiments::report
