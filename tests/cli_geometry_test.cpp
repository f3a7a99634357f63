// The vigil executable end to end: map info / filter / generate, visibility and coverage, and the
// error paths (exit codes and messages) for bad arguments and bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace vigil::test {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path dir = fs::temp_directory_path() / ("vigil_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

nlohmann::json json_of(const CommandResult& r) {
  const auto start = r.output.find('{');
  return nlohmann::json::parse(r.output.substr(start == std::string::npos ? 0 : start));
}

const char* kRoom = "[SCALE]\n1\n[BORDER]\n0 0\n10 0\n10 10\n0 10\n[OBSTACLE]\n4 4\n4 6\n6 6\n6 4\n";

TEST(Cli, MapInfoOnAGeneratedMap) {
  const auto r = run_vigil("map info generated:office:1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = json_of(r);
  EXPECT_GT(j["free_area"].get<double>(), 100.0);
  EXPECT_GT(j["holes"].get<int>(), 0);
}

TEST(Cli, MapInfoOnTheSharedMapsMatchesTheirReadme) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto r = run_vigil("map info dense.txt --maps-dir " + (shared / "maps").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = json_of(r);
  EXPECT_EQ(j["holes"], 32);
  EXPECT_EQ(j["vertices"], 289);
  EXPECT_NEAR(j["free_area"].get<double>(), 298.839, 5e-4);
  EXPECT_NEAR(j["width"].get<double>(), 21.0, 1e-9);
  EXPECT_NEAR(j["height"].get<double>(), 21.5, 1e-9);
  const auto p = json_of(run_vigil("map info " + (shared / "maps/potholes.txt").string() + " --json"));
  EXPECT_EQ(p["holes"], 23);
  EXPECT_EQ(p["vertices"], 154);
  EXPECT_NEAR(p["free_area"].get<double>(), 366.470, 5e-4);
}

TEST(Cli, GenerateFilterRoundTrip) {
  const fs::path dir = temp_dir();
  ASSERT_EQ(run_vigil("map generate hall --seed 3 -o " + (dir / "hall.txt").string()).exit_code, 0);
  const auto a = run_vigil("map info " + (dir / "hall.txt").string() + " --json");
  const auto b = run_vigil("map info generated:hall:3 --json");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(json_of(a)["free_area"], json_of(b)["free_area"]);
  const auto f = run_vigil("map filter " + (dir / "hall.txt").string() + " --relevance 0.05 -o " +
                           (dir / "hall_f.txt").string() + " --json");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_LE(json_of(f)["vertices_after"].get<int>(), json_of(f)["vertices_before"].get<int>());
  EXPECT_EQ(run_vigil("map info " + (dir / "hall_f.txt").string()).exit_code, 0);
}

TEST(Cli, VisibilityAreaAndPolygon) {
  const fs::path dir = temp_dir();
  write(dir / "room.txt", kRoom);
  const auto r = run_vigil("visibility " + (dir / "room.txt").string() + " --at 1 5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(json_of(r)["area"].get<double>(), 76.0, 1e-9);  // pillar shadow, see the unit test
  const auto limited = run_vigil("visibility " + (dir / "room.txt").string() + " --at 2 2 --range 1 --json");
  EXPECT_NEAR(json_of(limited)["area"].get<double>(), 12 * std::sin(M_PI / 12), 1e-9);
  EXPECT_EQ(json_of(limited)["range"], 1.0);
  const auto random = run_vigil("visibility " + (dir / "room.txt").string() + " --random 50 --range 2 --json");
  ASSERT_EQ(random.exit_code, 0) << random.output;
  EXPECT_EQ(json_of(random)["queries"], 50);
}

TEST(Cli, VisibilityRejectsBadArguments) {
  const fs::path dir = temp_dir();
  write(dir / "room.txt", kRoom);
  const std::string map = (dir / "room.txt").string();
  auto outside = run_vigil("visibility " + map + " --at 5 5");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.output.find("lies outside the workspace"), std::string::npos) << outside.output;
  auto negative = run_vigil("visibility " + map + " --at 1 1 --range -2");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.output.find("range must be positive"), std::string::npos) << negative.output;
  auto word = run_vigil("visibility " + map + " --at 1 1 --range far");
  EXPECT_EQ(word.exit_code, 2);
  auto unknown = run_vigil("visibility " + map + " --at 1 1 --bogus");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("bogus"), std::string::npos) << unknown.output;
  auto missing_at = run_vigil("visibility " + map);
  EXPECT_EQ(missing_at.exit_code, 2);
  auto short_at = run_vigil("visibility " + map + " --at 1");
  EXPECT_EQ(short_at.exit_code, 2);
  auto gon = run_vigil("visibility " + map + " --at 1 1 --range 1 --disk-vertices 2");
  EXPECT_EQ(gon.exit_code, 2);
  EXPECT_EQ(run_vigil("visibility --help").exit_code, 0);
  EXPECT_EQ(run_vigil("frobnicate").exit_code, 2);
}

