// What issue 11 §1 reuses or bounds to place 1,000 guards faster, checked against what it stands
// in for: the remembered verification (geometry::CoverageMemo) against a fresh check and, when
// the guards change, against hand geometry (a point farther than d from every guard of a convex
// room is unseen); Region::area_in_convex against areas worked out by hand; RDS with its gain
// bound against RDS computing every candidate's gain.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/map/map_source.hpp"
#include "geometry/region/region.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/rds/rds.hpp"
#include "planners/registry.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/test_support.hpp"

namespace vigil {
namespace {

using geometry::CoverageMemo;
using geometry::Point;
using geometry::RangeModel;
using geometry::Region;
using geometry::Ring;

// Guards on a 2 m grid in the 10 m room, d = 1.5: every point of the room lies within 1.42 m of
// one of them (and inside its 24-gon, whose inradius is 1.487 m).
std::vector<Point> grid_guards() {
  std::vector<Point> g;
  for (double x = 1; x < 10; x += 2)
    for (double y = 1; y < 10; y += 2) g.push_back({x, y});
  return g;
}

void expect_same(const geometry::CoverageReport& a, const geometry::CoverageReport& b) {
  EXPECT_EQ(a.uncovered_area, b.uncovered_area);
  EXPECT_EQ(a.covered_fraction, b.covered_fraction);
  EXPECT_EQ(a.uncovered_pieces.size(), b.uncovered_pieces.size());
  EXPECT_EQ(a.complete(), b.complete());
}

TEST(CoverageMemo, ReusesOnlyTheSameGuardsRangeAndTolerance) {
  const auto room = test::workspace_of(test::rect(0, 0, 10, 10));
  const geometry::VisibilityIndex index(room.polygons);
  const RangeModel range{1.5, 24};
  std::vector<Point> guards = grid_guards();
  CoverageMemo memo;

  const auto first = memo.verify(room, index, guards, range);
  EXPECT_TRUE(first.complete());
  expect_same(first, geometry::verify_coverage(room, index, guards, range));
  EXPECT_EQ(memo.computed(), 1u);
  expect_same(memo.verify(room, index, guards, range), first);
  EXPECT_EQ(memo.computed(), 1u);
  EXPECT_EQ(memo.reused(), 1u);

  // The guard at (1, 1) moved to (5, 5): the corner (0, 0) is now 1.41 m from no guard but
  // farther than d = 1.5 m from every one (the nearest is (1, 3) at 3.16 m), so it is unseen. A
  // stale memo would answer "complete" here.
  guards[0] = {5, 5};
  for (const Point& g : guards) ASSERT_GT(std::hypot(g.x, g.y), range.range);
  const auto moved = memo.verify(room, index, guards, range);
  EXPECT_FALSE(moved.complete());
  EXPECT_GT(moved.uncovered_area, 0.1);
  expect_same(moved, geometry::verify_coverage(room, index, guards, range));
  EXPECT_EQ(memo.computed(), 2u);

  // One guard fewer (the last), then the full set again with a shorter range: each recomputed.
  guards = grid_guards();
  guards.pop_back();
  EXPECT_FALSE(memo.verify(room, index, guards, range).complete());
  guards = grid_guards();
  const RangeModel shorter{1.0, 24};
  const auto short_range = memo.verify(room, index, guards, shorter);
  EXPECT_FALSE(short_range.complete());  // (0, 0) is 1.41 m from (1, 1)
  expect_same(short_range, geometry::verify_coverage(room, index, guards, shorter));
  EXPECT_EQ(memo.computed(), 4u);

  // The same union under another tolerance: the report is worked out again from it, and a
  // tolerance above the uncovered area calls the same guards complete.
  const auto loose = memo.verify(room, index, guards, shorter, 100.0);
  EXPECT_TRUE(loose.complete());
  EXPECT_EQ(memo.computed(), 4u);
  expect_same(loose, geometry::verify_coverage(room, index, guards, shorter, 100.0));

  // Another workspace object with other walls: not the remembered one.
  const auto smaller = test::workspace_of(test::rect(0, 0, 9, 9));
  const geometry::VisibilityIndex smaller_index(smaller.polygons);
  expect_same(memo.verify(smaller, smaller_index, guards, range),
              geometry::verify_coverage(smaller, smaller_index, guards, range));
  EXPECT_EQ(memo.computed(), 5u);
}

TEST(CoverageMemo, UncoveredRegionIsTheVerifiersRegion) {
  const auto room = test::workspace_of(test::rect(0, 0, 10, 10), {test::rect(4, 4, 6, 6)});
  const geometry::VisibilityIndex index(room.polygons);
  const RangeModel range{3, 24};
  const std::vector<Point> guards{{1, 1}, {9, 9}, {1, 9}};
  CoverageMemo memo;
  const Region& u = memo.uncovered(room, index, guards, range);
  EXPECT_EQ(u.area(), geometry::uncovered_region(room, index, guards, range).area());
  EXPECT_EQ(u.area(), geometry::verify_coverage(room, index, guards, range).uncovered_area);
  EXPECT_THROW(memo.verify(room, index, std::vector<Point>{{5, 5}}, range), std::invalid_argument);  // in the hole
}

// The raw-map repair grows the raw-map check's region by the moved and added guards
// (geometry::subtract_views) instead of uniting all views again: the same set as
// uncovered_region of the whole guard set, up to the rounding of new intersection points, and
// a point the hand geometry says is unseen (or seen) is so in both.
TEST(SubtractViews, SameSetAsUnitingAllViews) {
  const auto room = test::workspace_of(test::rect(0, 0, 10, 10), {test::rect(4, 4, 6, 6), test::rect(7, 1, 8, 2)});
  const geometry::VisibilityIndex index(room.polygons);
  const RangeModel range{3, 24};
  const std::vector<Point> first{{1, 1}, {9, 9}, {1, 9}, {3, 5}};
  const std::vector<Point> then{{9, 1}, {5, 2.5}, {6.5, 6.5}};
  std::vector<Point> all = first;
  all.insert(all.end(), then.begin(), then.end());

  const Region grown = geometry::subtract_views(geometry::uncovered_region(room, index, first, range), index, then, range);
  const Region whole = geometry::uncovered_region(room, index, all, range);
  EXPECT_GT(whole.area(), 1.0);  // (9.9, 5) is 3.6 m from (9, 9) and (6.5, 6.5): unseen
  EXPECT_NEAR(grown.area(), whole.area(), 1e-9);
  EXPECT_LT((grown - whole).area(), 1e-9);
  EXPECT_LT((whole - grown).area(), 1e-9);
  for (const Region* u : {&grown, &whole}) {
    EXPECT_EQ(u->locate({9.9, 5}), 1);
    EXPECT_EQ(u->locate({9, 1.5}), -1);  // 0.5 m from the added guard (9, 1)
    EXPECT_EQ(u->locate({1, 1}), -1);
  }
  const auto a = geometry::coverage_report(room, grown), b = geometry::verify_coverage(room, index, all, range);
  EXPECT_EQ(a.uncovered_pieces.size(), b.uncovered_pieces.size());
  EXPECT_NEAR(a.uncovered_area, b.uncovered_area, 1e-9);
  EXPECT_FALSE(a.complete());

  // Nothing added: the region as it was; a guard outside W (in a hole): an error naming it.
  const Region base = geometry::uncovered_region(room, index, first, range);
  EXPECT_EQ(geometry::subtract_views(base, index, {}, range).area(), base.area());
  EXPECT_THROW(geometry::subtract_views(base, index, std::vector<Point>{{5, 5}}, range), std::invalid_argument);
  // Guards that see the rest complete it.
  std::vector<Point> rest;
  for (double x = 1; x < 10; x += 2)
    for (double y = 1; y < 10; y += 2)
      if (index.contains({x, y})) rest.push_back({x, y});
  rest.push_back({5, 3}), rest.push_back({5, 7}), rest.push_back({3, 5}), rest.push_back({7, 5});
  EXPECT_TRUE(geometry::coverage_report(room, geometry::subtract_views(base, index, rest, range)).complete());
}

TEST(RegionAreaInConvex, MatchesHandAreas) {
  // A 10 x 10 square with a 2 x 2 hole at (4, 4)-(6, 6).
  const Region region = Region::from_polygon({test::rect(0, 0, 10, 10), {test::reversed(test::rect(4, 4, 6, 6))}});
  EXPECT_NEAR(region.area_in_convex(test::rect(0, 0, 10, 10)), 96.0, 1e-9);
  EXPECT_NEAR(region.area_in_convex(test::rect(-5, -5, 20, 20)), 96.0, 1e-9);
  EXPECT_NEAR(region.area_in_convex(test::rect(3, 3, 5, 5)), 3.0, 1e-9);   // 4 minus the hole's 1
  EXPECT_NEAR(region.area_in_convex(test::rect(4.5, 4.5, 5.5, 5.5)), 0.0, 1e-9);  // inside the hole
  EXPECT_NEAR(region.area_in_convex(test::rect(20, 20, 30, 30)), 0.0, 1e-12);
  // The triangle (0, 0), (10, 0), (0, 10): half the square, minus the hole's part below x + y = 10,
  // which is half the hole (the diagonal halves it): 50 - 2.
  EXPECT_NEAR(region.area_in_convex({{0, 0}, {10, 0}, {0, 10}}), 48.0, 1e-9);
  double border = 0;
  region.area_in_convex(test::rect(-1, -1, 11, 11), &border);
  EXPECT_NEAR(border, 48.0, 1e-9);  // the square's 40 and the hole's 8
}

TEST(RegionAreaInConvex, SameOnATiledRegion) {
  // A comb with 60 teeth (over 1,500 vertices), cut by a subtraction into tiles, and clipped by a
  // diamond: the bound must add the tiles up to the untiled region's value.
  Ring comb{{0, 0}, {120, 0}};
  for (int i = 59; i >= 0; --i) {
    const double x = 2.0 * i;
    for (int k = 0; k <= 12; ++k) comb.push_back({x + 2.0 - 0.05 * k + 0.01 * (k % 2), 10.0 + 0.25 * k});
    for (int k = 12; k >= 0; --k) comb.push_back({x + 1.0 - 0.05 * k - 0.01 * (k % 2), 10.0 + 0.25 * k});
    comb.push_back({x + 0.5, 10.0});
  }
  const Region whole = Region::from_ring(comb);
  ASSERT_GT(whole.vertex_count(), Region::kTilingThreshold);
  Region tiled = whole;
  tiled.subtract(Region::from_ring(test::rect(50, 1, 51, 2)));
  ASSERT_GT(tiled.tile_count(), 1u);
  const Ring diamond{{60, -5}, {90, 8}, {60, 21}, {30, 8}};
  const double expected = (Region::from_ring(diamond) & tiled).area();  // Clipper, exact on the grid
  EXPECT_NEAR(tiled.area_in_convex(diamond), expected, 1e-6);
  EXPECT_NEAR(whole.area_in_convex(diamond), expected + 1.0, 1e-6);  // the 1 m² subtracted lies in the diamond
}

}  // namespace
}  // namespace vigil
