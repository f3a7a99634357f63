// The paper's numbers as transcribed in ../shared/paper/tables/*.csv (NOTES.md §0: cells kept as
// printed, "inf" for unlimited range, empty cells where the print is garbled). Read, never
// copied into the repository; the comparison sheet puts them beside ours.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vigil::experiments::tables {

struct CsvTable {
  std::string source;  // the file, for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Column index by name; throws InputError naming the file when absent.
  std::size_t column(const std::string& name) const;
};

// Throws InputError (file, line) for an unreadable file or a row with the wrong cell count.
CsvTable read_csv(const std::filesystem::path& file);

// The paper's tables by file stem ("table5_rds_bp_by_range", ...). A table whose file is absent
// is simply missing (the comparison says so); a present but malformed file throws.
struct PaperTables {
  std::filesystem::path dir;
  std::map<std::string, CsvTable> tables;
  const CsvTable* find(const std::string& stem) const;
};
PaperTables load_paper_tables(const std::filesystem::path& dir);

// The folder of the paper's CSVs given that folder, the paper folder above it (DIR/tables) or the
// shared folder (DIR/paper/tables); nullopt when none holds table5_rds_bp_by_range.csv.
std::optional<std::filesystem::path> paper_tables_dir(const std::filesystem::path& dir);

// A printed cell as a number ("inf" allowed); nullopt for an empty (garbled) cell.
std::optional<double> paper_number(const std::string& cell);

}  // namespace vigil::experiments::tables
