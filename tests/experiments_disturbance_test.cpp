// ALGORITHMS.md §8 disturbance experiments: properties a wrong perturbation or coverage
// computation fails (zero noise changes nothing, range reduction is monotone, guards pushed out
// of W come back and are counted, the draws have the configured spread, runs are reproducible).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "experiments/disturbance/disturbance.hpp"
#include "geometry/map/map_source.hpp"
#include "planners/registry.hpp"
#include "tests/geometry_fixtures.hpp"

namespace vigil::disturbance {
namespace {

using geometry::RangeModel;

struct Solved {
  geometry::Workspace workspace;
  std::unique_ptr<geometry::VisibilityIndex> index;
  std::vector<Point> guards;
  RangeModel range;
};

// A verified CPP solution on a generated office floor: complete coverage to start from.
const Solved& office(double d) {
  static std::map<double, Solved> cache;
  auto it = cache.find(d);
  if (it != cache.end()) return it->second;
  Solved s;
  s.workspace = geometry::make_workspace(geometry::resolve_map("generated:office:1"), {0.05, 0.0});
  s.index = std::make_unique<geometry::VisibilityIndex>(s.workspace.polygons);
  s.range = {d, 24};
  s.guards = planners::plan_guards("cpp", {s.workspace, *s.index, s.range, nlohmann::json::object(), 1}).placement.guards;
  return cache.emplace(d, std::move(s)).first->second;
}

TEST(DisturbancePosition, ZeroSigmaKeepsFullCoverageAndMovesNothing) {
  const auto& s = office(5);
  for (const auto mode : {PerturbationMode::per_guard, PerturbationMode::per_solution_bias}) {
    const PositionSettings settings{0.0, 0.0, 4, mode, OutsidePolicy::nearest};
    const auto r = position_disturbance(s.workspace, *s.index, s.guards, s.range, settings, 7, 0);
    ASSERT_EQ(r.coverage_pct.size(), 4u);
    for (const double c : r.coverage_pct) EXPECT_NEAR(c, 100.0, 1e-6);
    EXPECT_EQ(r.outside_w, 0);
    EXPECT_EQ(r.moved_into_w, 0);
    EXPECT_DOUBLE_EQ(r.coverage_pct_sd, 0.0);
  }
}

TEST(DisturbancePosition, NoiseLosesCoverageAndSummaryMatchesRepetitions) {
  const auto& s = office(2);
  const PositionSettings settings{0.30, 0.18, 6, PerturbationMode::per_guard, OutsidePolicy::nearest};
  const auto r = position_disturbance(s.workspace, *s.index, s.guards, s.range, settings, 3, 1);
  ASSERT_EQ(r.coverage_pct.size(), 6u);
  double sum = 0, lo = 101;
  for (const double c : r.coverage_pct) {
    EXPECT_GT(c, 50.0);
    EXPECT_LE(c, 100.0 + 1e-9);
    sum += c, lo = std::min(lo, c);
  }
  const double mean = sum / 6;
  double ss = 0;
  for (const double c : r.coverage_pct) ss += (c - mean) * (c - mean);
  EXPECT_LT(mean, 100.0 - 1e-3);  // 30 cm of noise at d = 2 m must leave something unseen
  EXPECT_NEAR(r.coverage_pct_mean, mean, 1e-12);
  EXPECT_NEAR(r.coverage_pct_sd, std::sqrt(ss / 5), 1e-12);  // sample sd, n - 1
  EXPECT_DOUBLE_EQ(r.coverage_pct_min, lo);
}

TEST(DisturbancePosition, SameSeedSameDrawsOtherSetOrSeedDiffers) {
  const auto& s = office(2);
  const PositionSettings settings{0.30, 0.18, 3, PerturbationMode::per_guard, OutsidePolicy::nearest};
  const auto a = position_disturbance(s.workspace, *s.index, s.guards, s.range, settings, 11, 0);
  const auto b = position_disturbance(s.workspace, *s.index, s.guards, s.range, settings, 11, 0);
  const auto c = position_disturbance(s.workspace, *s.index, s.guards, s.range, settings, 11, 1);
  const auto d = position_disturbance(s.workspace, *s.index, s.guards, s.range, settings, 12, 0);
  EXPECT_EQ(a.coverage_pct, b.coverage_pct);
  EXPECT_NE(a.coverage_pct, c.coverage_pct);
  EXPECT_NE(a.coverage_pct, d.coverage_pct);
  // Repetition i depends on (seed, set, i) only, not on what ran before it.
  Rng rng(repetition_seed(11, 0, 2));
  const auto third = perturbed_coverage(s.workspace, *s.index, s.guards, s.range, settings, rng);
  EXPECT_EQ(third.coverage_pct, a.coverage_pct[2]);
}

TEST(DisturbancePosition, PerGuardDrawsHaveTheCombinedSigma) {
  // Two independent isotropic steps: per-axis sd sqrt(sigma_a^2 + sigma_r^2), mean 0.
  const double sa = 0.3, sr = 0.4;
  Rng rng(5);
  const std::vector<Point> guards(40000, Point{1.0, -2.0});
  const auto moved = perturb(guards, sa, sr, PerturbationMode::per_guard, rng);
  double mx = 0, my = 0;
  for (const auto& p : moved) mx += p.x - 1.0, my += p.y + 2.0;
  mx /= moved.size(), my /= moved.size();
  double vx = 0, vy = 0, cxy = 0;
  for (const auto& p : moved) {
    vx += (p.x - 1.0 - mx) * (p.x - 1.0 - mx);
    vy += (p.y + 2.0 - my) * (p.y + 2.0 - my);
    cxy += (p.x - 1.0 - mx) * (p.y + 2.0 - my);
  }
  const double n = moved.size() - 1.0;
  const double sigma = std::hypot(sa, sr);  // 0.5
  EXPECT_NEAR(mx, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(my, 0.0, 4 * sigma / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(vx / n), sigma, 0.01);
  EXPECT_NEAR(std::sqrt(vy / n), sigma, 0.01);
  EXPECT_NEAR(cxy / n, 0.0, 0.01);  // independent axes
}

TEST(DisturbancePosition, PerSolutionBiasSharesTheAccuracyStep) {
  // Within one repetition the guards scatter by sigma_r around a common offset; across
  // repetitions that offset has sd sigma_a.
  const double sa = 0.3, sr = 0.05;
  const std::vector<Point> guards(500, Point{0, 0});
  std::vector<double> offsets;
  double within = 0;
  for (int rep = 0; rep < 2000; ++rep) {
    Rng rng(repetition_seed(1, 0, rep));
    const auto moved = perturb(guards, sa, sr, PerturbationMode::per_solution_bias, rng);
    double m = 0;
    for (const auto& p : moved) m += p.x;
    m /= moved.size();
    offsets.push_back(m);
    if (rep == 0) {
      double ss = 0;
      for (const auto& p : moved) ss += (p.x - m) * (p.x - m);
      within = std::sqrt(ss / (moved.size() - 1));
    }
  }
  double mean = 0, ss = 0;
  for (const double o : offsets) mean += o;
  mean /= offsets.size();
  for (const double o : offsets) ss += (o - mean) * (o - mean);
  EXPECT_NEAR(std::sqrt(ss / (offsets.size() - 1)), sa, 0.02);
  EXPECT_NEAR(within, sr, 0.008);
}

TEST(DisturbanceOutside, NearestPointOfWIsOnTheClosestWall) {
  // A 10 x 10 room with a 2 x 2 pillar in the middle.
  const auto w = test::workspace_of(test::rect(0, 0, 10, 10), {test::rect(4, 4, 6, 6)});
  const geometry::VisibilityIndex index(w.polygons);
  const Point a = nearest_point_in(w, index, {-1.0, 3.0});
  EXPECT_TRUE(index.contains(a));
  EXPECT_NEAR(a.x, 0.0, 1e-9);
  EXPECT_NEAR(a.y, 3.0, 1e-9);
  const Point b = nearest_point_in(w, index, {5.0, 4.2});  // inside the pillar, nearest its bottom
  EXPECT_TRUE(index.contains(b));
  EXPECT_NEAR(b.x, 5.0, 1e-9);
  EXPECT_NEAR(b.y, 4.0, 1e-9);
  const Point c = nearest_point_in(w, index, {12.0, 13.0});  // beyond a corner: the corner
  EXPECT_NEAR(c.x, 10.0, 1e-9);
  EXPECT_NEAR(c.y, 10.0, 1e-9);
  EXPECT_EQ(nearest_point_in(w, index, {2.0, 2.0}), (Point{2.0, 2.0}));  // inside: unchanged
}

TEST(DisturbanceOutside, GuardsPushedOutOfWAreCountedPerPolicy) {
  // Guards on the walls of a room with a pillar: about half of all draws leave W.
  const auto w = test::workspace_of(test::rect(0, 0, 10, 10), {test::rect(4, 4, 6, 6)});
  const geometry::VisibilityIndex index(w.polygons);
  const std::vector<Point> guards = {{0, 5}, {10, 5}, {5, 0}, {5, 10}, {4, 5}, {6, 5}};
  const RangeModel range{std::numeric_limits<double>::infinity(), 24};
  auto run = [&](OutsidePolicy policy) {
    PositionSettings s{0.2, 0.1, 1, PerturbationMode::per_guard, policy};
    Rng rng(42);
    return perturbed_coverage(w, index, guards, range, s, rng);
  };
  const auto nearest = run(OutsidePolicy::nearest);
  EXPECT_GT(nearest.outside_w, 0);
  EXPECT_EQ(nearest.moved_into_w, nearest.outside_w);
  EXPECT_EQ(nearest.dropped, 0);
  EXPECT_NEAR(nearest.coverage_pct, 100.0, 1e-6);  // six wall guards at d = inf still see the room
  const auto none = run(OutsidePolicy::sees_nothing);
  EXPECT_EQ(none.outside_w, nearest.outside_w);  // the same first draws
  EXPECT_EQ(none.dropped, none.outside_w);
  EXPECT_EQ(none.moved_into_w, 0);
  const auto resample = run(OutsidePolicy::resample);
  EXPECT_GE(resample.outside_w, nearest.outside_w);  // every outside draw counts
  EXPECT_EQ(resample.dropped, 0);
  EXPECT_EQ(resample.moved_into_w, 0);  // with p ~ 1/2 per draw, 100 tries always succeed here
}

TEST(DisturbanceOutside, ADroppedOnlyGuardLeavesWUnseen) {
  const auto w = test::workspace_of(test::rect(0, 0, 10, 10));
  const geometry::VisibilityIndex index(w.polygons);
  const std::vector<Point> guards = {{0, 5}};  // on the wall: about half the draws leave W
  const RangeModel range{std::numeric_limits<double>::infinity(), 24};
  const PositionSettings s{0.2, 0.1, 1, PerturbationMode::per_guard, OutsidePolicy::sees_nothing};
  int dropped = 0, kept = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    const auto r = perturbed_coverage(w, index, guards, range, s, rng);
    if (r.dropped == 1) {
      EXPECT_NEAR(r.coverage_pct, 0.0, 1e-9);
      ++dropped;
    } else {
      EXPECT_NEAR(r.coverage_pct, 100.0, 1e-6);  // a convex room: one guard inside sees it all
      ++kept;
    }
  }
  EXPECT_GT(dropped, 0);
  EXPECT_GT(kept, 0);
}

TEST(DisturbanceRange, FullRangeKeepsCoverageAndLessRangeNeverSeesMore) {
  const auto& s = office(2);
  EXPECT_NEAR(range_reduction(s.workspace, *s.index, s.guards, s.range, 1.0).coverage_pct, 100.0, 1e-6);
  double previous = -1;
  for (const double f : {0.5, 0.75, 0.8, 0.9, 0.95, 0.98, 1.0}) {
    const auto r = range_reduction(s.workspace, *s.index, s.guards, s.range, f);
    EXPECT_DOUBLE_EQ(r.range, 2.0 * f);
    EXPECT_GE(r.coverage_pct, previous - 1e-9) << "f = " << f;
    previous = r.coverage_pct;
  }
  const auto half = range_reduction(s.workspace, *s.index, s.guards, s.range, 0.5);
  EXPECT_LT(half.coverage_pct, 95.0);  // half the range over a 2 m CPP cover loses a lot
  EXPECT_THROW(range_reduction(s.workspace, *s.index, s.guards, s.range, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace vigil::disturbance
