// experiments/tables: job records -> the paper's tables. Fixture records with known numbers, so
// every expected cell below is computed by hand from the per-instance ratio definition
// (ALGORITHMS.md §7, NOTES.md §3).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "common/input_error.hpp"
#include "experiments/tables/tables.hpp"
#include "test_support.hpp"

namespace {

using namespace vigil::experiments::tables;
using nlohmann::json;
namespace fs = std::filesystem;

json record(const std::string& map, const std::string& range, const std::string& algorithm, int seed, int guards, double length,
            const std::string& planner = "", json params = json::object()) {
  const std::string p = planner.empty() ? (algorithm == "CPP" ? "cpp" : "rds") : planner;
  if (!params.contains("reduce")) params["reduce"] = false;
  return {{"job", map + "/d=" + range + "/" + algorithm + "/seed=" + std::to_string(seed)},
          {"map", map + ".txt"},
          {"map_label", map},
          {"range", range == "inf" ? json("inf") : json(std::stod(range))},
          {"disk_vertices", 24},
          {"algorithm", algorithm},
          {"planner", p},
          {"params", params},
          {"seed", seed},
          {"status", "ok"},
          {"guards", guards},
          {"coverage", {{"covered_fraction", 1.0}, {"uncovered_area", 0.0}}},
          {"tour", {{"length", length}, {"lower_bound", length}, {"exact", true}}},
          {"map_properties", {{"width", 21.0}, {"height", 21.5}, {"holes", 3}, {"vertices", 40}, {"free_area", 300.25}}},
          {"timing_s", {{"plan", 0.01 * seed}, {"tour", 0.02}, {"total", 0.05}}},
          {"solution_file", nullptr}};
}

json failed(const std::string& map, const std::string& range, const std::string& algorithm, int seed, const std::string& error) {
  auto r = record(map, range, algorithm, seed, 0, 0);
  for (const char* key : {"guards", "coverage", "tour"}) r.erase(key);
  r["status"] = "failed";
  r["error"] = error;
  r["error_stage"] = "plan";
  return r;
}

// Two maps x two ranges; CPP once, RDS with three seeds. Per-instance ratios (guards/CPP, length/CPP):
//   alpha d=5   CPP 10 / 100: RDS 5,6,7 / 80,90,75    -> GR .5 .6 .7    LR .80 .90 .75
//   beta  d=5   CPP 20 / 200: RDS 10,12,14 / 150,170,186 -> GR .5 .6 .7 LR .75 .85 .93
//   alpha d=inf CPP 4 / 40:   RDS 2,2,3 / 30,34,38    -> GR .5 .5 .75   LR .75 .85 .95
//   beta  d=inf CPP 8 / 80:   RDS 4,6,8 / 60,64,70    -> GR .5 .75 1    LR .75 .80 .875
std::vector<json> fixture() {
  std::vector<json> lines;
  lines.push_back(record("alpha", "5", "CPP", 1, 10, 100));
  lines.push_back(record("beta", "5", "CPP", 1, 20, 200));
  lines.push_back(record("alpha", "inf", "CPP", 1, 4, 40));
  lines.push_back(record("beta", "inf", "CPP", 1, 8, 80));
  const int g[4][3] = {{5, 6, 7}, {10, 12, 14}, {2, 2, 3}, {4, 6, 8}};
  const double l[4][3] = {{80, 90, 75}, {150, 170, 186}, {30, 34, 38}, {60, 64, 70}};
  const char* maps[4] = {"alpha", "beta", "alpha", "beta"};
  const char* ranges[4] = {"5", "5", "inf", "inf"};
  for (int i = 0; i < 4; ++i)
    for (int s = 0; s < 3; ++s) lines.push_back(record(maps[i], ranges[i], "RDS", s + 1, g[i][s], l[i][s], "rds", {{"samples", 25}}));
  return lines;
}

fs::path temp_root() { return fs::temp_directory_path() / ("vigil_tables_test_" + std::to_string(::getpid())); }

// Removes every fixture folder of this process at exit.
struct TempCleanup : ::testing::Environment {
  void TearDown() override { fs::remove_all(temp_root()); }
};
const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new TempCleanup);

