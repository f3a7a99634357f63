// Stage 2 (map -> workspace W) and visibility on the degenerate workspaces that filtering and
// shrinking can produce: holes touching at a vertex, W pinched into parts, W split by the shrink.
#include <gtest/gtest.h>

#include "geometry/map/generate.hpp"
#include "geometry/visibility/coverage.hpp"
#include "geometry_fixtures.hpp"
#include "test_support.hpp"

namespace vigil::test {
namespace {

using geometry::RangeModel;
using geometry::VisibilityIndex;

TEST(FreeSpace, WorkspaceOfAMapHasItsArea) {
  const auto w = workspace_of(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)});
  EXPECT_DOUBLE_EQ(w.area, 96.0);
  ASSERT_EQ(w.polygons.size(), 1u);
  EXPECT_EQ(w.polygons[0].holes.size(), 1u);
}

TEST(FreeSpace, RobotRadiusShrinksAndCanSplitTheWorkspace) {
  // Two rooms joined by a 0.6 m door: a robot of radius 0.4 no longer fits through.
  geometry::Map map;
  map.name = "two-rooms";
  map.border = {{0, 0}, {10, 0}, {10, 4}, {5.3, 4}, {5.3, 6}, {10, 6}, {10, 10}, {0, 10}, {0, 6}, {4.7, 6},
                {4.7, 4}, {0, 4}};
  geometry::FreeSpaceOptions options;
  EXPECT_EQ(geometry::make_workspace(map, options).polygons.size(), 1u);
  options.robot_radius = 0.4;
  const auto w = geometry::make_workspace(map, options);
  ASSERT_EQ(w.polygons.size(), 2u);
  // Each part is the 9.2 x 3.2 rectangle plus a small bump into the doorway, where the corner
  // circles of radius 0.4 leave y <= 4 - sqrt(0.07) free: at most 0.6 * 0.136 m^2.
  EXPECT_GT(w.area, 2 * 9.2 * 3.2);
  EXPECT_LT(w.area, 2 * (9.2 * 3.2 + 0.6 * 0.136));
  EXPECT_NEAR(geometry::area(w.polygons[0]), geometry::area(w.polygons[1]), 1e-9);  // mirror images
  // Visibility is computed inside the shrunk W: a guard in one part sees only (all but the
  // bump's far corners of) that part.
  const VisibilityIndex index(w.polygons);
  const double seen = geometry::signed_area(index.visible({5, 2}, {}));
  EXPECT_GT(seen, 9.2 * 3.2);
  EXPECT_LE(seen, w.area / 2 + 1e-9);
  EXPECT_FALSE(index.contains({5, 0.2}));  // within the robot radius of the wall
}

