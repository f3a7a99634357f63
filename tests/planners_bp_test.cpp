// BP (Algorithm 3): complete coverage with and without Part IV, Part I guards on δB, the
// convex-room case, determinism, and the BP statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/map/map_source.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/bp/bp.hpp"
#include "planners/registry.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/test_support.hpp"

namespace vigil::planners {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Run {
  PlanResult result;
  bool ok = false;
};

Run run_bp(const geometry::Workspace& w, const geometry::VisibilityIndex& index, double d, std::uint64_t seed,
           Params params = Params::object()) {
  Run run;
  try {
    run.result = plan_guards("bp", {w, index, {d, 24}, params, seed});
    run.ok = true;
  } catch (const std::exception& e) {
    ADD_FAILURE() << w.name << " d=" << d << " seed=" << seed << ": " << e.what();
  }
  return run;
}

void expect_complete(const geometry::Workspace& w, double d, std::uint64_t seed, Params params = Params::object()) {
  const geometry::VisibilityIndex index(w.polygons);
  const auto run = run_bp(w, index, d, seed, params);
  if (!run.ok) return;
  const auto report = geometry::verify_coverage(w, index, run.result.placement.guards, {d, 24});
  EXPECT_TRUE(report.complete()) << w.name << " d=" << d << " seed=" << seed;
  const auto& stats = run.result.placement.stats["planner"];
  EXPECT_EQ(stats["guards_part1"].get<int>() + stats["guards_part2"].get<int>() + stats["guards_part3"].get<int>(),
            run.result.placement.stats["guards_planned"].get<int>());
  EXPECT_LE(run.result.placement.guards.size(), run.result.placement.stats["guards_planned"].get<std::size_t>());
}

TEST(PlannersBp, CoversGeneratedMapsWithAndWithoutReduction) {
  for (const std::string spec : {"generated:office:1", "generated:hall:2", "generated:maze:3"}) {
    const auto w = geometry::make_workspace(geometry::resolve_map(spec), {0.05, 0});
    for (double d : {kInf, 5.0, 2.0})
      for (std::uint64_t seed : {1, 2}) expect_complete(w, d, seed, {{"reduce", seed == 1}});
  }
}

// At d = 1 m the hall's open floor leaves uncovered components above Region::kTilingThreshold
// vertices after Part I: Parts II-III then keep them tiled (components_keeping_tiles) and cover
// the sliver groups after Part III. Oracle: verify_coverage on the final guards.
TEST(PlannersBp, CoversALargeOpenFloorWithTiledComponents) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:hall:2"), {0.05, 0});
  for (std::uint64_t seed : {1, 2}) expect_complete(w, 1.0, seed, {{"reduce", seed == 1}});
}

TEST(PlannersBp, CoversTheSharedMaps) {
  VIGIL_REQUIRE_SHARED(shared);
  // The paper's Appendix B settings (dense d = 4, b = 0.5; potholes d = 2, b = 1) and others.
  const auto dense = geometry::make_workspace(geometry::load_map(shared / "maps/dense.txt"), {0.05, 0});
  const auto potholes = geometry::make_workspace(geometry::load_map(shared / "maps/potholes.txt"), {0.05, 0});
  expect_complete(dense, 4.0, 1, {{"boundary", 0.5}, {"reduce", false}});
  expect_complete(potholes, 2.0, 1, {{"boundary", 1.0}, {"reduce", false}});
  // Part IV's "= ∅" tests forgave up to ε_A per pair and neighbouring leftovers merged into a
  // 1.4e-6 m² piece here; reduce now restores a removed guard for such a piece.
  expect_complete(dense, 4.0, 3, {{"boundary", 0.5}});
  for (double d : {kInf, 5.0, 1.0}) {
    expect_complete(dense, d, 2, {{"reduce", false}});
    expect_complete(potholes, d, 2, {{"reduce", false}});
  }
}

TEST(PlannersBp, ConvexRoomUnlimitedNeedsOneGuard) {
  const auto w = vigil::test::workspace_of(vigil::test::rect(0, 0, 8, 5));
  const geometry::VisibilityIndex index(w.polygons);
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto run = run_bp(w, index, kInf, seed);
    ASSERT_TRUE(run.ok);
    EXPECT_EQ(run.result.placement.guards.size(), 1u);
  }
}

