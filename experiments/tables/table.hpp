// A printed table (title, header, rows of already formatted cells, notes) and its Markdown and
// CSV forms, plus the number formatting and the sample statistics every table of the paper uses
// (means of per-instance values with sample standard deviations, NOTES.md §3).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vigil::experiments::tables {

struct Table {
  std::string id;     // file stem, e.g. "table5_ratios_by_range"
  std::string title;  // e.g. "Table 5: GR and LR per visibility range"
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;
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
