// vigil tables end to end on fixture sweep directories: every table file, the comparison sheet
// and the Fig. 8 charts are written; shuffled runs.jsonl lines give byte-identical output (the
// Fig. 10 timing table aside); bad records exit 1 naming file and line; and the tables of a real
// smoke sweep agree with its runs.jsonl.
#include <gtest/gtest.h>

#include <array>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vigil::test::run_vigil;

json record(const std::string& map, const std::string& range, const std::string& algorithm, int seed, int guards, double length) {
  return {{"job", map + "/d=" + range + "/" + algorithm + "/seed=" + std::to_string(seed)},
          {"map", map + ".txt"}, {"map_label", map},
          {"range", range == "inf" ? json("inf") : json(std::stod(range))}, {"disk_vertices", 24},
          {"algorithm", algorithm}, {"planner", algorithm == "CPP" ? "cpp" : "rds"},
          {"params", {{"reduce", false}, {"samples", 25}}}, {"seed", seed}, {"status", "ok"}, {"guards", guards},
          {"coverage", {{"covered_fraction", 1.0}, {"uncovered_area", 0.0}}},
          {"tour", {{"length", length}, {"lower_bound", length}, {"exact", true}}},
          {"map_properties", {{"width", 10.0}, {"height", 12.0}, {"holes", 1}, {"vertices", 12}, {"free_area", 100.0}}},
          {"timing_s", {{"plan", 0.1 * seed + guards}, {"tour", 0.5}, {"total", 1.0 * seed}}},
          {"disturbance", {{"range", {{{"fraction", 0.9}, {"range", 0.0}, {"coverage_pct", 99.0 - seed}}}}}},
          {"solution_file", nullptr}};
}

std::vector<std::string> lines() {
  std::vector<std::string> out;
  for (const std::string map : {"dense", "beta"})
    for (const std::string d : {"4", "inf"}) {
      out.push_back(record(map, d, "CPP", 1, 40, 200).dump());
      for (int s = 1; s <= 3; ++s) out.push_back(record(map, d, "RDS", s, 20 + s, 150 + 5 * s).dump());
    }
  json f = record("beta", "4", "RDS", 4, 0, 0);
  f.erase("guards");
  f["status"] = "failed";
  f["error"] = "rds: stuck";
  out.push_back(f.dump());
  return out;
}

fs::path temp_root() { return fs::temp_directory_path() / ("vigil_cli_tables_test_" + std::to_string(::getpid())); }

struct TempCleanup : ::testing::Environment {
  void TearDown() override { fs::remove_all(temp_root()); }
};
const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new TempCleanup);

fs::path sweep_dir(const std::string& name, std::vector<std::string> content) {
  const auto dir = temp_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream out(dir / "runs.jsonl");
  for (const auto& l : content) out << l << "\n";
  return dir;
}

TEST(CliTables, WritesEveryTableAndIsOrderIndependent) {
  auto content = lines();
  const auto a = sweep_dir("a", content);
  std::shuffle(content.begin(), content.end(), std::mt19937(3));
  const auto b = sweep_dir("b", content);
  // Without the shared folder the comparison must still be written (our columns only).
  const char* shared = std::getenv("VIGIL_SHARED_DIR");
  const std::string saved = shared ? shared : "";
  ::unsetenv("VIGIL_SHARED_DIR");
  for (const auto& dir : {a, b}) {
    const auto r = run_vigil("tables " + dir.string() + " --paper-dir /nonexistent-paper");
    EXPECT_EQ(r.exit_code, 2) << r.output;  // an explicit paper folder must exist
    const auto ok = run_vigil("tables " + dir.string());
    ASSERT_EQ(ok.exit_code, 0) << ok.output;
    EXPECT_NE(ok.output.find("17 records (1 failed)"), std::string::npos) << ok.output;
  }
  if (shared) ::setenv("VIGIL_SHARED_DIR", saved.c_str(), 1);
  for (const char* file : {"table2_map_properties", "table5_ratios_by_range", "table6_overall", "table8_range_disturbance",
                           "table9_11_dense", "table9_11_beta", "failures", "missing_references", "fig10_time_vs_guards"}) {
    EXPECT_TRUE(fs::exists(a / "tables" / (std::string(file) + ".md"))) << file;
    EXPECT_TRUE(fs::exists(a / "tables" / (std::string(file) + ".csv"))) << file;
  }
  EXPECT_NE(vigil::test::read_text(a / "tables" / "failures.md").find("beta/d=4/RDS/seed=4"), std::string::npos);
  const auto comparison = vigil::test::read_text(a / "tables" / "comparison.md");
  EXPECT_NE(comparison.find("Paper columns skipped: VIGIL_SHARED_DIR is unset"), std::string::npos) << comparison;
  EXPECT_EQ(comparison.find("(paper)"), std::string::npos);
  EXPECT_NE(vigil::test::read_text(a / "tables" / "index.md").find("table3_rds_samples: no RDS run with samples m = 1"), std::string::npos);
  // Table 5 in CSV: CPP rows are exactly 1.00.
  const auto t5 = vigil::test::read_text(a / "tables" / "table5_ratios_by_range.csv");
  EXPECT_NE(t5.find("inf,CPP,2,1.00,0.00,1.00,0.00\n"), std::string::npos) << t5;
  for (const auto& entry : fs::directory_iterator(a / "tables")) {
    const auto name = entry.path().filename().string();
    if (name.rfind("fig10_", 0) == 0) continue;  // wall clock, differs by design
    EXPECT_EQ(vigil::test::read_text(entry.path()), vigil::test::read_text(b / "tables" / name)) << name;
  }
  for (const char* fig : {"fig8_gr.svg", "fig8_lr.svg"}) {
    const auto svg = vigil::test::read_text(a / "figures" / fig);
    EXPECT_NE(svg.find("<svg"), std::string::npos) << fig;
    EXPECT_EQ(svg, vigil::test::read_text(b / "figures" / fig)) << fig;
  }
  for (const char* fig : {"fig8_gr.png", "fig8_lr.png", "fig10_time_vs_guards.png"}) EXPECT_EQ(vigil::test::read_text(a / "figures" / fig).substr(1, 3), "PNG") << fig;
}

