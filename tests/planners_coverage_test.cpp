// Every placement algorithm covers W completely per verify_coverage on generated maps and, when
// shared data exists, on the paper-style maps dense.txt and potholes.txt (d in {inf, 5, 2, 1}) and
// two Iron Harvest maps. This re-runs the same verification plan_guards ran, so it cannot fail
// independently of it; the independent check is tests/planners_oracle_test.cpp (sampling oracle).
#include <gtest/gtest.h>

#include "geometry/map/map_source.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/registry.hpp"
#include "tests/test_support.hpp"

namespace vigil::planners {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_complete(const geometry::Workspace& w, const std::string& algorithm, double d,
                     std::uint64_t seed, bool reduce) {
  const geometry::VisibilityIndex index(w.polygons);
  const geometry::RangeModel range{d, 24};
  PlanResult result;
  ASSERT_NO_THROW(result = plan_guards(algorithm, {w, index, range, {{"reduce", reduce}}, seed}))
      << w.name << " " << algorithm << " d=" << d << " seed=" << seed;
  const auto report = geometry::verify_coverage(w, index, result.placement.guards, range);
  EXPECT_TRUE(report.complete()) << w.name << " " << algorithm << " d=" << d << " uncovered " << report.uncovered_area;
  EXPECT_GT(result.placement.guards.size(), 0u);
  if (reduce) {
    EXPECT_LE(result.placement.guards.size(), result.placement.stats["guards_planned"].get<std::size_t>());
  }
}

geometry::Workspace workspace(const std::string& spec) {
  return geometry::make_workspace(geometry::resolve_map(spec), {0.05, 0});
}

TEST(PlannersCoverage, GeneratedMaps) {
  for (const std::string spec : {"generated:office:1", "generated:hall:2", "generated:maze:3"}) {
    const auto w = workspace(spec);
    for (double d : {kInf, 5.0, 2.0}) {
      expect_complete(w, "cpp", d, 0, false);
      expect_complete(w, "cpp", d, 0, true);
      for (std::uint64_t seed : {1, 2}) expect_complete(w, "rds", d, seed, seed == 2);
    }
  }
}

TEST(PlannersCoverage, SharedMaps) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const std::string name : {"dense.txt", "potholes.txt"}) {
    const auto w = workspace((shared / "maps" / name).string());
    for (double d : {kInf, 5.0, 2.0, 1.0}) {
      expect_complete(w, "cpp", d, 0, d == 5.0);
      expect_complete(w, "rds", d, 1, d == 5.0);
      expect_complete(w, "bp", d, 1, d != 2.0);
    }
  }
}

// Two Iron Harvest maps (hundreds of holes' worth of real game level): at d = 1 these need
// 15,000-60,000 guards, minutes per run, so the suite stops at d = 5 (about 600-1,300 guards).
TEST(PlannersCoverage, IronHarvestMaps) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const std::string name : {"pol01_smoothed.txt", "rus02_smoothed.txt"}) {
    const auto w = workspace((shared / "maps/ironharvest" / name).string());
    for (double d : {kInf, 5.0}) {
      expect_complete(w, "cpp", d, 0, false);
      expect_complete(w, "rds", d, 2, d == 5.0);
      expect_complete(w, "bp", d, 2, true);
    }
  }
}

}  // namespace
}  // namespace vigil::planners
