#include "experiments/tables/table.hpp"

#include <cmath>
#include <cstdio>

namespace vigil::experiments::tables {

namespace {

std::string markdown_cell(const std::string& cell) {
  std::string out;
  for (char c : cell) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string pipe_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const auto& c : cells) line.append(" ").append(markdown_cell(c)).append(" |");
  return line + "\n";
}

}  // namespace

bool PaperDelta::differs() const { return std::fabs(ours - paper) > tolerance; }

std::string to_markdown(const Table& table, int heading_level) {
  std::string out = std::string(heading_level, '#') + " " + table.title + "\n\n";
  if (table.rows.empty()) {
    out += "(no rows)\n";
  } else {
    out += pipe_row(table.columns);
    out += "|";
    for (std::size_t i = 0; i < table.columns.size(); ++i) out += "---|";
    out += "\n";
    for (const auto& row : table.rows) out += pipe_row(row);
  }
  if (!table.notes.empty()) {
    out += "\n";
    for (const auto& note : table.notes) out += "- " + note + "\n";
  }
  return out;
}

std::string to_csv(const Table& table) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i) out.append(i ? "," : "").append(csv_cell(cells[i]));
    return out + "\n";
  };
  std::string out = line(table.columns);
  for (const auto& row : table.rows) out += line(row);
  return out;
}

Summary summarize(std::span<const double> values) {
  Summary s;
  s.n = values.size();
  if (s.n == 0) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n >= 2) {
    // Two passes: identical values (CPP against itself) give exactly 0, not rounding noise.
    double squares = 0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  }
  return s;
}

std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "n/a";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

std::string fixed(const std::optional<double>& value, int decimals) { return value ? fixed(*value, decimals) : "n/a"; }

std::string range_text(double range) {
  if (std::isinf(range)) return "inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", range);
  return buffer;
}

}  // namespace vigil::experiments::tables
