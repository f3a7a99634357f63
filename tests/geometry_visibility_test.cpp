// Visibility queries against hand-computed areas and a ray-casting oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/errors.hpp"
#include "geometry/visibility/visibility.hpp"
#include "geometry_fixtures.hpp"

namespace vigil::test {
namespace {

using geometry::RangeModel;
using geometry::signed_area;
using geometry::VisibilityIndex;

constexpr double kInf = std::numeric_limits<double>::infinity();

double vis_area(const geometry::Workspace& w, Point p, RangeModel range = {}) {
  const VisibilityIndex index(w.polygons);
  return signed_area(index.visible(p, range));
}

TEST(Visibility, ConvexRoomUnlimitedSeesTheRoom) {
  const auto w = workspace_of(rect(0, 0, 7, 3));
  for (Point p : {Point{1, 1}, Point{3.5, 1.5}, Point{6.9, 0.1}}) EXPECT_NEAR(vis_area(w, p), 21.0, 21e-12);
}

TEST(Visibility, OpenSquareSmallRangeIsTheKGon) {
  const auto w = workspace_of(rect(0, 0, 10, 10));
  for (double d : {0.5, 1.0, 2.0}) {
    const double expected = 12 * d * d * std::sin(M_PI / 12);
    EXPECT_NEAR(vis_area(w, {5, 5}, (RangeModel{d, 24})), expected, expected * 1e-9) << "d = " << d;
    EXPECT_NEAR(vis_area(w, {3.3, 6.1}, (RangeModel{d, 24})), expected, expected * 1e-9) << "d = " << d;
  }
  EXPECT_NEAR((RangeModel{2.0, 24}.area()), 12 * 4 * std::sin(M_PI / 12), 1e-12);
}

TEST(Visibility, KGonVertexCountFollowsK) {
  const auto w = workspace_of(rect(0, 0, 10, 10));
  const VisibilityIndex index(w.polygons);
  for (int k : {8, 24, 36}) {
    const auto ring = index.visible({5, 5}, RangeModel{1.0, k});
    EXPECT_EQ(ring.size(), static_cast<std::size_t>(k));
    EXPECT_EQ(std::count(ring.begin(), ring.end(), Point{6.0, 5.0}), 1) << "vertex 0 lies at angle 0";
  }
}

TEST(Visibility, LShapedRoomHandComputed) {
  // L = [0,2]x[0,1] ∪ [0,1]x[1,2]. From (1.5, 0.5) the top arm is seen where x + y <= 2:
  // 2 (bottom bar) + 0.5 (triangle).
  const auto w = workspace_of({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_NEAR(vis_area(w, {1.5, 0.5}), 2.5, 2.5e-9);
  EXPECT_NEAR(vis_area(w, {0.5, 0.5}), 3.0, 3e-9);
  // Guard on the reflex vertex sees all of L.
  EXPECT_NEAR(vis_area(w, {1, 1}), 3.0, 3e-9);
  // Guard on a convex corner of the right arm.
  EXPECT_NEAR(vis_area(w, {2, 0}), 2.5, 2.5e-9);
}

TEST(Visibility, RoomWithSquarePillarHandComputed) {
  // Room [0,10]^2, pillar [4,6]^2, guard (1,5): the shadow is the trapezoid between the rays
  // through (4,4) and (4,6) from x = 4 to x = 10 (area 24) minus the pillar (4): 100 - 4 - 20.
  const auto w = workspace_of(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)});
  EXPECT_NEAR(vis_area(w, {1, 5}), 76.0, 76e-9);
}

TEST(Visibility, GuardOnVertexAndOnEdgeOfConvexRoom) {
  const auto w = workspace_of(rect(0, 0, 4, 3));
  EXPECT_NEAR(vis_area(w, {0, 0}), 12.0, 12e-12);
  EXPECT_NEAR(vis_area(w, {4, 3}), 12.0, 12e-12);
  EXPECT_NEAR(vis_area(w, {2, 0}), 12.0, 12e-12);
  EXPECT_NEAR(vis_area(w, {4, 1.5}), 12.0, 12e-12);
  // Limited range on a corner: a quarter of the 24-gon (the gon is symmetric about both axes).
  const double quarter = 12 * std::sin(M_PI / 12) / 4;
  EXPECT_NEAR(vis_area(w, {0, 0}, (RangeModel{1.0, 24})), quarter, quarter * 1e-9);
  // On an edge: half of it.
  EXPECT_NEAR(vis_area(w, {2, 0}, (RangeModel{1.0, 24})), 2 * quarter, quarter * 1e-9);
}

TEST(Visibility, GuardOnHoleVertexAndHoleEdge) {
  const auto w = workspace_of(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)});
  // From the pillar's corner (4,4) the whole quadrant [4,10]^2 is behind the pillar: 100 - 36.
  EXPECT_NEAR(vis_area(w, {4, 4}), 64.0, 64e-9);
  // From the middle of its bottom edge only the half-plane y <= 4 is seen.
  EXPECT_NEAR(vis_area(w, {5, 4}), 40.0, 40e-9);
  EXPECT_NEAR(vis_area(w, {5, 4}), raycast_area(w, {5, 4 - 1e-7}, RangeModel{}), 2e-3);
  // Limited range on the hole's corner: three quarters of the 24-gon.
  const double three_quarters = 0.75 * RangeModel{1.0, 24}.area();
  EXPECT_NEAR(vis_area(w, {4, 4}, (RangeModel{1.0, 24})), three_quarters, three_quarters * 1e-9);
}

