// vigil tables end to end on fixture sweep directories: every table file, the comparison sheet
// and the Fig. 8 charts are written; shuffled runs.jsonl lines give byte-identical output (the
// Fig. 10 timing table aside); bad records exit 1 naming file and line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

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

}  // namespace