fs::path temp_dir(const std::string& name) {
  const auto dir = temp_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path write_runs(const fs::path& dir, const std::vector<json>& lines) {
  const auto file = dir / "runs.jsonl";
  std::ofstream out(file);
  for (const auto& l : lines) out << l.dump() << "\n";
  return file;
}

const Table& table(const TableSet& set, const std::string& id) {
  for (const auto& t : set.tables)
    if (t.id == id) return t;
  for (const auto& t : set.timing)
    if (t.id == id) return t;
  throw std::runtime_error("no table " + id);
}

// The row whose first cells equal `key`.
std::vector<std::string> row(const Table& t, const std::vector<std::string>& key) {
  for (const auto& r : t.rows)
    if (std::equal(key.begin(), key.end(), r.begin())) return r;
  ADD_FAILURE() << "no row starting with " << key[0] << " in " << t.id;
  return std::vector<std::string>(t.columns.size());
}

std::string cell(const Table& t, const std::vector<std::string>& key, const std::string& column) {
  const auto r = row(t, key);
  const auto it = std::find(t.columns.begin(), t.columns.end(), column);
  if (it == t.columns.end()) throw std::runtime_error("no column " + column + " in " + t.id);
  return r[static_cast<std::size_t>(it - t.columns.begin())];
}

TableSet build(const std::vector<json>& lines, const std::string& name) {
  const auto dir = temp_dir(name);
  return build_tables(load_runs(write_runs(dir, lines)), nullptr);
}

TEST(Tables, Table5MeansAndSampleSdOfPerInstanceRatios) {
  const auto set = build(fixture(), "t5");
  const auto& t5 = table(set, "table5_ratios_by_range");
  // d = 5: GR {.5,.6,.7,.5,.6,.7}: mean .600, SD sqrt(.04/5) = .089; LR mean 4.98/6 = .830, SD .076.
  EXPECT_EQ(row(t5, {"5", "RDS"}), (std::vector<std::string>{"5", "RDS", "6", "0.60", "0.09", "0.83", "0.08"}));
  // d = inf: GR {.5,.5,.75,.5,.75,1}: mean .667, SD .204; LR mean 4.975/6 = .829, SD .078.
  EXPECT_EQ(row(t5, {"inf", "RDS"}), (std::vector<std::string>{"inf", "RDS", "6", "0.67", "0.20", "0.83", "0.08"}));
  EXPECT_EQ(row(t5, {"inf", "CPP"}), (std::vector<std::string>{"inf", "CPP", "2", "1.00", "0.00", "1.00", "0.00"}));
  // Ranges in the paper's order: inf first.
  EXPECT_EQ(t5.rows.front()[0], "inf");
  EXPECT_EQ(t5.rows.back()[0], "5");
}

TEST(Tables, Table6PoolsEveryInstance) {
  const auto set = build(fixture(), "t6");
  const auto& t6 = table(set, "table6_overall");
  // 12 RDS instances: GR mean 7.6/12 = .633, SD .154; LR mean 9.955/12 = .830, SD .074.
  EXPECT_EQ(row(t6, {"RDS"}), (std::vector<std::string>{"RDS", "12", "0.63", "0.15", "0.83", "0.07"}));
  EXPECT_EQ(row(t6, {"CPP"}), (std::vector<std::string>{"CPP", "4", "1.00", "0.00", "1.00", "0.00"}));
  EXPECT_EQ(t6.rows.front()[0], "CPP");  // the paper's order: CPP, RDS, BP, ...
}

TEST(Tables, CppGrIsExactlyOne) {
  const auto records = load_runs(write_runs(temp_dir("cpp1"), fixture()));
  const auto ratios = compute_ratios(records);
  int cpp = 0;
  for (const auto& s : ratios.samples)
    if (s.record->algorithm == "CPP") {
      ++cpp;
      EXPECT_EQ(s.gr, 1.0);
      EXPECT_EQ(s.lr, 1.0);
    }
  EXPECT_EQ(cpp, 4);
}

TEST(Tables, LowestCppSeedIsTheReference) {
  auto lines = fixture();
  // A second CPP record with other numbers: "seed=10" sorts before "seed=9" by job id, but 9 is
  // the lower seed, so RDS at alpha d=5 still divides by 10 guards, not by 20.
  lines[0] = record("alpha", "5", "CPP", 9, 10, 100);
  lines.push_back(record("alpha", "5", "CPP", 10, 20, 50));
  const auto records = load_runs(write_runs(temp_dir("seeds"), lines));
  const auto ratios = compute_ratios(records);
  const auto* ref = ratios.references.at({"alpha", 5.0, 24});
  EXPECT_EQ(ref->seed, 9u);
  const auto set = build_tables(records, nullptr);
  EXPECT_EQ(cell(table(set, "table5_ratios_by_range"), {"5", "RDS"}, "GR"), "0.60");
  bool noted = false;
  for (const auto& n : table(set, "table5_ratios_by_range").notes) noted |= n.find("lowest seed") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Tables, SeveralCppLabelsAreNamedInTheNotes) {
  auto lines = fixture();
  // A second label that also qualifies (planner cpp, reduce off) and a CPP-opt that does not.
  lines.push_back(record("alpha", "5", "CPP-alt", 2, 11, 100, "cpp"));
  lines.push_back(record("alpha", "5", "CPP-opt", 1, 7, 90, "cpp", {{"reduce", true}}));
  const auto set = build(lines, "labels");
  const auto& t5 = table(set, "table5_ratios_by_range");
  // CPP (seed 1) stays the reference on alpha d=5: CPP-alt is 11/10, CPP-opt 7/10.
  EXPECT_EQ(cell(t5, {"5", "CPP-alt"}, "GR"), "1.10");
  EXPECT_EQ(cell(t5, {"5", "CPP-opt"}, "GR"), "0.70");
  EXPECT_EQ(cell(t5, {"5", "CPP"}, "GR"), "1.00");
  auto mentions = [](const Table& t, const std::string& what) {
    return std::any_of(t.notes.begin(), t.notes.end(), [&](const std::string& n) { return n.find(what) != std::string::npos; });
  };
  EXPECT_FALSE(mentions(t5, "More than one label"));  // CPP was the reference everywhere
  // On a map without "CPP", CPP-alt becomes the reference, and the notes say so.
  lines.push_back(record("gamma", "5", "CPP-alt", 1, 10, 100, "cpp"));
  lines.push_back(record("gamma", "5", "RDS", 1, 5, 50, "rds", {{"samples", 25}}));
  const auto mixed = build(lines, "labels_mixed");
  EXPECT_TRUE(mentions(table(mixed, "table5_ratios_by_range"), "More than one label qualifies as the CPP reference (CPP, CPP-alt)"));
}

// Every CPP count depends on the primal convex partition, so the notes name the reference's.
TEST(Tables, TheCppReferencePartitionIsNamed) {
  auto mentions = [](const std::vector<std::string>& notes, const std::string& what) {
    return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.find(what) != std::string::npos; });
  };
  auto lines = fixture();
  for (auto& l : lines)
    if (l["planner"] == "cpp") l["params"]["partition"] = "trapezoids";
  const auto set = build(lines, "partition");
  EXPECT_TRUE(mentions(table(set, "table5_ratios_by_range").notes, "The CPP reference used partition=trapezoids."));
  EXPECT_TRUE(mentions(table(set, "table6_overall").notes, "partition=trapezoids"));
  EXPECT_TRUE(mentions(set.comparison_notes, "that reference used partition=trapezoids"));
  // One map on another partition: the notes say the references are mixed.
  for (auto& l : lines)
    if (l["planner"] == "cpp" && l["map_label"] == "beta") l["params"]["partition"] = "hertel_mehlhorn";
  const auto mixed = build(lines, "partition_mixed");
  EXPECT_TRUE(mentions(table(mixed, "table5_ratios_by_range").notes, "mixes partitions (hertel_mehlhorn, trapezoids)"));
  // Records from before the parameter existed.
  for (auto& l : lines) l["params"].erase("partition");
  EXPECT_TRUE(mentions(table(build(lines, "partition_old"), "table5_ratios_by_range").notes, "partition=not recorded"));
}

