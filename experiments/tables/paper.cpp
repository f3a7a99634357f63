#include "experiments/tables/paper.hpp"

#include <charconv>
#include <fstream>
#include <limits>

#include "common/input_error.hpp"

namespace vigil::experiments::tables {

namespace {

std::vector<std::string> split_csv_line(const std::string& line, const std::string& source, int number) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else cells.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  if (quoted) throw InputError(source, number, "unterminated quoted cell");
  return cells;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw InputError(source, 1, "no column \"" + name + "\"");
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "cannot open");
  CsvTable table;
  table.source = file.string();
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    auto cells = split_csv_line(line, table.source, number);
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size())
      throw InputError(table.source, number,
                       "expected " + std::to_string(table.header.size()) + " cells, got " + std::to_string(cells.size()));
    table.rows.push_back(std::move(cells));
  }
  if (table.header.empty()) throw InputError(table.source, 0, "empty file");
  return table;
}

const CsvTable* PaperTables::find(const std::string& stem) const {
  const auto it = tables.find(stem);
  return it == tables.end() ? nullptr : &it->second;
}

PaperTables load_paper_tables(const std::filesystem::path& dir) {
  PaperTables paper;
  paper.dir = dir;
  for (const char* stem : {"table2_maps", "table3_rds_samples", "table5_rds_bp_by_range", "table6_overall",
                           "table7_position_disturbance", "table8_range_disturbance", "table9_jh", "table10_ta",
                           "table11_pb", "appendixB_examples"}) {
    const auto file = dir / (std::string(stem) + ".csv");
    if (std::filesystem::exists(file)) paper.tables.emplace(stem, read_csv(file));
  }
  return paper;
}

std::optional<std::filesystem::path> paper_tables_dir(const std::filesystem::path& dir) {
  for (const auto& candidate : {dir, dir / "tables", dir / "paper" / "tables"})
    if (std::filesystem::is_regular_file(candidate / "table5_rds_bp_by_range.csv")) return candidate;
  return std::nullopt;
}

std::optional<double> paper_number(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  if (cell == "inf") return std::numeric_limits<double>::infinity();
  double value = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

}  // namespace vigil::experiments::tables