TEST(CliTables, BadRecordExitsWithFileAndLine) {
  auto content = lines();
  content.insert(content.begin() + 2, "{\"job\": \"x\", \"map\": ");
  const auto dir = sweep_dir("bad", content);
  const auto r = run_vigil("tables " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "runs.jsonl").string() + ":3: invalid JSON"), std::string::npos) << r.output;
  const auto missing = run_vigil("tables " + (dir / "nope").string());
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
}

TEST(CliTables, ComparisonWithTheSharedPaperTables) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto dir = sweep_dir("paper", lines());
  std::ofstream(dir / "tables_stale.md");  // not ours: in the sweep folder, left alone
  fs::create_directories(dir / "tables");
  std::ofstream(dir / "tables" / "table3_rds_samples.md") << "stale";  // from an earlier run: removed
  const auto r = run_vigil("tables " + dir.string() + " --paper-dir " + shared.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto comparison = vigil::test::read_text(dir / "tables" / "comparison.md");
  // dense at d = 4 is Fig. 11 of Appendix B: CPP 285 guards, 270 m in the paper.
  EXPECT_NE(comparison.find("| dense | 4 | CPP | 1 | 285 | 40.0 | -245.0 | 270 | 200.0 | -70.0 |"), std::string::npos) << comparison;
  EXPECT_NE(comparison.find("GR (paper)"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "tables" / "table3_rds_samples.md"));
  EXPECT_TRUE(fs::exists(dir / "tables_stale.md"));
}

// CSV as written by the tables (cells quoted only when they contain a comma or a quote).
std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(vigil::test::read_text(file));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string cell;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
        else if (c == '"') quoted = false;
        else cell += c;
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        row.push_back(cell), cell.clear();
      } else {
        cell += c;
      }
    }
    row.push_back(cell);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string range_key(const json& range) {
  if (range.is_string()) return range.get<std::string>();
  std::ostringstream s;
  s << range.get<double>();
  return s.str();
}