TEST(Tables, ShuffledLinesGiveIdenticalTables) {
  auto lines = fixture();
  lines.push_back(failed("alpha", "5", "RDS", 4, "rds: stuck"));
  const auto a = build(lines, "shuffle_a");
  std::mt19937 rng(7);
  std::shuffle(lines.begin(), lines.end(), rng);
  const auto b = build(lines, "shuffle_b");
  ASSERT_EQ(a.tables.size(), b.tables.size());
  for (std::size_t i = 0; i < a.tables.size(); ++i) {
    EXPECT_EQ(to_markdown(a.tables[i]), to_markdown(b.tables[i])) << a.tables[i].id;
    EXPECT_EQ(to_csv(a.tables[i]), to_csv(b.tables[i])) << a.tables[i].id;
  }
}

TEST(Tables, FailedRecordIsListedAndNotAveraged) {
  auto lines = fixture();
  lines.push_back(failed("alpha", "5", "RDS", 4, "rds: border sampling stuck"));
  const auto set = build(lines, "failed");
  const auto& failures = table(set, "failures");
  ASSERT_EQ(failures.rows.size(), 1u);
  EXPECT_EQ(failures.rows[0][0], "alpha/d=5/RDS/seed=4");
  EXPECT_EQ(failures.rows[0][5], "rds: border sampling stuck");
  EXPECT_EQ(failures.rows[0][6], "plan");
  EXPECT_NE(failures.notes[0].find("1 of 17"), std::string::npos);
  // Still 6 instances and the same mean: the failure (0 guards) did not enter.
  EXPECT_EQ(row(table(set, "table5_ratios_by_range"), {"5", "RDS"}),
            (std::vector<std::string>{"5", "RDS", "6", "0.60", "0.09", "0.83", "0.08"}));
  EXPECT_EQ(cell(table(set, "table9_11_alpha"), {"5"}, "RDS guards"), "6.0");
}