TEST(Visibility, CollinearEdgesAndGrazingRays) {
  // Two holes whose top edges lie on the line y = 3, and a guard on that line: the line of sight
  // grazes both tops (allowed, W is closed), and the region is checked against the oracle.
  const auto w = workspace_of(rect(0, 0, 12, 6), {rect(2, 2, 3, 3), rect(5, 2, 6, 3), rect(8, 1, 9, 3)});
  const Point p{1, 3};
  EXPECT_NEAR(vis_area(w, p), raycast_area(w, p, RangeModel{}), 2e-3);
  const VisibilityIndex index(w.polygons);
  const auto ring = index.visible(p, {});
  EXPECT_EQ(geometry::locate_in_ring(ring, {11, 3}), 0) << "the grazing ray reaches the far wall";
  // A border with collinear vertices along its bottom edge.
  const auto collinear = workspace_of({{0, 0}, {2, 0}, {4, 0}, {6, 0}, {6, 4}, {0, 4}});
  EXPECT_NEAR(vis_area(collinear, {2, 0}), 24.0, 24e-12);
  EXPECT_NEAR(vis_area(collinear, {3, 2}), 24.0, 24e-12);
}

TEST(Visibility, SeesThroughGapBetweenTwoHoles) {
  const auto w = workspace_of(rect(0, 0, 10, 10), {rect(4, 1, 6, 4), rect(4, 6, 6, 9)});
  const VisibilityIndex index(w.polygons);
  const Point p{2, 5};
  const auto ring = index.visible(p, {});
  EXPECT_EQ(geometry::locate_in_ring(ring, {8, 5}), 1);
  EXPECT_EQ(geometry::locate_in_ring(ring, {9.5, 4.0}), 1);
  EXPECT_EQ(geometry::locate_in_ring(ring, {8, 0.5}), -1);  // behind the lower hole
  EXPECT_NEAR(signed_area(ring), raycast_area(w, p, RangeModel{}), 2e-3);
  for (double d : {1.0, 3.0, 7.0})
    EXPECT_NEAR(signed_area(index.visible(p, RangeModel{d, 24})), raycast_area(w, p, RangeModel{d, 24}), 2e-3) << d;
}

