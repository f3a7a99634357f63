// A printed table (title, header, rows of already formatted cells, notes) and its Markdown and
// CSV forms, plus the number formatting and the sample statistics every table of the paper uses
// (means of per-instance values with sample standard deviations, NOTES.md §3).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vigil::experiments::tables {

// One of our numbers set beside the paper's printed one in a comparison table, as numbers, so
// that a renderer (vigil report) can mark the differences without parsing cells back. `ours` is
// the value before formatting where the table code has it (Tables 5, 6, 9-11, Appendix B), else
// the printed cell (Tables 3, 7, 8: two decimals).
struct PaperDelta {
  std::size_t row = 0, paper_column = 0, ours_column = 0;
  double paper = 0, ours = 0;
  double tolerance = 0;         // |ours - paper| > tolerance counts as a difference
  std::string tolerance_basis;  // where the tolerance comes from, e.g. "the paper's σ_GR of this row"
  bool differs() const;
};

struct Table {
  std::string id;     // file stem, e.g. "table5_ratios_by_range"
  std::string title;  // e.g. "Table 5: GR and LR per visibility range"
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;
  std::vector<PaperDelta> paper_deltas;  // comparison tables only; not part of the Markdown/CSV
};

// "# title", a pipe table (or "(no rows)") and the notes as a list.
std::string to_markdown(const Table& table, int heading_level = 1);
// RFC 4180: header line, then one line per row; cells with , " or newline are quoted.
std::string to_csv(const Table& table);

struct Summary {
  std::size_t n = 0;
  double mean = 0;
  std::optional<double> sd;  // sample SD (n - 1); undefined for n < 2
};
Summary summarize(std::span<const double> values);  // n = 0 gives mean 0, no SD

// Fixed decimals, never "-0.00".
std::string fixed(double value, int decimals);
// "n/a" when undefined.
std::string fixed(const std::optional<double>& value, int decimals);
// A visibility range as the paper prints it in text: "inf", "10", "1.5".
std::string range_text(double range);

}  // namespace vigil::experiments::tables