TEST(Tables, MissingCppReferenceIsReportedNotDividedByZero) {
  auto lines = fixture();
  lines.push_back(record("gamma", "5", "RDS", 1, 9, 90, "rds", {{"samples", 25}}));
  lines.push_back(record("gamma", "5", "RDS", 2, 11, 95, "rds", {{"samples", 25}}));
  // A failed CPP is no reference either.
  lines.push_back(failed("gamma", "5", "CPP", 1, "cpp: failed"));
  const auto set = build(lines, "missing");
  const auto& missing = table(set, "missing_references");
  ASSERT_EQ(missing.rows.size(), 1u);
  EXPECT_EQ(missing.rows[0], (std::vector<std::string>{"gamma", "5", "24", "2", "RDS"}));
  EXPECT_EQ(cell(table(set, "table5_ratios_by_range"), {"5", "RDS"}, "n"), "6");
  for (const auto& t : set.tables)
    for (const auto& r : t.rows)
      for (const auto& c : r) EXPECT_EQ(c.find("nan"), std::string::npos) << t.id;
  // gamma's raw values still appear in its per-map table.
  EXPECT_EQ(cell(table(set, "table9_11_gamma"), {"5"}, "RDS guards"), "10.0");
}

TEST(Tables, PerMapGuardsAndLengthsByRange) {
  const auto set = build(fixture(), "permap");
  const auto& t = table(set, "table9_11_alpha");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"d [m]", "CPP guards", "RDS guards", "CPP length [m]", "RDS length [m]"}));
  // alpha d=5: RDS guards (5+6+7)/3 = 6.0, lengths (80+90+75)/3 = 81.7.
  EXPECT_EQ(row(t, {"5"}), (std::vector<std::string>{"5", "10.0", "6.0", "100.0", "81.7"}));
  EXPECT_EQ(row(t, {"inf"}), (std::vector<std::string>{"inf", "4.0", "2.3", "40.0", "34.0"}));
}

TEST(Tables, RdsSampleSweepAgainstMeanOfM1) {
  std::vector<json> lines;
  // m = 1 reference on one instance: guards 10, 12 (mean 11), lengths 100, 120 (mean 110).
  lines.push_back(record("alpha", "5", "RDS m=1", 1, 10, 100, "rds", {{"samples", 1}}));
  lines.push_back(record("alpha", "5", "RDS m=1", 2, 12, 120, "rds", {{"samples", 1}}));
  // m = 25: guards 8, 9 -> GR 8/11, 9/11 = .727, .818 (mean .773, SD .064); lengths 99, 88 -> LR .9, .8 (SD .071).
  lines.push_back(record("alpha", "5", "RDS m=25", 1, 8, 99, "rds", {{"samples", 25}}));
  lines.push_back(record("alpha", "5", "RDS m=25", 2, 9, 88, "rds", {{"samples", 25}}));
  // RDS-opt is not part of Table 3.
  lines.push_back(record("alpha", "5", "RDS-opt", 1, 3, 50, "rds", {{"samples", 25}, {"reduce", true}}));
  const auto set = build(lines, "t3");
  const auto& t3 = table(set, "table3_rds_samples");
  ASSERT_EQ(t3.rows.size(), 2u);
  EXPECT_EQ(t3.rows[0], (std::vector<std::string>{"RDS m=1", "1", "2", "1.00", "0.13", "1.00", "0.13"}));
  EXPECT_EQ(t3.rows[1], (std::vector<std::string>{"RDS m=25", "25", "2", "0.77", "0.06", "0.85", "0.07"}));
}

TEST(Tables, DisturbanceTables) {
  auto lines = fixture();
  // Two RDS solutions at alpha d=5 with position and range-reduction results.
  lines[4]["disturbance"] = {{"position", {{{"sigma_a", 0.14}, {"sigma_r", 0.08}, {"mode", "per_guard"}, {"repetitions", 20},
                                            {"coverage_pct_mean", 99.0}, {"coverage_pct_sd", 0.2}, {"moved_into_w", 3}}}},
                             {"range", {{{"fraction", 0.9}, {"range", 4.5}, {"coverage_pct", 97.0}}}}};
  lines[5]["disturbance"] = {{"position", {{{"sigma_a", 0.14}, {"sigma_r", 0.08}, {"mode", "per_guard"}, {"repetitions", 20},
                                            {"coverage_pct_mean", 98.0}, {"coverage_pct_sd", 0.4}, {"moved_into_w", 1}}}},
                             {"range", {{{"fraction", 0.9}, {"range", 4.5}, {"coverage_pct", 96.0}}}}};
  // A third solution with the other accuracy-draw mode is another experiment: its own row.
  lines[6]["disturbance"] = {{"position", {{{"sigma_a", 0.14}, {"sigma_r", 0.08}, {"mode", "per_solution"}, {"repetitions", 20},
                                            {"coverage_pct_mean", 90.0}, {"coverage_pct_sd", 1.0}, {"moved_into_w", 0}}}}};
  const auto set = build(lines, "dist");
  const auto& t7 = table(set, "table7_position_disturbance");
  ASSERT_EQ(t7.rows.size(), 2u);
  EXPECT_EQ(t7.rows[1][2], "per_solution");
  EXPECT_EQ(cell(t7, {"14.0", "8.0", "per_solution"}, "coverage [%]"), "90.00");
  // mean(99, 98) = 98.50, SD .71; within-solution SDs .2, .4 -> .30; moved 3 + 1; GR (5/10 + 6/10) / 2.
  EXPECT_EQ(t7.rows[0], (std::vector<std::string>{"14.0", "8.0", "per_guard", "nearest", "RDS", "5", "-", "2", "20", "98.50", "0.71", "0.30", "4", "0", "0.55", "0.85"}));
  const auto& t8 = table(set, "table8_range_disturbance");
  ASSERT_EQ(t8.rows.size(), 1u);
  EXPECT_EQ(t8.rows[0], (std::vector<std::string>{"RDS", "5", "d90%", "4.5", "2", "96.50", "0.71"}));
}