TEST(PlannersBp, PartOneGuardsLieOnTheShrunkBoundary) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:hall:5"));
  const geometry::VisibilityIndex index(w.polygons);
  const double b = 1.5;
  const auto run = run_bp(w, index, 4.0, 7, {{"boundary", b}, {"reduce", false}});
  ASSERT_TRUE(run.ok);
  const int part1 = run.result.placement.stats["planner"]["guards_part1"].get<int>();
  ASSERT_GT(part1, 0);
  // δB = ∂(W ⊖ disk(b)): a Part I guard is within rounding of that boundary, i.e. at distance b
  // (up to the erosion's arc tolerance) from the walls of W.
  std::vector<std::pair<geometry::Point, geometry::Point>> walls;
  for (const auto& polygon : w.polygons) {
    auto add = [&](const geometry::Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) walls.emplace_back(r[i], r[(i + 1) % r.size()]);
    };
    add(polygon.outer);
    for (const auto& h : polygon.holes) add(h);
  }
  for (int i = 0; i < part1; ++i) {
    const geometry::Point g = run.result.placement.guards[i];
    double nearest = kInf;
    for (const auto& [a, c] : walls) {
      const geometry::Point ac = c - a;
      const double t = std::clamp(geometry::dot(g - a, ac) / geometry::dot(ac, ac), 0.0, 1.0);
      nearest = std::min(nearest, geometry::distance(g, a + t * ac));
    }
    EXPECT_NEAR(nearest, b, 2e-4) << "guard " << i;
  }
}

// §6.7: a shifted small-region guard lies on the segment from the nearest guard that sees p to
// p; §6.6: a large-region guard is the midpoint of p and a point at 2d from p.
TEST(PlannersBp, StrategyGuardsLieWhereSections66And67PutThem) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:hall:1"), {0.05, 0});
  const geometry::VisibilityIndex index(w.polygons);
  const double d = 3.0;
  int shifted = 0, large = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto run = run_bp(w, index, d, seed, {{"reduce", false}, {"trace", true}, {"boundary", 0.5}});
    ASSERT_TRUE(run.ok);
    const auto& guards = run.result.placement.guards;
    for (const auto& entry : run.result.placement.stats["planner"]["trace"]) {
      const geometry::Point g{entry["guard"][0].get<double>(), entry["guard"][1].get<double>()};
      const geometry::Point p{entry["p"][0].get<double>(), entry["p"][1].get<double>()};
      const geometry::Point from{entry["from"][0].get<double>(), entry["from"][1].get<double>()};
      EXPECT_NE(std::find(guards.begin(), guards.end(), g), guards.end());
      if (entry["kind"] == "small_shifted") {
        ++shifted;
        EXPECT_NE(std::find(guards.begin(), guards.end(), from), guards.end()) << "g is an earlier guard";
        const geometry::Point u = p - from, v = g - from;
        const double len = geometry::distance(from, p);
        EXPECT_LE(std::abs(u.x * v.y - u.y * v.x) / len, 1e-9) << "off the line (g, p)";
        const double t = geometry::dot(u, v) / (len * len);
        EXPECT_GE(t, -1e-12);
        EXPECT_LT(t, 1.0) << "a shifted guard is strictly before p";
      } else if (entry["kind"] == "large") {
        ++large;
        EXPECT_NEAR(geometry::distance(p, from), 2 * d, 1e-9);
        EXPECT_NEAR(g.x, 0.5 * (p.x + from.x), 1e-12);
        EXPECT_NEAR(g.y, 0.5 * (p.y + from.y), 1e-12);
      }
    }
  }
  EXPECT_GT(shifted, 0) << "the small region strategy never shifted a guard: the test checks nothing";
}

TEST(PlannersBp, DeterministicPerSeed) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:office:2"));
  const geometry::VisibilityIndex index(w.polygons);
  const auto a = run_bp(w, index, 3.0, 11), b = run_bp(w, index, 3.0, 11), c = run_bp(w, index, 3.0, 12);
  ASSERT_TRUE(a.ok && b.ok && c.ok);
  EXPECT_EQ(a.result.placement.guards, b.result.placement.guards);
  EXPECT_NE(a.result.placement.guards, c.result.placement.guards);
}