TEST(Cli, MapErrorsNameFileAndLine) {
  const fs::path dir = temp_dir();
  write(dir / "bad.txt", "[SCALE]\n1\n[BORDER]\n0 0\n10 0\nten 10\n0 10\n");
  const auto bad = run_vigil("map info " + (dir / "bad.txt").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find((dir / "bad.txt").string() + ":6:"), std::string::npos) << bad.output;
  const auto missing = run_vigil("map info " + (dir / "nope.txt").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("nope.txt"), std::string::npos) << missing.output;
  EXPECT_EQ(run_vigil("map info generated:castle:1").exit_code, 1);
}

TEST(Cli, CoverageOfAGuardFile) {
  const fs::path dir = temp_dir();
  write(dir / "room.txt", kRoom);
  write(dir / "two.json", R"({"guards": [[1, 5], [9, 5]]})");
  write(dir / "four.json", R"({"guards": [[1, 5], [9, 5], [5, 1], [5, 9]]})");
  const std::string map = (dir / "room.txt").string();
  const auto two = run_vigil("coverage " + map + " --guards " + (dir / "two.json").string() + " --json");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_NEAR(json_of(two)["uncovered_area"].get<double>(), 2.0 / 3.0, 1e-6);
  EXPECT_EQ(json_of(two)["pieces"].size(), 2u);
  EXPECT_EQ(json_of(two)["complete"], false);
  EXPECT_EQ(run_vigil("coverage " + map + " --guards " + (dir / "two.json").string() + " --require-complete").exit_code, 4);
  const auto four = run_vigil("coverage " + map + " --guards " + (dir / "four.json").string() + " --json");
  EXPECT_EQ(json_of(four)["complete"], true);
  EXPECT_NEAR(json_of(four)["covered_fraction"].get<double>(), 1.0, 1e-9);
}

// A solution file is checked for what it claims: its own range, k and workspace, and an
// incomplete one is exit 4 without --require-complete (issue 10 §2). Before, `coverage` checked
// d = inf on the unfiltered map and passed trivially.
TEST(Cli, CoverageOfASolutionUsesItsRangeAndWorkspace) {
  const fs::path dir = temp_dir();
  const auto sol = (dir / "sol.json").string();
  ASSERT_EQ(run_vigil("place generated:office:1 -a rds --range 2 --seed 1 -o " + sol).exit_code, 0);
  const auto full = run_vigil("coverage generated:office:1 --guards " + sol + " --json");
  ASSERT_EQ(full.exit_code, 0) << full.output;
  EXPECT_EQ(json_of(full)["range"], 2.0);
  EXPECT_EQ(json_of(full)["complete"], true);
  nlohmann::json solution = nlohmann::json::parse(std::ifstream(sol));
  const auto guards = solution["guards"];
  ASSERT_GE(guards.size(), 2u);
  std::size_t incomplete = 0;
  for (std::size_t drop = 0; drop < guards.size() && drop < 8; ++drop) {
    auto fewer = solution;
    fewer["guards"].erase(drop);
    const auto path = (dir / ("fewer" + std::to_string(drop) + ".json")).string();
    std::ofstream(path) << fewer.dump();
    const auto r = run_vigil("coverage generated:office:1 --guards " + path);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.output;
    incomplete += r.exit_code == 4;
    // Checked at the solution's d = 2, not the old default d = inf.
    if (r.exit_code == 4) {
      EXPECT_NE(r.output.find("range:            2"), std::string::npos) << r.output;
    }
  }
  EXPECT_GT(incomplete, 0u) << "no single guard of an RDS plan at d = 2 was needed";
}

TEST(Cli, CoverageRejectsBadGuardFiles) {
  const fs::path dir = temp_dir();
  write(dir / "room.txt", kRoom);
  const std::string map = (dir / "room.txt").string();
  write(dir / "syntax.json", "{\"guards\": [[1, 5],\n [9, 5]\n");
  const auto syntax = run_vigil("coverage " + map + " --guards " + (dir / "syntax.json").string());
  EXPECT_EQ(syntax.exit_code, 1);
  EXPECT_NE(syntax.output.find("syntax.json:3:"), std::string::npos) << syntax.output;
  write(dir / "nokey.json", R"({"points": []})");
  EXPECT_NE(run_vigil("coverage " + map + " --guards " + (dir / "nokey.json").string()).output.find("\"guards\""),
            std::string::npos);
  write(dir / "pair.json", R"({"guards": [[1, 5, 3]]})");
  EXPECT_NE(run_vigil("coverage " + map + " --guards " + (dir / "pair.json").string()).output.find("guards[0]"),
            std::string::npos);
  write(dir / "inhole.json", R"({"guards": [[5, 5]]})");
  const auto hole = run_vigil("coverage " + map + " --guards " + (dir / "inhole.json").string());
  EXPECT_EQ(hole.exit_code, 1);
  EXPECT_NE(hole.output.find("outside the workspace"), std::string::npos) << hole.output;
}

}  // namespace
}  // namespace vigil::test
