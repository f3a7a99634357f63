// `vigil place` end to end: the solution file has the documented keys, is identical for the same
// seed once timing fields are removed, and `vigil coverage` accepts it (with the same workspace).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiments/pipeline/pipeline.hpp"
#include "tests/test_support.hpp"

namespace vigil::test {
namespace {

nlohmann::json read(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

class PlaceCli : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vigil_place_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  nlohmann::json place(const std::string& args, const std::string& file) {
    const auto r = run_vigil("place " + args + " -o " + (dir / file).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return read(dir / file);
  }
};

TEST_F(PlaceCli, SolutionFileIsCompleteAndDeterministic) {
  const auto a = place("generated:office:1 --algorithm rds --range 5 --seed 4 --reduce", "a.json");
  const auto b = place("generated:office:1 --algorithm rds --range 5 --seed 4 --reduce", "b.json");
  const auto c = place("generated:office:1 --algorithm rds --range 5 --seed 5 --reduce", "c.json");
  for (const char* key : {"map", "range", "disk_vertices", "algorithm", "params", "seed", "guards", "coverage", "stats",
                          "timing_s", "version"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(a["range"], 5.0);
  EXPECT_EQ(a["params"]["samples"], 25);
  EXPECT_EQ(a["params"]["reduce"], true);
  EXPECT_EQ(a["coverage"]["uncovered_area"].get<double>() <= 1e-6, true);
  EXPECT_EQ(experiments::without_timings(a).dump(2), experiments::without_timings(b).dump(2));
  EXPECT_NE(a["guards"], c["guards"]);
}

TEST_F(PlaceCli, CoverageCommandAcceptsTheSolution) {
  const auto s = place("generated:maze:2 --algorithm cpp --range inf", "cpp.json");
  EXPECT_EQ(s["range"], "inf");
  const auto r = run_vigil("coverage generated:maze:2 --relevance 0.05 --require-complete --guards " +
                           (dir / "cpp.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(PlaceCli, BadArgumentsAreUsageErrors) {
  EXPECT_EQ(run_vigil("place generated:office:1 --algorithm nope").exit_code, 2);
  EXPECT_EQ(run_vigil("place generated:office:1 --algorithm rds --samples 0").exit_code, 2);
  EXPECT_EQ(run_vigil("place generated:office:1 --algorithm rds --param nonsense=1").exit_code, 2);
}

}  // namespace
}  // namespace vigil::test