TEST(PlannersBp, ReductionIsOnByDefaultAndRejectsBadParameters) {
  EXPECT_TRUE(resolve_params("bp", Params::object())["reduce"].get<bool>());
  EXPECT_FALSE(resolve_params("rds", Params::object())["reduce"].get<bool>());
  const auto w = vigil::test::workspace_of(vigil::test::rect(0, 0, 8, 5));
  const geometry::VisibilityIndex index(w.polygons);
  EXPECT_THROW(plan_guards("bp", {w, index, {2.0, 24}, {{"mu_interior", -1.0}}, 1}), ParamError);
  EXPECT_THROW(plan_guards("bp", {w, index, {2.0, 24}, {{"bogus", 3}}, 1}), ParamError);
  EXPECT_THROW(plan_guards("bp", {w, index, {2.0, 24}, {{"samples", 0}}, 1}), ParamError);
  EXPECT_THROW(plan_guards("bp", {w, index, {2.0, 24}, {{"large_region_circle", "arcs"}}, 1}), ParamError);
  EXPECT_THROW(plan_guards("bp", {w, index, {2.0, 24}, {{"small_region_target", "all"}}, 1}), ParamError);
  EXPECT_THROW(plan_guards("bp", {w, index, {2.0, 24}, {{"reduce_uncovered", "other"}}, 1}), ParamError);
}

// The strip {|y'| <= 0.05} rotated by 7.5 degrees (between two vertices of the 24-gon, so the vertex
// test of §6.6 finds nothing) around p = origin: the circle of radius 4 crosses it in two arcs, at
// 7.5 and 187.5 degrees, each of angular width 2 asin(0.05 / 4).
TEST(PlannersBp, LongestArcInsideFindsThinRegionsTheVerticesMiss) {
  const double t = 7.5 * M_PI / 180, c = std::cos(t), s = std::sin(t);
  auto rotated = [&](double x, double y) { return geometry::Point{c * x - s * y, s * x + c * y}; };
  // From x' = -4.5 to x' = 10 along the strip, 0.1 m wide: both crossings are whole arcs.
  const geometry::Ring strip = {rotated(-4.5, -0.05), rotated(10, -0.05), rotated(10, 0.05), rotated(-4.5, 0.05)};
  const auto region = geometry::Region::from_ring(strip);
  const auto angle = longest_arc_inside(region, {0, 0}, 4.0);
  ASSERT_TRUE(angle.has_value());
  // Both arcs have the same width; either middle is right, and it must be the strip's direction.
  const double a = std::fmod(*angle, M_PI);
  EXPECT_NEAR(a, t, 1e-6);
  // End the strip at x' = 3.9999: the circle leaves it there for |y'| < 0.028, so the crossing at
  // 7.5 degrees splits into two short arcs and the whole arc at 187.5 degrees wins.
  const geometry::Ring shorter = {rotated(-4.5, -0.05), rotated(3.9999, -0.05), rotated(3.9999, 0.05), rotated(-4.5, 0.05)};
  const auto b = longest_arc_inside(geometry::Region::from_ring(shorter), {0, 0}, 4.0);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(*b, t + M_PI, 1e-6);
  // Nothing of the region on the circle: no arc.
  const geometry::Ring small = {rotated(-1, -0.05), rotated(1, -0.05), rotated(1, 0.05), rotated(-1, 0.05)};
  EXPECT_FALSE(longest_arc_inside(geometry::Region::from_ring(small), {0, 0}, 4.0).has_value());
  // The circle entirely inside a big square: angle 0.
  const auto whole = longest_arc_inside(geometry::Region::from_ring(vigil::test::rect(-10, -10, 10, 10)), {0, 0}, 4.0);
  ASSERT_TRUE(whole.has_value());
  EXPECT_EQ(*whole, 0.0);
}

// Every reading of §4.3 offered as an option keeps coverage exact, and the defaults reproduce the
// literal reading bit for bit (asking for it explicitly changes nothing).
TEST(PlannersBp, ReadingOptionsStayExactlyCovered) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:office:1"), {0.05, 0});
  for (double d : {5.0, 2.0}) {
    expect_complete(w, d, 1, {{"large_region_circle", "arc"}});
    expect_complete(w, d, 1, {{"small_region_target", "part"}});
    expect_complete(w, d, 1, {{"samples", 5}});
    expect_complete(w, d, 1, {{"reduce_uncovered", "others"}});
  }
  const geometry::VisibilityIndex index(w.polygons);
  const auto literal = run_bp(w, index, 2.0, 4,
                              {{"large_region_circle", "vertices"}, {"small_region_target", "component"},
                               {"samples", 1}, {"reduce_uncovered", "unpaired"}});
  const auto plain = run_bp(w, index, 2.0, 4);
  ASSERT_TRUE(literal.ok && plain.ok);
  EXPECT_EQ(literal.result.placement.guards, plain.result.placement.guards);
}

}  // namespace
}  // namespace vigil::planners
