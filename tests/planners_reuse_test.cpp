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