// comparison.md is built from the typed rows, not from Table 7's cells by position (issue 10 §2):
// Table 7 gained its "planned d'" column in front of "coverage [%]", and the comparison still
// shows each coverage (the positional code read row[8], now the repetitions).
TEST(Tables, ComparisonTable7ReadsTypedRowsNotColumnPositions) {
  auto lines = fixture();
  const auto position = [](double coverage, double sd) {
    return json{{"position", {{{"sigma_a", 0.14}, {"sigma_r", 0.08}, {"mode", "per_guard"}, {"repetitions", 20},
                               {"coverage_pct_mean", coverage}, {"coverage_pct_sd", sd}, {"moved_into_w", 0}}}}};
  };
  auto bp = record("alpha", "5", "BP", 1, 7, 70, "bp");
  bp["disturbance"] = position(99.25, 0.1);
  auto robust = record("alpha", "5", "BP-robust", 1, 9, 80, "bp", {{"robust_sigma", 0.16125}});
  robust["coverage"]["range"] = 4.5;
  robust["disturbance"] = position(99.995, 0.01);
  lines.push_back(bp);
  lines.push_back(robust);
  const auto set = build(lines, "t7_columns");
  const auto& t7 = table(set, "table7_position_disturbance");
  EXPECT_EQ(cell(t7, {"14.0", "8.0", "per_guard", "nearest", "BP-robust"}, "planned d' [m]"), "4.500");
  EXPECT_EQ(cell(t7, {"14.0", "8.0", "per_guard", "nearest", "BP"}, "planned d' [m]"), "-");
  const Table* c7 = nullptr;
  for (const auto& t : set.comparison)
    if (t.id == "comparison_table7") c7 = &t;
  ASSERT_NE(c7, nullptr);
  ASSERT_EQ(c7->rows.size(), 1u);  // BP only: BP-robust is not one of the paper's labels
  EXPECT_EQ(cell(*c7, {"14.0", "8.0", "per_guard", "nearest", "BP"}, "coverage [%] (ours)"), "99.25");
  EXPECT_EQ(cell(*c7, {"14.0", "8.0", "per_guard", "nearest", "BP"}, "solutions"), "1");
}

