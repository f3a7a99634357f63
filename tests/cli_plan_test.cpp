// `vigil plan` = place + tour: the tour visits every guard once, its path is a closed polyline
// through the guards whose length is the reported one, `vigil place` then `vigil tour` gives the
// same document (the tour runs in the solution's own filtered workspace), BP flags reach the planner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiments/pipeline/pipeline.hpp"
#include "tests/test_support.hpp"

namespace vigil::test {
namespace {

class PlanCli : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vigil_plan_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  nlohmann::json run(const std::string& args, const std::string& file) {
    const auto r = run_vigil(args + " -o " + (dir / file).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(dir / file);
    return nlohmann::json::parse(in);
  }
};

TEST_F(PlanCli, TourVisitsEachGuardOnceAlongTheReportedLength) {
  const auto s = run("plan generated:office:1 --algorithm rds --range 5 --seed 2", "plan.json");
  const auto& guards = s["guards"];
  const auto& tour = s["tour"];
  ASSERT_GE(guards.size(), 3u);
  std::vector<int> order = tour["order"].get<std::vector<int>>();
  ASSERT_EQ(order.size(), guards.size());
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], static_cast<int>(i));

  const auto& path = tour["path"];
  ASSERT_GE(path.size(), guards.size() + 1);
  EXPECT_EQ(path.front(), path.back());
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    length += std::hypot(path[i][0].get<double>() - path[i - 1][0].get<double>(),
                         path[i][1].get<double>() - path[i - 1][1].get<double>());
  EXPECT_NEAR(length, tour["length"].get<double>(), 1e-9 * length);
  // Every guard is a vertex of the path, in the tour's order.
  std::size_t at = 0;
  for (int g : tour["order"].get<std::vector<int>>()) {
    while (at < path.size() && path[at] != guards[g]) ++at;
    ASSERT_LT(at, path.size()) << "guard " << g << " not on the path in tour order";
  }
  EXPECT_LE(tour["lower_bound"].get<double>(), tour["length"].get<double>() + 1e-9);
  EXPECT_GT(tour["lower_bound"].get<double>(), 0.5 * tour["length"].get<double>());
}

TEST_F(PlanCli, PlaceThenTourEqualsPlan) {
  const auto plan = run("plan generated:maze:2 --algorithm cpp --range 4 --reduce --tsp-seed 3", "plan.json");
  run("place generated:maze:2 --algorithm cpp --range 4 --reduce", "place.json");
  const auto toured = run("tour generated:maze:2 --tsp-seed 3 --solution " + (dir / "place.json").string(), "tour.json");
  EXPECT_EQ(experiments::without_timings(plan).dump(), experiments::without_timings(toured).dump());
  EXPECT_EQ(plan["workspace"]["relevance"], 0.05);  // the paper's filter, also used by the tour
}

TEST_F(PlanCli, TheTspSeedHasOneNameAndTourSaysSo) {
  run("place generated:maze:2 --algorithm cpp --range 4", "place.json");
  const auto r = run_vigil("tour generated:maze:2 --seed 3 --solution " + (dir / "place.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--tsp-seed"), std::string::npos) << r.output;
  const auto help = run_vigil("tour --help");
  EXPECT_NE(help.output.find("--tsp-seed"), std::string::npos) << help.output;
  EXPECT_EQ(help.output.find("--seed "), std::string::npos) << help.output;
}

TEST_F(PlanCli, BoundaryPlacementFlagsAreResolvedIntoParams) {
  const auto s = run("place generated:hall:1 --algorithm bp --range 3 --boundary 0.7 --mu-interior 0.5 --mu-exterior 0.8 "
                     "--no-reduce",
                     "bp.json");
  EXPECT_EQ(s["params"]["boundary"], 0.7);
  EXPECT_EQ(s["params"]["mu_interior"], 0.5);
  EXPECT_EQ(s["params"]["mu_exterior"], 0.8);
  EXPECT_EQ(s["params"]["reduce"], false);
  EXPECT_EQ(s["stats"]["planner"]["boundary"], 0.7);
  EXPECT_LT(s["coverage"]["uncovered_area"].get<double>(), 1e-4);  // slivers below ε_A only
  EXPECT_EQ(run_vigil("place generated:hall:1 --algorithm cpp --boundary 0.7").exit_code, 2);  // not a CPP parameter
  EXPECT_EQ(run_vigil("plan generated:hall:1 --algorithm bp --time-limit -1").exit_code, 2);
}

}  // namespace
}  // namespace vigil::test