TEST(FreeSpace, RelevanceFilterRunsBeforeTheRebuild) {
  const auto map = geometry::generate_map("hall", 4);
  geometry::FreeSpaceOptions options;
  options.relevance = 0.05;
  const auto filtered = geometry::make_workspace(map, options);
  const auto raw = geometry::make_workspace(map);
  EXPECT_NEAR(filtered.area, raw.area, 0.01 * raw.area);
  EXPECT_LE(filtered.region.vertex_count(), raw.region.vertex_count());
  EXPECT_THROW(geometry::make_workspace(map, {-1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(geometry::make_workspace(map, {0.0, -1.0}), std::invalid_argument);
}

TEST(Degenerate, HolesTouchingAtAVertex) {
  // Two square holes meeting at (4,4): W is still one polygon, its hole boundary pinched.
  const auto w = workspace_of(rect(0, 0, 10, 10), {rect(2, 2, 4, 4), rect(4, 4, 6, 6)});
  EXPECT_DOUBLE_EQ(w.area, 92.0);
  const VisibilityIndex index(w.polygons);
  for (Point p : {Point{1, 9}, Point{8, 1}, Point{3, 8}}) {
    EXPECT_NEAR(geometry::signed_area(index.visible(p, {})), raycast_area(w, p, {}), 2e-3) << p.x << "," << p.y;
    EXPECT_NEAR(geometry::signed_area(index.visible(p, {3.0, 24})), raycast_area(w, p, {3.0, 24}), 2e-3);
  }
  // A guard at the touching vertex: its two free quadrants, each bounded by the room.
  const double a = geometry::signed_area(index.visible({4, 4}, {}));
  EXPECT_NEAR(a, raycast_area(w, {4 - 1e-7, 4 + 1e-7}, {}) + raycast_area(w, {4 + 1e-7, 4 - 1e-7}, {}), 5e-3);
  const std::vector<Point> guards{{1, 9}, {9, 1}, {1, 1}, {9, 9}};
  const auto report = geometry::verify_coverage(w, index, guards, {});
  EXPECT_TRUE(report.complete());
}

TEST(Degenerate, WorkspacePinchedAtOnePoint) {
  // Two rooms that share only the corner (5,5): a guard there sees both, a guard inside one
  // room sees that room (the shared point adds no area).
  std::vector<geometry::PolygonWithHoles> parts{{rect(0, 0, 5, 5), {}}, {rect(5, 5, 10, 10), {}}};
  geometry::Workspace w;
  w.region = geometry::Region::from_polygons(parts);
  w.polygons = w.region.components();
  w.area = w.region.area();
  ASSERT_DOUBLE_EQ(w.area, 50.0);
  const VisibilityIndex index(w.polygons);
  EXPECT_NEAR(geometry::signed_area(index.visible({5, 5}, {})), 50.0, 1e-9);
  EXPECT_NEAR(geometry::signed_area(index.visible({2, 2}, {})), 25.0, 1e-9);
  const RangeModel one_metre{1.0, 24};
  EXPECT_NEAR(geometry::signed_area(index.visible({5, 5}, one_metre)), 0.5 * one_metre.area(), 1e-9);
  const auto report = geometry::verify_coverage(w, index, std::vector<Point>{{5, 5}}, {});
  EXPECT_TRUE(report.complete());
}

TEST(Degenerate, SharedMapsVisibilityAgreesWithOracle) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const char* name : {"dense.txt", "potholes.txt"}) {
    const auto w = geometry::make_workspace(geometry::load_map(shared / "maps" / name));
    const VisibilityIndex index(w.polygons);
    Rng rng(5);
    // The oracle's error is about r^2 dtheta / 2 per radial jump: 200k rays keep it below 1e-2.
    for (Point p : w.region.random_interior_points(rng, 4))
      for (double d : {std::numeric_limits<double>::infinity(), 2.0})
        EXPECT_NEAR(geometry::signed_area(index.visible(p, {d, 24})), raycast_area(w, p, {d, 24}, 200000), 1e-2)
            << name << " " << p.x << "," << p.y << " d=" << d;
  }
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

// Issue 9 item 8: one large simple ring becomes W with every vertex kept (the components of W
// are taken without Clipper's quadratic strictly-simple pass) and the area of the polygon, summed
// here by the shoelace formula in long double on the input ring.
TEST(FreeSpace, LargeRingKeepsItsVerticesAndArea) {
  geometry::Map map;
  map.name = "star";
  constexpr int n = 20000;
  long double twice = 0;
  for (int i = 0; i < n; ++i) {
    const double r = i % 2 == 0 ? 100 : 90, a = 2 * M_PI * i / n;
    map.border.push_back({std::round(r * std::cos(a) * 1e6) / 1e6, std::round(r * std::sin(a) * 1e6) / 1e6});
  }
  for (int i = 0; i < n; ++i) {
    const Point p = map.border[i], q = map.border[(i + 1) % n];
    twice += static_cast<long double>(p.x) * q.y - static_cast<long double>(q.x) * p.y;
  }
  const auto w = geometry::make_workspace(map);
  ASSERT_EQ(w.polygons.size(), 1u);
  EXPECT_EQ(w.polygons[0].outer.size(), static_cast<std::size_t>(n));
  EXPECT_TRUE(w.polygons[0].holes.empty());
  EXPECT_NEAR(w.area, static_cast<double>(twice / 2), 1e-6);
}

}  // namespace
}  // namespace vigil::test