TEST(Visibility, RangeLimitedAgreesWithOracleAcrossManyPoints) {
  const auto w = workspace_of(rect(0, 0, 20, 15), {rect(3, 3, 5, 4), rect(8, 2, 9, 12), {{12, 5}, {16, 6}, {13, 9}},
                                                   rect(15, 10, 18, 13)});
  const VisibilityIndex index(w.polygons);
  int checked = 0;
  for (double x = 0.7; x < 20; x += 2.9)
    for (double y = 0.4; y < 15; y += 2.3) {
      if (!index.contains({x, y})) continue;
      for (double d : {kInf, 6.0, 2.0}) {
        const RangeModel range{d, 24};
        const auto ring = index.visible({x, y}, range);
        EXPECT_GT(signed_area(ring), 0.0);
        EXPECT_NEAR(signed_area(ring), raycast_area(w, {x, y}, range, 100000), 1e-2) << x << "," << y << " d=" << d;
        ++checked;
      }
    }
  EXPECT_GT(checked, 30);
}

TEST(Visibility, WallSamplesAreNudgedIntoTheWorkspace) {
  // Points interpolated on a slanted wall land a few ulps on either side of it.
  const auto w = workspace_of({{0, 0}, {10, 0}, {10.3, 7.1}, {0.1, 9.7}});
  const VisibilityIndex index(w.polygons);
  const Point a{10, 0}, b{10.3, 7.1};
  int outside = 0;
  for (int i = 1; i < 200; ++i) {
    const Point p = a + (i / 200.0) * (b - a);
    if (!index.contains(p)) ++outside;
    const auto q = index.nudge_into(p);
    ASSERT_TRUE(q.has_value());
    EXPECT_TRUE(index.contains(*q));
    EXPECT_LT(geometry::distance(p, *q), 1e-14);
    EXPECT_GT(signed_area(index.visible(*q, {})), 0.0);
  }
  EXPECT_GT(outside, 0) << "the test needs points that start outside";
  EXPECT_FALSE(index.nudge_into({20, 20}).has_value());
}

TEST(Visibility, GridRoundedPointsAreNudgedByAxisSteps) {
  // A point 0.5 nm outside the wall x = 10 (as a Region vertex on the 1 nm grid can lie) is far
  // beyond 16 ulps; with axis_step = 10 nm the first axis step that lands in W is taken, in the
  // order +x, -x, +y, -y. Expected points computed by hand.
  const auto w = workspace_of(rect(0, 0, 10, 10));
  const VisibilityIndex index(w.polygons);
  const Point right{10 + 0.5e-9, 5};
  EXPECT_FALSE(index.nudge_into(right).has_value());
  const auto q = index.nudge_into(right, 0, 1e-8);
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(q->x, right.x - 1e-8);  // +x stays outside, -x is the first step inside
  EXPECT_EQ(q->y, 5.0);
  const Point below{5, -0.5e-9};
  const auto r = index.nudge_into(below, 0, 1e-8);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->x, 5.0);  // ±x stay below the wall y = 0, +y is inside
  EXPECT_EQ(r->y, below.y + 1e-8);
  EXPECT_EQ(*index.nudge_into({3, 4}, 0, 1e-8), (Point{3, 4}));  // inside: unchanged
  EXPECT_FALSE(index.nudge_into({10 + 1e-6, 5}, 16, 1e-8).has_value());  // 1 µm out: too far
}

TEST(Visibility, PointOutsideIsRejected) {
  const auto w = workspace_of(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)});
  const VisibilityIndex index(w.polygons);
  EXPECT_THROW(index.visible({5, 5}, {}), geometry::OutsideWorkspace);   // in the hole
  EXPECT_THROW(index.visible({11, 5}, {}), geometry::OutsideWorkspace);  // outside the border
  EXPECT_THROW(index.visible({1, 1}, RangeModel{-1.0, 24}), std::invalid_argument);
  try {  // a bad range is not a point outside W: RDS, which draws again on the latter, must not swallow it
    index.visible({1, 1}, RangeModel{-1.0, 24});
  } catch (const geometry::OutsideWorkspace&) {
    ADD_FAILURE() << "a non-positive range reported as a point outside W";
  } catch (const std::invalid_argument&) {
  }
  EXPECT_FALSE(index.contains({5, 5}));
  EXPECT_TRUE(index.contains({4, 5}));  // hole boundary belongs to W
}

}  // namespace
}  // namespace vigil::test