// comparison.md's section on issue 12's targets, on hand-made records with known answers.
TEST(Tables, Issue12TargetsMetAndNotMet) {
  std::vector<json> lines;
  const auto add = [&](const std::string& map, const std::string& label, int seed, int guards, double length, double plan_s,
                       const std::string& planner, json params = json::object()) {
    auto r = record(map, "5", label, seed, guards, length, planner, params);
    r["timing_s"]["plan"] = plan_s;
    lines.push_back(r);
    return lines.size() - 1;
  };
  // m1: RDS 10, 12 guards; BP 11, 13 guards (mean 12), tours 100 and 110 m (105), 1 s each.
  add("m1", "RDS", 1, 10, 100, 0.5, "rds");
  add("m1", "RDS", 2, 12, 100, 0.5, "rds");
  add("m1", "BP", 1, 11, 100, 1.0, "bp");
  add("m1", "BP", 2, 13, 110, 1.0, "bp");
  // greedy 9 guards at 2 s (2x BP): met; tour 90 m (-14.3 %): met.
  add("m1", "GREEDY", 1, 9, 95, 2.0, "greedy");
  add("m1", "TOUR", 1, 9, 90, 4.0, "tour");
  // m2: the same references; greedy 9 guards but at 4 s (4x): not met; tour 102 m (-2.9 %): not met.
  add("m2", "RDS", 1, 10, 100, 0.5, "rds");
  add("m2", "BP", 1, 11, 105, 1.0, "bp");
  add("m2", "GREEDY", 1, 9, 95, 4.0, "greedy");
  add("m2", "TOUR", 1, 9, 102, 4.0, "tour");
  // Robust BP: 99.995 % on m1 (met), 99.985 % on m2 (not met); 15 and 14 guards against BP's.
  const auto disturbed = [&](std::size_t i, double coverage) {
    lines[i]["disturbance"] = {{"position", {{{"sigma_a", 0.14}, {"sigma_r", 0.08}, {"mode", "per_guard"}, {"outside", "nearest"},
                                              {"repetitions", 20}, {"coverage_pct_mean", coverage}, {"coverage_pct_sd", 0.0}}}}};
  };
  disturbed(add("m1", "BP-robust", 1, 15, 126, 1.5, "bp", {{"robust_sigma", 0.16125}}), 99.995);
  disturbed(add("m2", "BP-robust", 1, 14, 105, 1.5, "bp", {{"robust_sigma", 0.16125}}), 99.985);
  // Robust to occlusion as well (robust_views): it costs against plain BP too, not against BP-robust.
  disturbed(add("m1", "BP-views", 1, 18, 130, 3.0, "bp",
                {{"robust_sigma", 0.16125}, {"robust_views", 8}, {"robust_k_views", 3.0}, {"robust_views_range", "nominal"}}),
            99.999);
  disturbed(2, 99.9), disturbed(3, 99.8), disturbed(7, 99.7);
  const auto set = build(lines, "issue12");
  const Table* t = nullptr;
  for (const auto& c : set.comparison)
    if (c.id == "comparison_issue12") t = &c;
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(cell(*t, {"§2 greedy", "GREEDY", "m1"}, "met"), "met");
  EXPECT_EQ(cell(*t, {"§2 greedy", "GREEDY", "m1"}, "ours"), "9.0 guards, 2.0× BP's time");
  EXPECT_EQ(cell(*t, {"§2 greedy", "GREEDY", "m1"}, "against"), "RDS 11.0, BP 12.0 guards");
  EXPECT_EQ(cell(*t, {"§2 greedy", "GREEDY", "m2"}, "met"), "not met");
  EXPECT_EQ(cell(*t, {"§3 tour-aware", "TOUR", "m1"}, "ours"), "90.0 m (-14.3 %)");
  EXPECT_EQ(cell(*t, {"§3 tour-aware", "TOUR", "m1"}, "met"), "met");
  EXPECT_EQ(cell(*t, {"§3 tour-aware", "TOUR", "m2"}, "met"), "not met");
  EXPECT_EQ(cell(*t, {"§4 robust", "BP-robust", "m1"}, "ours"), "99.995 %");
  EXPECT_EQ(cell(*t, {"§4 robust", "BP-robust", "m1"}, "met"), "met");
  // Cost against BP (the same planner and parameters without robust_sigma): 15 / 12 guards, 126 / 105 m.
  EXPECT_EQ(cell(*t, {"§4 robust", "BP-robust", "m1"}, "against"), "BP 12.0 guards, 99.850 %; cost 25.0 % guards, 20.0 % length");
  EXPECT_EQ(cell(*t, {"§4 robust", "BP-robust", "m2"}, "met"), "not met");
  EXPECT_EQ(cell(*t, {"§4 robust", "BP-views", "m1"}, "against"), "BP 12.0 guards, 99.850 %; cost 50.0 % guards, 23.8 % length");
  EXPECT_EQ(cell(*t, {"§4 robust", "BP-views", "m1"}, "met"), "met");
  std::vector<std::string> notes(t->notes.begin(), t->notes.end());
  EXPECT_NE(std::find(notes.begin(), notes.end(), "§2 greedy: met on 1 of 2 (map, d) cells."), notes.end());
  EXPECT_NE(std::find(notes.begin(), notes.end(), "§4 robust: met on 2 of 3 (map, d) cells."), notes.end());
  // Without greedy, tour or robust records there is no such section.
  for (const auto& c : build(fixture(), "issue12_none").comparison) EXPECT_NE(c.id, "comparison_issue12");
}

TEST(Tables, TimingsOnlyInTheTimingTable) {
  auto lines = fixture();
  const auto a = build(lines, "timing_a");
  for (auto& l : lines) l["timing_s"]["plan"] = 123.456;
  const auto b = build(lines, "timing_b");
  for (std::size_t i = 0; i < a.tables.size(); ++i) EXPECT_EQ(to_csv(a.tables[i]), to_csv(b.tables[i])) << a.tables[i].id;
  EXPECT_NE(to_csv(a.timing[0]), to_csv(b.timing[0]));
  EXPECT_EQ(cell(b.timing[0], {"alpha/d=5/CPP/seed=1"}, "plan [s]"), "123.456");
}

void expect_load_error(const std::string& content, const std::string& expected_line, const std::string& expected_problem) {
  const auto dir = temp_dir("bad");
  const auto file = dir / "runs.jsonl";
  std::ofstream(file) << content;
  try {
    load_runs(file);
    ADD_FAILURE() << "no error for " << content;
  } catch (const vigil::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":" + expected_line + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(expected_problem), std::string::npos) << e.what();
  }
}

