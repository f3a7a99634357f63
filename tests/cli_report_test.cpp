// `vigil report DIR` without a browser: bad folders and command lines give the documented exit
// codes and no page, the same folder gives the same bytes, every string from the records is
// HTML-escaped, and a value of ours beyond the paper's σ is marked. Expected cells are computed by
// hand from the records written here (the browser test, report_browser_test.cpp, loads real pages).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vigil::test::read_text;
using vigil::test::run_vigil;

fs::path temp_root() { return fs::temp_directory_path() / ("vigil_cli_report_test_" + std::to_string(::getpid())); }

struct TempCleanup : ::testing::Environment {
  void TearDown() override { fs::remove_all(temp_root()); }
};
const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new TempCleanup);

fs::path fresh_dir(const std::string& name) {
  const auto dir = temp_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

json record(const std::string& map, const std::string& algorithm, const std::string& planner, int seed, int guards, double length) {
  return {{"job", map + "/d=inf/" + algorithm + "/seed=" + std::to_string(seed)},
          {"map", "generated:office:1"},
          {"map_label", map},
          {"range", "inf"},
          {"disk_vertices", 24},
          {"algorithm", algorithm},
          {"planner", planner},
          {"params", {{"reduce", false}}},
          {"seed", seed},
          {"status", "ok"},
          {"guards", guards},
          {"coverage", {{"covered_fraction", 1.0}, {"uncovered_area", 0.0}}},
          {"tour", {{"length", length}, {"lower_bound", length}, {"exact", true}}},
          {"map_properties", {{"width", 20.0}, {"height", 10.0}, {"holes", 1}, {"vertices", 8}, {"free_area", 150.0}}},
          {"timing_s", {{"plan", 0.25}, {"tour", 0.5}, {"total", 1.0}}},
          {"solution_file", nullptr}};
}

void write_lines(const fs::path& file, const std::vector<json>& lines) {
  std::ofstream out(file);
  for (const auto& l : lines) out << l.dump() << "\n";
}

// CPP 10 guards / 100 m, RDS 5 guards / 76 m on one instance: GR 0.50, LR 0.76.
fs::path sweep_folder(const std::string& name, const std::string& map_label = "alpha", const std::string& rds_label = "RDS") {
  const auto dir = fresh_dir(name);
  write_lines(dir / "runs.jsonl", {record(map_label, "CPP", "cpp", 1, 10, 100), record(map_label, rds_label, "rds", 1, 5, 76)});
  return dir;
}

// The paper's Table 5 and 6 as transcribed (only their inf / RDS rows matter here).
fs::path paper_folder() {
  const auto dir = fresh_dir("paper");
  std::ofstream(dir / "table5_rds_bp_by_range.csv") << "d,rds_gr,rds_lr,rds_sigma_gr,rds_sigma_lr,bp_gr,bp_lr,bp_sigma_gr,bp_sigma_lr\n"
                                                       "inf,0.38,0.76,0.05,0.05,0.38,0.77,0.05,0.05\n";
  std::ofstream(dir / "table6_overall.csv") << "method,gr,lr,sigma_lr,sigma_gr\nCPP,1.00,1.00,0.00,0.00\nRDS,0.62,0.87,0.08,0.15\n";
  return dir;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(CliReport, MissingEmptyOrBrokenFoldersExit1WithoutAPage) {
  VIGIL_REQUIRE_EXE();
  const auto missing = temp_root() / "no-such-folder";
  auto r = run_vigil("report '" + missing.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(missing.string() + ": not a directory"), std::string::npos) << r.output;

  const auto empty = fresh_dir("empty");
  r = run_vigil("report '" + empty.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find((empty / "runs.jsonl").string() + ": cannot open"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(empty / "report" / "index.html"));

  const auto torn = fresh_dir("torn");
  std::ofstream(torn / "runs.jsonl") << record("alpha", "CPP", "cpp", 1, 10, 100).dump() << "\n{\"job\": \"half\n";
  r = run_vigil("report '" + torn.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find((torn / "runs.jsonl").string() + ":2:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(torn / "report" / "index.html"));

  // A kept solution must lie inside the sweep folder.
  const auto escape = fresh_dir("escape");
  auto bad = record("alpha", "CPP", "cpp", 1, 10, 100);
  bad["solution_file"] = "../elsewhere.json";
  write_lines(escape / "runs.jsonl", {bad});
  r = run_vigil("report '" + escape.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("runs.jsonl:1: field \"solution_file\""), std::string::npos) << r.output;

  const auto broken_manifest = sweep_folder("manifest");
  std::ofstream(broken_manifest / "manifest.json") << "{\"host\": \n";
  r = run_vigil("report '" + broken_manifest.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find((broken_manifest / "manifest.json").string() + ":"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(broken_manifest / "report" / "index.html"));
}

TEST(CliReport, BadCommandLineExits2AndUnwritableOutExits1) {
  VIGIL_REQUIRE_EXE();
  EXPECT_EQ(run_vigil("report").exit_code, 2);
  const auto dir = sweep_folder("cli");
  EXPECT_EQ(run_vigil("report '" + dir.string() + "' --bogus").exit_code, 2);
  const auto out = temp_root() / "no-such-folder" / "page.html";
  auto r = run_vigil("report '" + dir.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(out.string() + ": cannot write"), std::string::npos) << r.output;
  // DIR/report is a file: the default page cannot go there.
  std::ofstream(dir / "report") << "in the way\n";
  r = run_vigil("report '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "report").string() + ": cannot create the report folder"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "report"), "in the way\n");
}

TEST(CliReport, SameFolderSameBytesAndEveryStringEscaped) {
  VIGIL_REQUIRE_EXE();
  const std::string hostile = "<script>alert(1)</script>&\"'";
  const auto dir = sweep_folder("escaped", "m" + hostile, "RDS" + hostile);
  std::ofstream(dir / "manifest.json") << json{{"command", "vigil sweep <x> & \"y\""}, {"host", "h<o>st"}, {"start_time", "2026-01-02T03:04:05Z"},
                                               {"jobs_in_shard", 3}}.dump();
  std::ofstream(dir / "config.json") << json{{"description", "a <b>bold</b> config"}}.dump();
  auto r = run_vigil("report '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string first = read_text(dir / "report" / "index.html");
  r = run_vigil("report '" + dir.string() + "' --out '" + (dir / "again.html").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(first, read_text(dir / "again.html"));  // no clock in the page

  const std::string escaped = "&lt;script&gt;alert(1)&lt;/script&gt;&amp;&quot;&#39;";
  EXPECT_EQ(first.find(hostile), std::string::npos);
  EXPECT_EQ(first.find("alert(1)</script>"), std::string::npos);
  EXPECT_NE(first.find("m" + escaped), std::string::npos);
  EXPECT_NE(first.find("RDS" + escaped), std::string::npos);
  EXPECT_NE(first.find("data-map=\"m" + escaped + "\""), std::string::npos);
  EXPECT_NE(first.find("vigil sweep &lt;x&gt; &amp; &quot;y&quot;"), std::string::npos);
  EXPECT_NE(first.find("a &lt;b&gt;bold&lt;/b&gt; config"), std::string::npos);
  EXPECT_NE(first.find("2026-01-02T03:04:05Z"), std::string::npos);
  EXPECT_NE(first.find("2 records: 2 ok, 0 failed (3 jobs planned, 1 not recorded)"), std::string::npos);
  EXPECT_EQ(count_of(first, "<script"), 1u);  // the page's own, nothing from the records
}

TEST(CliReport, ValuesBeyondThePapersSigmaAreMarked) {
  VIGIL_REQUIRE_EXE();
  const auto dir = sweep_folder("marked");
  const auto r = run_vigil("report '" + dir.string() + "' --paper-dir '" + paper_folder().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = read_text(dir / "report" / "index.html");
  // Table 5 at inf: GR 0.50 against 0.38 ± 0.05 is marked, LR 0.76 against 0.76 ± 0.05 is not.
  EXPECT_NE(page.find("<td class=\"num off\" title=\"|ours - paper| = 0.12 &gt; 0.05 (the paper&#39;s σ_GR of this row)\">0.50</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<td class=\"num within\" title=\"|ours - paper| = 0 &lt;= 0.05 (the paper&#39;s σ_LR of this row)\">0.76</td>"),
            std::string::npos);
  EXPECT_NE(page.find("1 of 2 values of ours beside the paper&#39;s differ"), std::string::npos);
  // Table 6, RDS: GR 0.50 against 0.62 ± 0.15 is within, LR 0.76 against 0.87 ± 0.08 is marked;
  // CPP is 1 against 1.00 ± 0.00 twice, within.
  EXPECT_NE(page.find("<td class=\"num within\" title=\"|ours - paper| = 0.12 &lt;= 0.15 (the paper&#39;s σ_GR of this row)\">0.50</td>"),
            std::string::npos);
  EXPECT_NE(page.find("<td class=\"num off\" title=\"|ours - paper| = 0.11 &gt; 0.08 (the paper&#39;s σ_LR of this row)\">0.76</td>"),
            std::string::npos);
  EXPECT_NE(page.find("1 of 4 values of ours beside the paper&#39;s differ"), std::string::npos);
  EXPECT_EQ(count_of(page, "class=\"num off\""), 2u);
}

}  // namespace