// A real sweep, not hand-built records: `vigil sweep configs/smoke.json` into a temp folder,
// then `vigil tables` on it; Tables 9-11 (mean guards and tour length per map, range and
// algorithm) and Table 2 (map properties) must match values recomputed here from runs.jsonl.
TEST(CliTables, RealSweepTablesMatchItsRecords) {
  const fs::path config = fs::path(VIGIL_TEST_DATA).parent_path().parent_path() / "configs" / "smoke.json";
  const fs::path out = temp_root() / "smoke";
  fs::remove_all(out);
  const auto sweep = run_vigil("sweep " + config.string() + " --out " + out.string() + " -j 1");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  const auto tables = run_vigil("tables " + out.string());
  ASSERT_EQ(tables.exit_code, 0) << tables.output;

  // The records: every job ok; group by (map label, range, algorithm label).
  struct Cell {
    std::vector<double> guards, lengths;
  };
  std::map<std::string, std::map<std::string, std::map<std::string, Cell>>> cells;  // map -> range -> algorithm
  std::map<std::string, json> properties;
  std::size_t records = 0;
  std::stringstream runs(vigil::test::read_text(out / "runs.jsonl"));
  std::string line;
  while (std::getline(runs, line)) {
    const json r = json::parse(line);
    ++records;
    ASSERT_EQ(r.at("status"), "ok") << line;
    auto& c = cells[r.at("map_label")][range_key(r.at("range"))][r.at("algorithm")];
    c.guards.push_back(r.at("guards").get<double>());
    c.lengths.push_back(r.at("tour").at("length").get<double>());
    properties.emplace(r.at("map_label"), r.at("map_properties"));
  }
  // smoke.json: 2 maps x 2 ranges x (2 CPP variants x 1 seed + 5 variants x 2 seeds).
  EXPECT_EQ(records, 2u * 2u * (2u + 5u * 2u));
  ASSERT_EQ(cells.size(), 2u);

  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  for (const auto& [map_label, by_range] : cells) {
    const auto csv = read_csv(out / "tables" / ("table9_11_" + map_label + ".csv"));
    ASSERT_GE(csv.size(), 1u + by_range.size()) << map_label;
    const auto& header = csv[0];
    EXPECT_EQ(header[0], "d [m]");
    std::size_t checked = 0;
    for (std::size_t row = 1; row < csv.size(); ++row) {
      const auto it = by_range.find(csv[row][0]);
      ASSERT_NE(it, by_range.end()) << map_label << ": table row for range " << csv[row][0] << " without records";
      for (const auto& [algorithm, cell] : it->second) {
        const auto guards_col = std::find(header.begin(), header.end(), algorithm + " guards");
        const auto length_col = std::find(header.begin(), header.end(), algorithm + " length [m]");
        ASSERT_NE(guards_col, header.end()) << algorithm;
        ASSERT_NE(length_col, header.end()) << algorithm;
        // One decimal in the table: within half a unit of the mean recomputed here.
        EXPECT_NEAR(std::stod(csv[row][guards_col - header.begin()]), mean(cell.guards), 0.05 + 1e-9)
            << map_label << " d=" << csv[row][0] << " " << algorithm;
        EXPECT_NEAR(std::stod(csv[row][length_col - header.begin()]), mean(cell.lengths), 0.05 + 1e-9)
            << map_label << " d=" << csv[row][0] << " " << algorithm;
        checked += 2;
      }
    }
    EXPECT_EQ(checked, 2u * 2u * 7u) << map_label;  // 2 ranges x 7 algorithms x (guards, length)
  }

  // Table 2: one row per map, holes and vertices as the records report them.
  const auto table2 = read_csv(out / "tables" / "table2_map_properties.csv");
  ASSERT_EQ(table2.size(), 1u + properties.size());
  const auto& header = table2[0];
  const auto holes_col = std::find(header.begin(), header.end(), "holes") - header.begin();
  const auto vertices_col = std::find(header.begin(), header.end(), "vertices") - header.begin();
  ASSERT_LT(static_cast<std::size_t>(holes_col), header.size());
  ASSERT_LT(static_cast<std::size_t>(vertices_col), header.size());
  for (std::size_t row = 1; row < table2.size(); ++row) {
    const json& p = properties.at(table2[row][0]);
    EXPECT_EQ(table2[row][holes_col], std::to_string(p.at("holes").get<long long>()));
    EXPECT_EQ(table2[row][vertices_col], std::to_string(p.at("vertices").get<long long>()));
  }

  // scripts/readme-numbers (the README's result tables): one row per (map, range, algorithm),
  // its run count and mean guards and length as recomputed here from the records.
  const fs::path script = fs::path(VIGIL_TEST_DATA).parent_path().parent_path() / "scripts" / "readme-numbers";
  FILE* pipe = popen((script.string() + " " + out.string() + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string printed;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) printed.append(buffer.data(), n);
  ASSERT_EQ(pclose(pipe), 0) << printed;
  std::size_t rows = 0;
  std::stringstream lines(printed);
  while (std::getline(lines, line)) {
    std::vector<std::string> col;  // "| map, d | method | runs | paper | guards | paper | length | ..."
    std::stringstream cells_of(line);
    for (std::string c; std::getline(cells_of, c, '|');) col.push_back(c.substr(c.find_first_not_of(' ') == std::string::npos ? 0 : c.find_first_not_of(' ')));
    if (col.size() < 8 || col[1].find(", ") == std::string::npos || col[1].rfind("map, d", 0) == 0) continue;  // not the header
    const std::string map_label = col[1].substr(0, col[1].find(", "));
    std::string range = col[1].substr(col[1].find(", ") + 2);
    range = range.substr(0, range.find_last_not_of(' ') + 1);
    std::string algorithm = col[2].substr(0, col[2].find_last_not_of(' ') + 1);
    ASSERT_TRUE(cells.count(map_label) && cells[map_label].count(range) && cells[map_label][range].count(algorithm))
        << "readme-numbers row without records: " << line;
    const Cell& cell = cells[map_label][range][algorithm];
    EXPECT_EQ(std::stoul(col[3]), cell.guards.size()) << line;
    EXPECT_NEAR(std::stod(col[5]), mean(cell.guards), 0.05 + 1e-9) << line;
    EXPECT_NEAR(std::stod(col[7]), mean(cell.lengths), 0.05 + 1e-9) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2u * 2u * 7u) << printed;
}

}  // namespace