TEST(Tables, BadRunsFileNamesFileAndLine) {
  const auto lines = fixture();
  const std::string one = lines[0].dump() + "\n", two = lines[1].dump() + "\n";
  const std::string torn = lines[2].dump().substr(0, 40);  // no newline: a killed writer
  expect_load_error(one + two + torn, "3", "torn last line");
  expect_load_error(one + "{\"job\": oops}\n" + two, "2", "invalid JSON");
  auto no_guards = lines[1];
  no_guards.erase("guards");
  expect_load_error(one + no_guards.dump() + "\n", "2", "field \"guards\": missing");
  auto bad_range = lines[1];
  bad_range["range"] = -3;
  expect_load_error(one + bad_range.dump() + "\n", "2", "field \"range\"");
  expect_load_error(one + one, "2", "duplicate job id");
  expect_load_error(one + "[1, 2]\n", "2", "expected a JSON object");
  try {
    load_runs(temp_dir("none") / "runs.jsonl");
    ADD_FAILURE();
  } catch (const vigil::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(Tables, ComparisonPutsPaperBesideOurs) {
  const auto dir = temp_dir("paper");
  std::ofstream(dir / "table5_rds_bp_by_range.csv")
      << "d,rds_gr,rds_lr,rds_sigma_gr,rds_sigma_lr,bp_gr,bp_lr,bp_sigma_gr,bp_sigma_lr\n"
         "inf,0.38,0.76,0.05,0.05,0.38,0.77,0.05,0.05\n5.0,0.61,0.89,0.13,0.11,0.54,0.75,0.12,0.14\n";
  std::ofstream(dir / "table6_overall.csv") << "method,gr,lr,sigma_lr,sigma_gr\nCPP,1.00,1.00,0.00,0.00\nRDS,0.62,0.87,0.08,0.15\n";
  const auto paper = load_paper_tables(dir);
  const auto records = load_runs(write_runs(temp_dir("paper_runs"), fixture()));
  const auto set = build_tables(records, &paper);
  const Table* t5 = nullptr;
  const Table* t6 = nullptr;
  for (const auto& t : set.comparison) {
    if (t.id == "comparison_table5") t5 = &t;
    if (t.id == "comparison_table6") t6 = &t;
  }
  ASSERT_TRUE(t5 && t6);
  EXPECT_EQ(cell(*t5, {"5", "RDS"}, "GR (paper)"), "0.61");
  EXPECT_EQ(cell(*t5, {"5", "RDS"}, "GR (ours)"), "0.60");
  EXPECT_EQ(cell(*t5, {"5", "RDS"}, "σ_LR (paper)"), "0.11");
  // Table 6 prints σ_LR before σ_GR; the comparison reads each by name.
  EXPECT_EQ(cell(*t6, {"RDS"}, "σ_GR (paper)"), "0.15");
  EXPECT_EQ(cell(*t6, {"RDS"}, "σ_GR (ours)"), "0.15");
  EXPECT_EQ(cell(*t6, {"CPP"}, "GR (ours)"), "1.00");

  // Without the paper: our columns only, and a note that says why.
  const auto bare = build_tables(records, nullptr, "VIGIL_SHARED_DIR is unset");
  for (const auto& t : bare.comparison)
    for (const auto& c : t.columns) EXPECT_EQ(c.find("(paper)"), std::string::npos) << t.id;
  EXPECT_NE(bare.comparison_notes[0].find("VIGIL_SHARED_DIR is unset"), std::string::npos);
}

// The typed paper-vs-ours pairs behind the report's highlighting, checked against the fixture's
// hand-computed means (see fixture()) and the paper rows written here.
TEST(Tables, PaperDeltasMarkDifferencesBeyondTheRowsSpread) {
  const auto dir = temp_dir("paper_deltas");
  std::ofstream(dir / "table5_rds_bp_by_range.csv")
      << "d,rds_gr,rds_lr,rds_sigma_gr,rds_sigma_lr,bp_gr,bp_lr,bp_sigma_gr,bp_sigma_lr\n"
         "inf,0.38,0.76,0.05,0.05,0.38,0.77,0.05,0.05\n5.0,0.61,0.89,0.13,0.11,0.54,0.75,0.12,0.14\n";
  std::ofstream(dir / "table6_overall.csv") << "method,gr,lr,sigma_lr,sigma_gr\nCPP,1.00,1.00,0.00,0.00\nRDS,0.62,0.87,0.08,0.15\n";
  const auto paper = load_paper_tables(dir);
  const auto set = build_tables(load_runs(write_runs(temp_dir("paper_deltas_runs"), fixture())), &paper);
  auto find = [&](const std::string& id) -> const Table& {
    for (const auto& t : set.comparison)
      if (t.id == id) return t;
    throw std::runtime_error("no comparison table " + id);
  };
  auto delta = [](const Table& t, const std::vector<std::string>& key, const std::string& ours_column) -> PaperDelta {
    const auto col = static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), ours_column) - t.columns.begin());
    for (const auto& d : t.paper_deltas)
      if (d.ours_column == col && std::equal(key.begin(), key.end(), t.rows[d.row].begin())) {
        EXPECT_EQ(t.columns[d.paper_column], ours_column.substr(0, ours_column.find(" (")) + " (paper)");
        return d;
      }
    ADD_FAILURE() << "no delta for " << key[0] << " " << ours_column << " in " << t.id;
    return {};
  };
  const Table& t5 = find("comparison_table5");
  EXPECT_EQ(t5.paper_deltas.size(), 4u);  // RDS at inf and 5 m, GR and LR each (no BP in the fixture)
  // d = inf: GR (.5 .5 .75 .5 .75 1) -> 2/3 against 0.38 ± 0.05; LR 4.975 / 6 against 0.76 ± 0.05.
  auto d = delta(t5, {"inf", "RDS"}, "GR (ours)");
  EXPECT_NEAR(d.ours, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.paper, 0.38);
  EXPECT_DOUBLE_EQ(d.tolerance, 0.05);
  EXPECT_NE(d.tolerance_basis.find("paper's σ_GR"), std::string::npos) << d.tolerance_basis;
  EXPECT_TRUE(d.differs());
  d = delta(t5, {"inf", "RDS"}, "LR (ours)");
  EXPECT_NEAR(d.ours, 4.975 / 6, 1e-12);
  EXPECT_TRUE(d.differs());
  // d = 5: GR 0.6 against 0.61 ± 0.13, LR 4.98 / 6 = 0.83 against 0.89 ± 0.11: both within.
  d = delta(t5, {"5", "RDS"}, "GR (ours)");
  EXPECT_NEAR(d.ours, 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(d.tolerance, 0.13);
  EXPECT_FALSE(d.differs());
  d = delta(t5, {"5", "RDS"}, "LR (ours)");
  EXPECT_NEAR(d.ours, 0.83, 1e-12);
  EXPECT_FALSE(d.differs());
  // Table 6 pools all 12: GR 7.6 / 12 against 0.62 ± 0.15 (σ_GR is the paper's last column), LR
  // 9.955 / 12 against 0.87 ± 0.08; CPP is exactly 1 against 1.00 ± 0.00, not a difference.
  const Table& t6 = find("comparison_table6");
  EXPECT_EQ(t6.paper_deltas.size(), 4u);
  d = delta(t6, {"RDS"}, "GR (ours)");
  EXPECT_NEAR(d.ours, 7.6 / 12, 1e-12);
  EXPECT_DOUBLE_EQ(d.tolerance, 0.15);
  EXPECT_FALSE(d.differs());
  d = delta(t6, {"RDS"}, "LR (ours)");
  EXPECT_NEAR(d.ours, 9.955 / 12, 1e-12);
  EXPECT_DOUBLE_EQ(d.tolerance, 0.08);
  EXPECT_FALSE(d.differs());
  d = delta(t6, {"CPP"}, "GR (ours)");
  EXPECT_EQ(d.ours, 1.0);
  EXPECT_FALSE(d.differs());
  // The delta pairs are not part of the files vigil tables writes.
  EXPECT_EQ(to_csv(t5).find("differs"), std::string::npos);
}

TEST(Tables, SharedPaperTablesLoad) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto dir = paper_tables_dir(shared / "paper");
  ASSERT_TRUE(dir);
  const auto paper = load_paper_tables(*dir);
  EXPECT_EQ(paper.tables.size(), 10u);
  // Appendix B: dense at d = 4 with CPP 285 guards / 270 m (Fig. 11).
  auto lines = fixture();
  lines.push_back(record("dense", "4", "CPP", 1, 290, 268));
  const auto set = build_tables(load_runs(write_runs(temp_dir("appb"), lines)), &paper);
  const auto& appendix = set.comparison.front();
  ASSERT_EQ(appendix.id, "comparison_appendixB");
  EXPECT_EQ(row(appendix, {"dense", "4", "CPP"}),
            (std::vector<std::string>{"dense", "4", "CPP", "1", "285", "290.0", "+5.0", "270", "268.0", "-2.0"}));
}

TEST(Tables, MarkdownAndCsvForms) {
  Table t{"x", "Title", {"a", "b"}, {{"1", "p|q"}, {"2", "say \"hi\", then"}}, {"a note"}, {}};
  EXPECT_EQ(to_markdown(t), "# Title\n\n| a | b |\n|---|---|\n| 1 | p\\|q |\n| 2 | say \"hi\", then |\n\n- a note\n");
  EXPECT_EQ(to_csv(t), "a,b\n1,p|q\n2,\"say \"\"hi\"\", then\"\n");
  EXPECT_EQ(fixed(-0.001, 2), "0.00");
  EXPECT_EQ(range_text(1.5), "1.5");
  EXPECT_EQ(range_text(std::numeric_limits<double>::infinity()), "inf");
  const double ones[] = {1.0, 1.0, 1.0};
  EXPECT_EQ(summarize(ones).sd, 0.0);
  const double single[] = {0.5};
  EXPECT_FALSE(summarize(single).sd);
}

}  // namespace
