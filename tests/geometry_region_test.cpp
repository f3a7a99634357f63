// Region operations, samplers and coverage verification.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "common/random.hpp"
#include "geometry/region/region.hpp"
#include "geometry/region/strictly_simple.hpp"
#include "geometry/visibility/coverage.hpp"
#include "geometry_fixtures.hpp"

namespace vigil::test {
namespace {

using geometry::Region;

TEST(Region, AreaAndBooleanOperations) {
  const Region a = Region::from_ring(rect(0, 0, 4, 4));
  const Region b = Region::from_ring(rect(2, 2, 6, 6));
  EXPECT_DOUBLE_EQ(a.area(), 16.0);
  EXPECT_DOUBLE_EQ((a - b).area(), 12.0);
  EXPECT_DOUBLE_EQ((a & b).area(), 4.0);
  EXPECT_DOUBLE_EQ((a | b).area(), 28.0);
  EXPECT_EQ((a - b).components().size(), 1u);
  EXPECT_DOUBLE_EQ(Region::from_ring(reversed(rect(0, 0, 4, 4))).area(), 16.0);
}

TEST(Region, SubtractingAllOfARoomLeavesNothing) {
  Region room = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(4, 4, 6, 6))}});
  EXPECT_DOUBLE_EQ(room.area(), 96.0);
  room.subtract(Region::from_ring(rect(0, 0, 5, 10)));
  room.subtract(Region::from_ring(rect(5, 0, 10, 10)));
  EXPECT_EQ(room.area(), 0.0);
  EXPECT_TRUE(room.empty());
}

TEST(Region, ComponentsHolesAndSlivers) {
  Region r = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(4, 4, 6, 6))}});
  r.subtract(Region::from_ring(rect(-1, 4.5, 11, 5.5)));  // cut through the hole: two pieces
  const auto parts = r.components();
  ASSERT_EQ(parts.size(), 2u);
  for (const auto& part : parts) EXPECT_TRUE(part.holes.empty());
  Region with_sliver = Region::from_ring(rect(0, 0, 1, 1)) | Region::from_ring(rect(5, 5, 5.0001, 5.0001));
  EXPECT_EQ(with_sliver.components().size(), 2u);
  with_sliver.drop_slivers(1e-6);
  EXPECT_EQ(with_sliver.components().size(), 1u);
  EXPECT_DOUBLE_EQ(with_sliver.area(), 1.0);
  const auto one = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(4, 4, 6, 6))}}).components();
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].holes.size(), 1u);
  EXPECT_GT(geometry::signed_area(one[0].outer), 0);
  EXPECT_LT(geometry::signed_area(one[0].holes[0]), 0);
}

TEST(Region, LocateIsExactOnTheGrid) {
  const Region r = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(4, 4, 6, 6))}});
  EXPECT_EQ(r.locate({1, 1}), 1);
  EXPECT_EQ(r.locate({5, 5}), -1);
  EXPECT_EQ(r.locate({4, 5}), 0);
  EXPECT_EQ(r.locate({10, 3}), 0);
  EXPECT_EQ(r.locate({11, 3}), -1);
}

TEST(Region, BorderSamplesLieOnTheBorderUniformly) {
  const Region r = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(4, 4, 6, 6))}});
  EXPECT_DOUBLE_EQ(r.border_length(), 48.0);
  Rng rng(7);
  int on_hole = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Point p = r.random_border_point(rng);
    EXPECT_EQ(r.locate(p), 0) << p.x << "," << p.y;
    if (p.x >= 4 && p.x <= 6 && p.y >= 4 && p.y <= 6) ++on_hole;
  }
  // The hole has 8 of the 48 m of border.
  EXPECT_NEAR(static_cast<double>(on_hole) / n, 8.0 / 48.0, 0.03);
}

TEST(Region, InteriorSamplesLieInsideUniformly) {
  const Region r = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(2, 2, 8, 8))}});
  Rng rng(11);
  const auto points = r.random_interior_points(rng, 5000);
  int left_strip = 0;
  for (Point p : points) {
    EXPECT_GE(r.locate(p), 0);
    if (p.x < 2) ++left_strip;
  }
  EXPECT_NEAR(left_strip / 5000.0, 20.0 / 64.0, 0.03);  // left strip is 20 of 64 m^2
}

TEST(Region, SamplingIsDeterministic) {
  const Region r = Region::from_ring(rect(0, 0, 3, 2));
  Rng a(5), b(5);
  EXPECT_EQ(r.random_interior_points(a, 10), r.random_interior_points(b, 10));
  EXPECT_EQ(r.random_border_point(a), r.random_border_point(b));
}

TEST(Region, ErodedByRobotRadius) {
  const Region room = Region::from_ring(rect(0, 0, 10, 4));
  const Region shrunk = room.eroded(0.5);
  EXPECT_NEAR(shrunk.area(), 9.0 * 3.0, 1e-6);
  // A hole grows by the radius with round corners: 2x2 -> 3x3 minus corner cut (1 - pi/4)*0.25.
  const Region holed = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(4, 4, 6, 6))}}).eroded(0.5);
  // Chords of the round corners lie inside the circle: the error is below arc length x tolerance.
  EXPECT_NEAR(holed.area(), 81.0 - (4.0 + 4 * 2 * 0.5 + M_PI * 0.25), 2 * M_PI * 0.5 * 1e-4);  // arc length 2 pi r
}

TEST(Coverage, FourCornersOfAConvexRoom) {
  const auto w = workspace_of(rect(0, 0, 6, 4));
  const geometry::VisibilityIndex index(w.polygons);
  const std::vector<Point> corners{{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  const auto none = geometry::verify_coverage(w, index, {}, {});
  EXPECT_DOUBLE_EQ(none.covered_fraction, 0.0);
  EXPECT_DOUBLE_EQ(none.uncovered_area, 24.0);
  for (Point c : corners) {
    const auto one = geometry::verify_coverage(w, index, std::vector<Point>{c}, {});
    EXPECT_TRUE(one.complete());
    EXPECT_EQ(one.uncovered_area, 0.0);
  }
  const auto all = geometry::verify_coverage(w, index, corners, {});
  EXPECT_TRUE(all.complete());
  EXPECT_DOUBLE_EQ(all.covered_fraction, 1.0);
}

TEST(Coverage, LimitedRangeLeavesTheMiddleUncovered) {
  // Corners with d = 2 in a 6 x 4 room: each sees a quarter 24-gon, the rest stays uncovered.
  const auto w = workspace_of(rect(0, 0, 6, 4));
  const geometry::VisibilityIndex index(w.polygons);
  const std::vector<Point> corners{{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  const geometry::RangeModel range{2.0, 24};
  const auto report = geometry::verify_coverage(w, index, corners, range);
  EXPECT_FALSE(report.complete());
  EXPECT_NEAR(report.uncovered_area, 24.0 - range.area(), 1e-6);
  EXPECT_EQ(report.uncovered_pieces.size(), 1u);
}

TEST(Coverage, PillarShadowNeedsASecondGuard) {
  const auto w = workspace_of(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)});
  const geometry::VisibilityIndex index(w.polygons);
  const auto one = geometry::verify_coverage(w, index, std::vector<Point>{{1, 5}}, {});
  EXPECT_NEAR(one.uncovered_area, 20.0, 1e-6);
  // Opposite guards leave two triangles (4,4)-(6,4)-(5,11/3) and its mirror above: 2 * 1/3.
  const auto two = geometry::verify_coverage(w, index, std::vector<Point>{{1, 5}, {9, 5}}, {});
  EXPECT_NEAR(two.uncovered_area, 2.0 / 3.0, 1e-6);
  EXPECT_EQ(two.uncovered_pieces.size(), 2u);
  const auto four = geometry::verify_coverage(w, index, std::vector<Point>{{1, 5}, {9, 5}, {5, 1}, {5, 9}}, {});
  EXPECT_NEAR(four.uncovered_area, 0.0, 1e-6);
  EXPECT_TRUE(four.complete());
  EXPECT_THROW(geometry::verify_coverage(w, index, std::vector<Point>{{5, 5}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

// 30 x 30 room with a 20 x 20 lattice of small square holes: 1604 vertices, above the tiling
// threshold, so the first subtraction splits it into tiles.
Region lattice_room() {
  PolygonWithHoles polygon{rect(0, 0, 30, 30), {}};
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      polygon.holes.push_back(reversed(rect(1.3 + 1.4 * i, 1.3 + 1.4 * j, 1.5 + 1.4 * i, 1.5 + 1.4 * j)));
  return Region::from_polygon(polygon);
}

TEST(RegionTiling, TiledOperationsMatchTheUntiledGeometry) {
  Region r = lattice_room();
  EXPECT_GT(r.vertex_count(), Region::kTilingThreshold);
  const double hole_area = 400 * 0.04;
  EXPECT_NEAR(r.area(), 900 - hole_area, 1e-9);
  EXPECT_NEAR(r.border_length(), 120 + 400 * 0.8, 1e-9);
  // Cut a 0.1 m wide strip around the room's border: it touches no hole.
  r.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
  EXPECT_GT(r.tile_count(), 1u);
  EXPECT_NEAR(r.area(), 29.8 * 29.8 - hole_area, 1e-6);
  // Tile cuts are not border: the length is the new outer ring plus the holes.
  EXPECT_NEAR(r.border_length(), 4 * 29.8 + 400 * 0.8, 1e-6);
  EXPECT_EQ(r.components().size(), 1u);
  EXPECT_EQ(r.components()[0].holes.size(), 400u);
  // Every point of the interior is interior, including points on the (invisible) cuts.
  Rng rng(3);
  for (int i = 0; i < 2000; ++i) {
    const Point p = r.random_border_point(rng);
    EXPECT_EQ(r.locate(p), 0);
  }
  for (Point p : r.random_interior_points(rng, 2000)) EXPECT_GE(r.locate(p), 0);
  for (double x = 0.15; x < 29.9; x += 0.5) EXPECT_EQ(r.locate({x, 1.0}), 1) << x;
  for (double y = 0.15; y < 29.9; y += 0.5) EXPECT_EQ(r.locate({1.0, y}), 1) << y;
  // Splitting the room in two along x = 15.05 (between hole columns) gives two components.
  r.subtract(Region::from_ring(rect(14.95, -1, 15.15, 31)));
  EXPECT_EQ(r.components().size(), 2u);
  // And subtracting everything leaves nothing.
  r.subtract(Region::from_ring(rect(-1, -1, 31, 31)));
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(r.area(), 0.0);
}

// random_border_point keeps each tile's measured border edges between draws: after a subtraction
// that changes some tiles only, the draws must follow the new border. Oracle: the border lengths
// of the rectangles, computed by hand.
TEST(RegionTiling, BorderSamplesFollowTheBorderAfterEachSubtraction) {
  Region r = lattice_room();
  r.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
  ASSERT_GT(r.tile_count(), 1u);
  Rng rng(5);
  const int n = 6000;
  auto shares = [&](double cut_x0, double cut_x1) {
    int on_holes = 0, on_cut = 0;
    for (int i = 0; i < n; ++i) {
      const Point p = r.random_border_point(rng);
      EXPECT_EQ(r.locate(p), 0) << p.x << "," << p.y;
      const bool outer = p.x < 0.1 + 1e-6 || p.x > 29.9 - 1e-6 || p.y < 0.1 + 1e-6 || p.y > 29.9 - 1e-6;
      const bool cut = std::abs(p.x - cut_x0) < 1e-6 || std::abs(p.x - cut_x1) < 1e-6;
      on_holes += !outer && !cut;
      on_cut += cut && !outer;
    }
    return std::make_pair(static_cast<double>(on_holes) / n, static_cast<double>(on_cut) / n);
  };
  // Outer ring 4 x 29.8 m, 400 holes of 0.8 m.
  auto [holes, cut] = shares(-1, -1);
  EXPECT_NEAR(holes, 320 / (320 + 4 * 29.8), 0.02);
  // A strip between two columns of holes splits the room: two new walls of 29.8 m at x = 14.95
  // and x = 15.15, and the outer rings are now 2 (14.85 + 29.8) + 2 (14.75 + 29.8) = 178.4 m.
  r.subtract(Region::from_ring(rect(14.95, -1, 15.15, 31)));
  std::tie(holes, cut) = shares(14.95, 15.15);
  EXPECT_NEAR(holes, 320 / (320 + 178.4), 0.02);
  EXPECT_NEAR(cut, 2 * 29.8 / (320 + 178.4), 0.015);
  // Many small subtractions (tiles change and are split again): every draw still lies on the border.
  for (int i = 0; i < 300; ++i) {
    const double x = 0.2 + 0.097 * i, y = 0.2 + 0.0951 * ((i * 37) % 300);
    r.subtract(Region::from_ring(rect(x, y, x + 0.05, y + 0.05)));
    const Point p = r.random_border_point(rng);
    ASSERT_EQ(r.locate(p), 0) << "after " << i << " subtractions: " << p.x << "," << p.y;
  }
}

TEST(RegionTiling, ManySmallSubtractionsAgreeWithOneBigUnion) {
  Region tiled = lattice_room();
  std::vector<Ring> squares;
  Rng rng(9);
  for (int i = 0; i < 300; ++i) {
    const double x = rng.uniform(0, 29), y = rng.uniform(0, 29), s = rng.uniform(0.2, 1.0);
    squares.push_back(rect(x, y, x + s, y + s));
  }
  for (const Ring& q : squares) tiled.subtract(Region::from_ring(q));
  Region once = lattice_room();
  once.subtract(Region::union_of(squares));
  EXPECT_NEAR(tiled.area(), once.area(), 1e-9);
  EXPECT_NEAR((tiled - once).area() + (once - tiled).area(), 0.0, 1e-9);
  EXPECT_EQ(tiled.components().size(), once.components().size());
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

TEST(Polylines, SubtractingRegionsCutsTheLines) {
  auto lines = geometry::PolylineSet::from_rings({rect(0, 0, 4, 4)});
  EXPECT_NEAR(lines.length(), 16.0, 1e-12);
  lines.subtract(Region::from_ring(rect(-1, -1, 2, 5)));  // removes x < 2: 2 + 4 + 2 of 16
  EXPECT_NEAR(lines.length(), 8.0, 1e-9);
  Rng rng(2);
  for (int i = 0; i < 200; ++i) {
    const Point p = lines.random_point(rng);
    EXPECT_GE(p.x, 2.0 - 1e-9);
    const bool on_ring = std::abs(p.x - 4) < 1e-9 || std::abs(p.y) < 1e-9 || std::abs(p.y - 4) < 1e-9;
    EXPECT_TRUE(on_ring) << p.x << "," << p.y;
  }
  lines.subtract(Region::from_ring(rect(3.99, -1, 5, 5))).drop_shorter_than(2.5);  // leaves two 1.99 m pieces
  EXPECT_TRUE(lines.empty());
}

}  // namespace
}  // namespace vigil::test

#include "geometry/map/map.hpp"
#include "geometry/visibility/visibility.hpp"
#include "test_support.hpp"

namespace vigil::test {
namespace {

// Regression: Clipper's strictly-simple PolyTree reported a hole of dense.txt (filtered at 5 cm)
// as an outer ring after one d = 4 subtraction, and drop_slivers then filled the hole.
TEST(RegionRegression, DropSliversNeverFillsAHoleOfW) {
  VIGIL_REQUIRE_SHARED(shared);
  geometry::FreeSpaceOptions options;
  options.relevance = 0.05;
  const auto w = geometry::make_workspace(geometry::load_map(shared / "maps/dense.txt"), options);
  const geometry::VisibilityIndex index(w.polygons);
  Rng rng(1);
  for (int i = 0; i < 300; ++i) {
    const auto q = index.nudge_into(w.region.random_border_point(rng));
    if (!q) continue;
    Region u = w.region;
    u.subtract(Region::from_ring(index.visible(*q, {4.0, 24})));
    const double before = u.area();
    u.drop_slivers(1e-6);
    ASSERT_LE(u.area(), before + 1e-9) << "at " << q->x << "," << q->y;
    ASSERT_LE((u - w.region).area(), 1e-6) << "at " << q->x << "," << q->y;
  }
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

// Region::union_of above 512 rings (divide and conquer over patches), against areas counted on a
// lattice of cells that shares no code with Region: squares with corners on the 0.25 m lattice
// cover whole cells, so the union's area is the number of covered cells times 1/16 m^2.
TEST(RegionUnion, ManySquaresMatchTheCellCount) {
  Rng rng(11);
  constexpr int kCells = 160;  // a 40 m x 40 m field of 0.25 m cells
  std::vector<char> covered(kCells * kCells, 0);
  std::vector<Ring> squares;
  for (int i = 0; i < 3000; ++i) {
    const int x = static_cast<int>(rng.uniform(0, kCells - 8)), y = static_cast<int>(rng.uniform(0, kCells - 8));
    const int w = 1 + static_cast<int>(rng.uniform(0, 7)), h = 1 + static_cast<int>(rng.uniform(0, 7));
    squares.push_back(rect(0.25 * x, 0.25 * y, 0.25 * (x + w), 0.25 * (y + h)));
    for (int a = x; a < x + w; ++a)
      for (int b = y; b < y + h; ++b) covered[a * kCells + b] = 1;
  }
  std::size_t cells = 0;
  for (char c : covered) cells += c;
  const Region u = Region::union_of(squares);
  EXPECT_NEAR(u.area(), 0.0625 * static_cast<double>(cells), 1e-9);
  // The same union, taken as one Clipper call over the first 512 squares plus unite() for the
  // rest one at a time, covers the same set.
  Region stepwise = Region::union_of(std::vector<Ring>(squares.begin(), squares.begin() + 512));
  for (std::size_t i = 512; i < squares.size(); ++i) stepwise.unite(Region::from_ring(squares[i]));
  EXPECT_NEAR((u - stepwise).area() + (stepwise - u).area(), 0.0, 1e-9);
}

// The case of issue 9 item 8: thousands of views of one small room, all overlapping.
TEST(RegionUnion, ThousandsOfOverlappingRingsOfOneRoom) {
  std::vector<Ring> rings;
  Rng rng(5);
  for (int i = 0; i < 5000; ++i) {
    const double s = rng.uniform(0, 0.5);
    rings.push_back(rect(s, s, 10 - s, 10 - s));
  }
  rings.push_back(rect(0, 0, 10, 10));
  const Region u = Region::union_of(rings);
  EXPECT_DOUBLE_EQ(u.area(), 100.0);
  EXPECT_EQ(u.components().size(), 1u);
  EXPECT_EQ(u.vertex_count(), 4u);
}

// Region::disjoint_union keeps one piece per polygon; subtracting it is subtracting their union.
TEST(RegionUnion, DisjointUnionSubtractsLikeTheUnion) {
  Region a = lattice_room(), b = lattice_room();
  std::vector<PolygonWithHoles> parts;
  for (int i = 0; i < 40; ++i) parts.push_back({rect(0.05 + 0.7 * i, 0.05, 0.4 + 0.7 * i, 0.2 + 0.3 * (i % 5)), {}});
  parts.push_back({rect(10, 10, 20, 20), {reversed(rect(12, 12, 18, 18))}});
  a.subtract(Region::disjoint_union(parts));
  b.subtract(Region::from_polygons(parts));
  EXPECT_GT(a.tile_count(), 1u);
  EXPECT_NEAR(lattice_room().area() - a.area(), (lattice_room() & Region::from_polygons(parts)).area(), 1e-9);
  EXPECT_NEAR(a.area(), b.area(), 1e-9);
  EXPECT_NEAR((a - b).area() + (b - a).area(), 0.0, 1e-9);
  EXPECT_EQ(a.components().size(), b.components().size());
}

// Region::components (above 20,000 vertices) skips Clipper's strictly-simple mode when the plain
// union's boundary cannot touch itself; its rings must then be Clipper's strictly-simple rings
// (each from some vertex, in some order). The cases include rings that touch at a vertex and
// holes that touch their outer ring, where the strict union runs.
TEST(RegionComponents, FastPathMatchesStrictlySimple) {
  using G = Region::GridRing;
  auto grid = [](const Ring& r) {
    G g;
    for (Point p : r) g.push_back(Region::to_grid(p));
    return g;
  };
  std::vector<std::vector<G>> cases;
  cases.push_back({grid(rect(0, 0, 1, 1)), grid(rect(1, 1, 2, 2))});               // touch at a corner
  cases.push_back({grid(rect(0, 0, 4, 4)), grid(reversed({{1, 1}, {4, 2}, {1, 3}}))});  // hole touches outer
  cases.push_back({grid({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}})});               // a collinear vertex
  Rng rng(7);
  for (int c = 0; c < 40; ++c) {
    std::vector<G> rings;
    const int n = 2 + c;
    for (int i = 0; i < n; ++i) {
      // Corners on a coarse lattice, so that rings often share vertices and edges.
      const double x = std::floor(rng.uniform(0, 10)), y = std::floor(rng.uniform(0, 10));
      const double w = 1 + std::floor(rng.uniform(0, 4)), h = 1 + std::floor(rng.uniform(0, 4));
      rings.push_back(grid(i % 3 == 2 ? Ring{{x, y}, {x + w, y}, {x, y + h}} : rect(x, y, x + w, y + h)));
    }
    cases.push_back(std::move(rings));
  }
  int repeated = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto fast = geometry::detail::strictly_simple_union(cases[c]);
    const auto strict = geometry::detail::clipper_strictly_simple_union(cases[c]);
    // The same rings, each up to its first vertex, in any order.
    auto canonical = [](std::vector<G> v) {
      const auto less = [](const Region::GridPoint& a, const Region::GridPoint& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; };
      for (auto& r : v) std::rotate(r.begin(), std::min_element(r.begin(), r.end(), less), r.end());
      std::sort(v.begin(), v.end(), [&](const G& a, const G& b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
      });
      return v;
    };
    EXPECT_EQ(canonical(fast), canonical(strict)) << "case " << c;
    repeated += fast.size() != cases[c].size();
  }
  EXPECT_GT(repeated, 0);
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

// Region::drop_small_parts_near_changes (RDS's sliver drop, issue 11 §1). Oracle: islands of
// known size cut out of the lattice room by square frames, each frame in a 1.2 m gap between the
// columns and rows of holes, so that every island is a square whose area is known by hand. The
// frames alternate between islands below and above the 1e-6 m^2 limit: the small ones must go,
// the large ones stay, and the area left is the room's minus the frames' minus the small islands.
TEST(RegionChanges, DropSmallPartsNearChangesDropsTheNewIslands) {
  Region r = lattice_room();
  r.track_changes();
  EXPECT_EQ(r.drop_small_parts_near_changes(1e-6), 0u);  // one component of ~884 m^2
  double expected_area = 900 - 400 * 0.04;
  int frames = 0;
  std::vector<Point> kept, dropped;
  for (int step = 0; step < 8; ++step) {  // 15 frames, each in a cell of its own
    std::size_t small = 0;
    for (int k = 0; k < 1 + step % 3; ++k, ++frames) {
      const int i = (frames * 7) % 19, j = (frames * 11) % 19;
      const double cx = 2.1 + 1.4 * i, cy = 2.1 + 1.4 * j;
      const double half = frames % 2 == 0 ? 0.0004 : 0.001;  // islands of 6.4e-7 and 4e-6 m^2
      r.subtract(Region::from_polygon(
          {rect(cx - 0.5, cy - 0.5, cx + 0.5, cy + 0.5), {reversed(rect(cx - half, cy - half, cx + half, cy + half))}}));
      expected_area -= 1 - 4 * half * half;
      if (half < 0.0005) {
        ++small;
        expected_area -= 4 * half * half;
        dropped.push_back({cx, cy});
      } else {
        kept.push_back({cx, cy});
      }
    }
    ASSERT_GT(r.tile_count(), 1u);
    EXPECT_EQ(r.drop_small_parts_near_changes(1e-6), small) << "step " << step;
    EXPECT_NEAR(r.area(), expected_area, 1e-9) << "step " << step;
  }
  for (Point p : dropped) EXPECT_EQ(r.locate(p), -1) << p.x << "," << p.y;
  for (Point p : kept) EXPECT_EQ(r.locate(p), 1) << p.x << "," << p.y;
  // Nothing changed since the last call: nothing to drop.
  EXPECT_EQ(r.drop_small_parts_near_changes(1e-6), 0u);
}

// A small remainder cut off by a change next to it, then random frames and strips over tile
// cuts, holes and each other. After every drop, each component of the region before it is either
// all there (its area inside the region after is its own) or all gone, and then no larger than
// the limit: the drop never takes part of a component, nor a component above the limit.
TEST(RegionChanges, DropSmallPartsNearChangesTakesOnlyWholeSmallComponents) {
  Region r = lattice_room();
  r.track_changes();
  const double limit = 1e-4;
  // A thin corridor along a free row between hole rows, 28 m long, then cut 0.5 mm from its end.
  r.subtract(Region::from_polygon({rect(0.5, 1.7, 29.5, 2.5), {reversed(rect(1, 2.0, 29, 2.001))}}));
  EXPECT_EQ(r.drop_small_parts_near_changes(limit), 0u);
  const double before_cut = r.area();
  r.subtract(Region::from_ring(rect(1.0005, 1.9, 29.2, 2.1)));
  const double after_cut = r.area();
  EXPECT_NEAR(before_cut - after_cut, (29 - 1.0005) * 0.001, 1e-9);  // all but 0.5 mm of the corridor
  EXPECT_EQ(r.drop_small_parts_near_changes(limit), 1u);
  EXPECT_NEAR(after_cut - r.area(), 0.0005 * 0.001, 1e-12);
  Rng rng(11);
  std::size_t dropped = 0;
  for (int step = 0; step < 150; ++step) {
    const double x = rng.uniform(0.5, 29), y = rng.uniform(0.5, 29);
    if (step % 3 == 2) {  // a strip: cuts islands and corridors into pieces
      const bool across = rng.uniform01() < 0.5;
      const double length = rng.uniform(0.05, 2), width = rng.uniform(0.001, 0.02);
      r.subtract(Region::from_ring(across ? rect(x, y, x + length, y + width) : rect(x, y, x + width, y + length)));
    } else {
      const double outer = rng.uniform(0.02, 0.4), half = rng.uniform(0.001, 0.008);
      const double ix = x + rng.uniform(-0.5, 0.5) * outer, iy = y + rng.uniform(-0.5, 0.5) * outer;
      r.subtract(Region::from_polygon(
          {rect(x - outer, y - outer, x + outer, y + outer), {reversed(rect(ix - half, iy - half, ix + half, iy + half))}}));
    }
    const Region before = r;
    const auto components = before.components();
    Region parts;
    dropped += r.drop_small_parts_near_changes(limit, &parts);
    EXPECT_NEAR((r - before).area(), 0.0, 1e-12) << "step " << step;
    // What it hands back is what it took: inside the region before, disjoint from the one after.
    EXPECT_NEAR(parts.area(), before.area() - r.area(), 1e-12) << "step " << step;
    EXPECT_NEAR((parts & r).area(), 0.0, 1e-12) << "step " << step;
    EXPECT_NEAR((parts - before).area(), 0.0, 1e-12) << "step " << step;
    double gone = 0;
    for (const auto& c : components) {
      const double a = geometry::area(c);
      const double left = (Region::from_polygon(c) & r).area();
      if (std::abs(left - a) <= 1e-12 * std::max(1.0, a)) continue;
      EXPECT_NEAR(left, 0.0, 1e-12) << "step " << step << ": part of a component of " << a << " m^2 dropped";
      EXPECT_LE(a, limit) << "step " << step;
      gone += a;
    }
    EXPECT_NEAR(before.area() - r.area(), gone, 1e-12) << "step " << step;
  }
  EXPECT_GT(dropped, 20u);
}

// Region::subtract_all (greedy's private parts, issue 12 §2): a region minus many overlapping
// squares at once. Oracle: point membership decided by coordinates alone (in the room, not in its
// hole, in none of the squares) at points off every edge (edges on multiples of 0.1 m, points at
// 0.05 + 0.1 k), and the area against the same squares subtracted one at a time.
// components_at_most answers "no component above the limit" only when that is so (the oracle:
// components() and their areas), and does answer it for spread slivers, the verifier's case.
double largest_component(const Region& r) {
  double largest = 0;
  for (const auto& c : r.components()) largest = std::max(largest, geometry::area(c));
  return largest;
}

TEST(RegionComponentsAtMost, ProvenOnlyWhenEveryComponentIsSmall) {
  // 400 squares of 1e-7 m^2, 0.5 m apart: 4e-5 m^2 in all, each component far below 1e-6.
  std::vector<Ring> specks;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = 0.5 * i, y = 0.5 * j, h = std::sqrt(1e-7);
      specks.push_back(rect(x, y, x + h, y + h));
    }
  const Region spread = Region::union_of(specks);
  EXPECT_GT(spread.area(), 1e-6);
  EXPECT_LT(largest_component(spread), 1e-6);
  EXPECT_TRUE(spread.components_at_most(1e-6));
  EXPECT_FALSE(spread.components_at_most(1e-8));  // each speck is above that

  // Two slivers of 6e-7 m^2 that share an edge: one component of 1.2e-6 m^2.
  const Region joined = Region::union_of({rect(0, 0, 0.0006, 0.001), rect(0.0006, 0, 0.0012, 0.001)});
  ASSERT_EQ(joined.components().size(), 1u);
  EXPECT_FALSE(joined.components_at_most(1e-6));
  // The same two a grid step apart are two components of 6e-7 m^2, but their boxes nearly meet:
  // grouped by boxes that touch, they are not proven small (a safe "no").
  const Region apart = Region::union_of({rect(0, 0, 0.0006, 0.001), rect(0.0006005, 0, 0.0012, 0.001)});
  ASSERT_EQ(apart.components().size(), 2u);
  EXPECT_LT(largest_component(apart), 1e-6);
  // A frame whose outer square is 1 m^2 but whose area is 3.96e-7 m^2: small, proven with its hole.
  const Region frame = Region::from_polygon({rect(0, 0, 1, 1), {reversed(rect(1e-7, 1e-7, 1 - 1e-7, 1 - 1e-7))}});
  EXPECT_LT(frame.area(), 1e-6);
  EXPECT_TRUE(frame.components_at_most(1e-6));
  EXPECT_TRUE(Region().components_at_most(0.0));

  // The lattice room (tiled by its first subtraction) cut down to strips 0.1 mm wide at every
  // whole x, some of them cut by the holes: a strip crosses tile cuts, so its parts lie in
  // several tiles and are grouped to bound its area; the oracle is components().
  // (The cells reach past the room: cut along its wall, Clipper may keep zero-width bridges on
  // the wall that join the strips into one ring, which the bound then cannot split.)
  std::vector<Ring> cells;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) cells.push_back(rect(i + 1e-4, j == 0 ? -1 : j, i + 1, j == 29 ? 31 : j + 1));
  Region strips = lattice_room();
  strips.subtract(Region::from_ring(rect(1, 1, 1.01, 1.01)));  // a small first cut tiles the room
  ASSERT_GT(strips.tile_count(), 1u);
  strips.subtract(Region::union_of(cells));
  ASSERT_GT(strips.tile_count(), 1u);
  EXPECT_GT(strips.components().size(), 30u);
  const double largest = largest_component(strips);  // a whole strip, 3e-3 m^2
  EXPECT_NEAR(largest, 3e-3, 1e-9);
  EXPECT_TRUE(strips.components_at_most(largest * (1 + 1e-9)));
  EXPECT_FALSE(strips.components_at_most(0.5 * largest));
}

TEST(RegionSubtractAll, ManyOverlappingSquaresAtOnce) {
  Rng rng(5);
  for (bool tiled : {false, true}) {
    Region room = Region::from_polygon({rect(0, 0, 20, 20), {reversed(rect(8, 8, 12, 12))}});
    if (tiled) room = lattice_room();  // 900 m^2 with 400 holes, more than kTilingThreshold vertices
    struct Square {
      double x0, y0, x1, y1;
    };
    std::vector<Square> squares;
    std::vector<Region> views;
    for (int k = 0; k < 40; ++k) {
      const double x = 0.1 * std::floor(rng.uniform(0, 280)), y = 0.1 * std::floor(rng.uniform(0, 280));
      const double side = 0.1 * std::floor(rng.uniform(5, 40));
      squares.push_back({x, y, x + side, y + side});
      views.push_back(Region::from_ring(rect(x, y, x + side, y + side)));
    }
    std::vector<const Region*> all;
    for (const Region& v : views) all.push_back(&v);
    Region at_once = room, one_by_one = room;
    at_once.subtract_all(all);
    for (const Region& v : views) one_by_one.subtract(v);
    EXPECT_NEAR(at_once.area(), one_by_one.area(), 1e-9) << "tiled " << tiled;
    EXPECT_NEAR((at_once - one_by_one).area() + (one_by_one - at_once).area(), 0.0, 1e-9);
    const Region original = tiled ? lattice_room() : room;
    int inside = 0;
    for (double x = 0.05; x < 30; x += 0.1)
      for (double y = 0.05; y < 30; y += 0.1) {
        bool in = tiled ? original.locate({x, y}) == 1
                        : x < 20 && y < 20 && !(x > 8 && x < 12 && y > 8 && y < 12);
        for (const Square& q : squares)
          if (x > q.x0 && x < q.x1 && y > q.y0 && y < q.y1) in = false;
        EXPECT_EQ(at_once.locate({x, y}), in ? 1 : -1) << x << "," << y << " tiled " << tiled;
        inside += in;
      }
    EXPECT_GT(inside, 1000);
  }
  // Empty operands change nothing.
  Region r = Region::from_ring(rect(0, 0, 1, 1));
  const Region none;
  r.subtract_all({&none});
  EXPECT_DOUBLE_EQ(r.area(), 1.0);
  r.subtract_all({});
  EXPECT_DOUBLE_EQ(r.area(), 1.0);
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

// The lattice room tiled (a 0.1 m strip cut around its border), then cut by horizontal strips in
// the gaps between hole rows and one vertical strip between hole columns into bands whose areas
// are known by hand (the band's rectangle less 0.04 m^2 per hole in it). Oracle: those areas and
// which band a point lies in, from the coordinates alone.
TEST(RegionComponentsKeepingTiles, BandsOfTheLatticeRoomAreItsComponents) {
  Region r = lattice_room();
  r.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
  ASSERT_GT(r.tile_count(), 1u);
  const std::vector<double> cuts_y = {2.0 + 1.4 * 3, 2.0 + 1.4 * 8, 2.0 + 1.4 * 13};  // strips 0.2 m wide
  for (double y : cuts_y) r.subtract(Region::from_ring(rect(-1, y, 31, y + 0.2)));
  r.subtract(Region::from_ring(rect(14.95, -1, 15.15, 31)));
  // Band (row k, side s): y from ys[k] to ys[k + 1], x from xs[s] to xs[s + 1].
  const std::vector<double> ys = {0.1, cuts_y[0], cuts_y[0] + 0.2, cuts_y[1], cuts_y[1] + 0.2, cuts_y[2], cuts_y[2] + 0.2, 29.9};
  const std::vector<double> xs = {0.1, 14.95, 15.15, 29.9};
  auto label = [&](Point p) {  // -1 outside every band, else 2 k + s
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
        if (p.x >= 1.3 + 1.4 * i && p.x <= 1.5 + 1.4 * i && p.y >= 1.3 + 1.4 * j && p.y <= 1.5 + 1.4 * j) return -1;
    for (int k = 0; k < 4; ++k)
      for (int s = 0; s < 2; ++s)
        if (p.y > ys[2 * k] && p.y < ys[2 * k + 1] && p.x > xs[2 * s] && p.x < xs[2 * s + 1]) return 2 * k + s;
    return -1;
  };
  auto band_area = [&](int k, int s) {
    const double x0 = xs[2 * s], x1 = xs[2 * s + 1], y0 = ys[2 * k], y1 = ys[2 * k + 1];
    int holes = 0;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) holes += 1.3 + 1.4 * i > x0 && 1.5 + 1.4 * i < x1 && 1.3 + 1.4 * j > y0 && 1.5 + 1.4 * j < y1;
    return (x1 - x0) * (y1 - y0) - 0.04 * holes;
  };
  const double total = r.area();
  const std::size_t tiles = r.tile_count();
  std::vector<Region> parts = std::move(r).components_keeping_tiles();
  EXPECT_TRUE(r.empty());
  ASSERT_EQ(parts.size(), 8u);
  std::vector<int> label_of(parts.size(), -1);
  double sum = 0;
  std::size_t tiles_after = 0;
  for (std::size_t c = 0; c < parts.size(); ++c) {
    sum += parts[c].area();
    tiles_after += parts[c].tile_count();
    EXPECT_GT(parts[c].tile_count(), 1u) << c;  // the tiles are kept
    Rng rng(c + 1);
    const Point p = parts[c].random_interior_points(rng, 1)[0];
    label_of[c] = label(p);
    ASSERT_GE(label_of[c], 0) << p.x << "," << p.y;
    EXPECT_NEAR(parts[c].area(), band_area(label_of[c] / 2, label_of[c] % 2), 1e-9) << label_of[c];
  }
  EXPECT_NEAR(sum, total, 1e-9);
  EXPECT_GE(tiles_after, tiles);
  std::sort(label_of.begin(), label_of.end());
  EXPECT_EQ(std::unique(label_of.begin(), label_of.end()), label_of.end());  // each band once
  // Point membership: a point lies in the one component of its band, in none off the bands.
  Rng rng(17);
  for (int i = 0; i < 3000; ++i) {
    const Point p{rng.uniform(0, 30), rng.uniform(0, 30)};
    const int want = label(p);
    if (want < 0 && (p.x < 0.1 || p.x > 29.9 || p.y < 0.1 || p.y > 29.9)) continue;
    int inside = 0, where = -1;
    for (std::size_t c = 0; c < parts.size(); ++c)
      if (parts[c].locate(p) > 0) ++inside, where = static_cast<int>(c);
    if (want < 0) {
      EXPECT_EQ(inside, 0) << p.x << "," << p.y;
    } else {
      ASSERT_EQ(inside, 1) << p.x << "," << p.y;
      Rng again(where + 1);
      EXPECT_EQ(label(parts[where].random_interior_points(again, 1)[0]), want) << p.x << "," << p.y;
    }
  }
}

// Random cuts (squares, thin strips, frames that leave islands) in the tiled lattice room: after
// each, the components kept tiled have the areas of components() (the strictly simple union of
// the merged rings, another algorithm), and every interior point of one lies in it alone.
TEST(RegionComponentsKeepingTiles, MatchTheComponentsOfTheMergedRegion) {
  Region r = lattice_room();
  r.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
  ASSERT_GT(r.tile_count(), 1u);
  Rng rng(23);
  std::size_t most = 0;
  for (int step = 0; step < 60; ++step) {
    const double x = rng.uniform(0.5, 29), y = rng.uniform(0.5, 29);
    if (step % 3 == 0) {
      const bool across = rng.uniform01() < 0.5;
      const double length = rng.uniform(2, 20), width = rng.uniform(0.01, 0.3);
      r.subtract(Region::from_ring(across ? rect(x - length / 2, y, x + length / 2, y + width)
                                          : rect(x, y - length / 2, x + width, y + length / 2)));
    } else if (step % 3 == 1) {
      const double outer = rng.uniform(0.3, 2), inner = rng.uniform(0.05, 0.25) * outer;
      r.subtract(Region::from_polygon({rect(x - outer, y - outer, x + outer, y + outer),
                                       {reversed(rect(x - inner, y - inner, x + inner, y + inner))}}));
    } else {
      const double s = rng.uniform(0.2, 1.5);
      r.subtract(Region::from_ring(rect(x, y, x + s, y + s)));
    }
    std::vector<double> want;
    for (const auto& c : r.components()) want.push_back(geometry::area(c));
    const std::vector<Region> parts = Region(r).components_keeping_tiles();
    std::vector<double> got;
    for (const Region& c : parts) got.push_back(c.area());
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got.size(), want.size()) << "step " << step;
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << "step " << step;
    most = std::max(most, parts.size());
    for (std::size_t c = 0; c < parts.size(); ++c) {
      Rng draw(step * 100 + c);
      for (Point p : parts[c].random_interior_points(draw, 3)) {
        int inside = 0;
        for (const Region& other : parts) inside += other.locate(p) > 0;
        EXPECT_LE(inside, 1) << "step " << step;
        EXPECT_GE(parts[c].locate(p), 0) << "step " << step;
      }
    }
  }
  EXPECT_GT(most, 5u);  // the frames did leave islands
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

// Region::interiors_disjoint (greedy's private parts skip views that cannot cut them, issue 12
// §2). Oracle: rectangles on a 0.1 m lattice, whose interiors are disjoint iff their open
// intervals are, decided by the coordinates alone; contact (a shared edge or corner) must answer
// false, a positive gap true. Then rings inside holes, nesting and a tiled region by hand.
TEST(RegionInteriorsDisjoint, RectanglesByTheirCoordinates) {
  Rng rng(11);
  int disjoint = 0, touching = 0, overlapping = 0;
  for (int k = 0; k < 3000; ++k) {
    auto draw = [&] {
      const double x = std::floor(rng.uniform(0, 40)), y = std::floor(rng.uniform(0, 40));
      const double w = 1 + std::floor(rng.uniform(0, 12)), h = 1 + std::floor(rng.uniform(0, 12));
      return std::array<double, 4>{0.1 * x, 0.1 * y, 0.1 * (x + w), 0.1 * (y + h)};
    };
    const auto a = draw(), b = draw();
    const Region ra = Region::from_ring(rect(a[0], a[1], a[2], a[3]));
    const Region rb = Region::from_ring(rect(b[0], b[1], b[2], b[3]));
    const double eps = 1e-9;
    const bool apart = a[2] < b[0] - eps || b[2] < a[0] - eps || a[3] < b[1] - eps || b[3] < a[1] - eps;
    const bool open_overlap = a[2] > b[0] + eps && b[2] > a[0] + eps && a[3] > b[1] + eps && b[3] > a[1] + eps;
    const bool answer = ra.interiors_disjoint(rb);
    EXPECT_EQ(answer, rb.interiors_disjoint(ra));
    if (apart) {
      EXPECT_TRUE(answer) << k;
      ++disjoint;
    } else if (open_overlap) {
      EXPECT_FALSE(answer) << k;
      ++overlapping;
    } else {
      EXPECT_FALSE(answer) << "contact answers false, " << k;
      ++touching;
    }
  }
  EXPECT_GT(disjoint, 500);
  EXPECT_GT(touching, 50);
  EXPECT_GT(overlapping, 150);
}

TEST(RegionInteriorsDisjoint, HolesNestingAndTiles) {
  const Region frame = Region::from_polygon({rect(0, 0, 10, 10), {reversed(rect(3, 3, 7, 7))}});
  EXPECT_TRUE(frame.interiors_disjoint(Region::from_ring(rect(4, 4, 6, 6))));   // inside the hole
  EXPECT_FALSE(frame.interiors_disjoint(Region::from_ring(rect(3, 4, 6, 6))));  // touches the hole's edge
  EXPECT_FALSE(frame.interiors_disjoint(Region::from_ring(rect(1, 1, 2, 2))));  // inside the frame
  EXPECT_FALSE(Region::from_ring(rect(1, 1, 2, 2)).interiors_disjoint(frame));
  EXPECT_FALSE(frame.interiors_disjoint(Region::from_ring(rect(-1, -1, 11, 11))));  // contains it all
  EXPECT_FALSE(frame.interiors_disjoint(Region::from_ring(rect(2, 2, 8, 8))));      // spans the hole
  EXPECT_TRUE(frame.interiors_disjoint(Region::from_ring(rect(11, 0, 12, 10))));
  EXPECT_TRUE(frame.interiors_disjoint(Region()));
  // A triangle whose box meets the square's but which stays off it (the case a box test misses).
  const Region square = Region::from_ring(rect(0, 0, 1, 1));
  EXPECT_TRUE(square.interiors_disjoint(Region::from_ring({{2.5, 0}, {2.5, 2.5}, {0, 2.5}})));
  EXPECT_FALSE(square.interiors_disjoint(Region::from_ring({{2, 0}, {2, 2}, {0, 2}})));  // meets it at (1, 1)
  EXPECT_FALSE(square.interiors_disjoint(Region::from_ring({{0.9, 0}, {1.5, 1.5}, {0, 0.9}})));
  // Tiled: the lattice room (holes 0.2 m wide on a 1.4 m pitch) against small squares, some
  // inside its holes; the answer must be Clipper's (random coordinates never touch an edge).
  Region tiled = lattice_room();
  tiled.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
  ASSERT_GT(tiled.tile_count(), 1u);
  Rng rng(3);
  int yes = 0;
  for (int k = 0; k < 2000; ++k) {
    const double x = rng.uniform(0, 29), y = rng.uniform(0, 29), s = rng.uniform(0.01, 0.1);
    const Region q = Region::from_ring(rect(x, y, x + s, y + s));
    const bool answer = tiled.interiors_disjoint(q);
    EXPECT_EQ(answer, (tiled & q).area() == 0.0) << k;
    yes += answer;
  }
  const Region in_hole = Region::from_ring(rect(1.35, 1.35, 1.45, 1.45));
  EXPECT_EQ((tiled & in_hole).area(), 0.0);
  EXPECT_TRUE(tiled.interiors_disjoint(in_hole));
  EXPECT_GT(yes, 0);
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

Ring regular_polygon(Point centre, double radius, int n, double phase = 0) {
  Ring ring;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * M_PI * k / n;
    ring.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return ring;
}

// Region::subtract_near (greedy's private parts, issue 12 §2) against Region::subtract: the same
// set up to the rounding of new intersection points (1e-9 m^2 here, grid units are 1e-18 m^2). Oracles: areas known by hand (a square inside an annulus'
// hole, inside its solid part, inside a spiral that winds around it), and plain subtraction for
// squares across the annulus' rings and for random star-shaped views of 300 vertices.
TEST(RegionSubtractNear, SameSetAsSubtract) {
  const Region annulus =
      Region::from_polygon({regular_polygon({0, 0}, 50, 200), {reversed(regular_polygon({0, 0}, 10, 200, 0.01))}});
  Region in_hole = Region::from_ring(rect(0, 0, 1, 1));
  in_hole.subtract_near(annulus);
  EXPECT_DOUBLE_EQ(in_hole.area(), 1.0);
  Region in_solid = Region::from_ring(rect(20, 0, 21, 1));
  in_solid.subtract_near(annulus);
  EXPECT_TRUE(in_solid.empty());
  for (double x : {9.5, 49.6, -10.2}) {
    Region near = Region::from_ring(rect(x, 0.3, x + 0.8, 1.1)), plain = near;
    near.subtract_near(annulus);
    plain.subtract(annulus);
    EXPECT_NEAR(near.area(), plain.area(), 1e-9) << x;
    EXPECT_LT(plain.area(), 0.64) << x;
    EXPECT_NEAR((near - plain).area() + (plain - near).area(), 0.0, 1e-9) << x;
  }
  // A spiral arm of 400 vertices that winds once around the unit square at radius 5 to 6 and
  // overlaps itself nowhere: the square is outside it, so nothing is removed.
  Ring spiral;
  for (int k = 0; k <= 200; ++k) spiral.push_back({0.5 + (5 + k / 400.0) * std::cos(1.9 * M_PI * k / 200), 0.5 + (5 + k / 400.0) * std::sin(1.9 * M_PI * k / 200)});
  for (int k = 200; k >= 0; --k) spiral.push_back({0.5 + (5.3 + k / 400.0) * std::cos(1.9 * M_PI * k / 200), 0.5 + (5.3 + k / 400.0) * std::sin(1.9 * M_PI * k / 200)});
  Region square = Region::from_ring(rect(0, 0, 1, 1));
  square.subtract_near(Region::from_ring(spiral));
  EXPECT_DOUBLE_EQ(square.area(), 1.0);

  Rng rng(17);
  int cut = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Ring star;
    const Point c{rng.uniform(-5, 5), rng.uniform(-5, 5)};
    for (int k = 0; k < 300; ++k) {
      const double a = 2 * M_PI * k / 300, r = rng.uniform(2, 12);
      star.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    const Region view = Region::from_ring(star);
    const double x = rng.uniform(-12, 12), y = rng.uniform(-12, 12), s = rng.uniform(0.1, 3);
    Region near = Region::from_polygon({{{x, y}, {x + s, y + 0.2 * s}, {x + 0.7 * s, y + s}, {x - 0.1 * s, y + 0.6 * s}}, {}});
    Region plain = near;
    near.subtract_near(view);
    plain.subtract(view);
    EXPECT_NEAR(near.area(), plain.area(), 1e-9) << trial;
    EXPECT_NEAR((near - plain).area() + (plain - near).area(), 0.0, 1e-9) << trial;
    cut += plain.area() > 0 && plain.area() < (Region::from_polygon({{{x, y}, {x + s, y + 0.2 * s}, {x + 0.7 * s, y + s}, {x - 0.1 * s, y + 0.6 * s}}, {}})).area();
  }
  EXPECT_GT(cut, 30);  // enough squares straddle a view's boundary
  // A tiled region minus a large view: every tile windows the view to its own box.
  Region tiled = lattice_room(), plain_tiled = lattice_room();
  tiled.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
  plain_tiled.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
  ASSERT_GT(tiled.tile_count(), 1u);
  const Region big = Region::from_ring(regular_polygon({15, 15}, 11, 500));
  tiled.subtract_near(big);
  plain_tiled.subtract(big);
  EXPECT_NEAR(tiled.area(), plain_tiled.area(), 1e-9);
  EXPECT_NEAR((tiled - plain_tiled).area() + (plain_tiled - tiled).area(), 0.0, 1e-9);
}

}  // namespace
}  // namespace vigil::test

namespace vigil::test {
namespace {

// Region::intersect_near against Region::intersect (greedy's first gains): small views against a
// region with many holes, tiled and untiled; oracle: the plain intersection, up to rounding.
TEST(RegionIntersectNear, SameSetAsIntersect) {
  Rng rng(23);
  for (bool tiled : {false, true}) {
    Region room = lattice_room();
    if (tiled) room.subtract(Region::from_polygon({rect(-1, -1, 31, 31), {reversed(rect(0.1, 0.1, 29.9, 29.9))}}));
    else room = Region::from_polygon({rect(0, 0, 30, 30), {reversed(rect(4, 4, 5, 5)), reversed(rect(10, 3, 12, 20))}});
    ASSERT_EQ(room.tile_count() > 1, tiled);
    int partial = 0;
    for (int k = 0; k < 200; ++k) {
      const double x = rng.uniform(-2, 31), y = rng.uniform(-2, 31), r = rng.uniform(0.2, 4);
      Ring view;
      for (int v = 0; v < 24; ++v)
        view.push_back({x + r * std::cos(2 * M_PI * v / 24), y + rng.uniform(0.5, 1) * r * std::sin(2 * M_PI * v / 24)});
      const Region v = Region::from_ring(view);
      Region near = v, plain = v;
      near.intersect_near(room);
      plain.intersect(room);
      EXPECT_NEAR(near.area(), plain.area(), 1e-9) << k << " tiled " << tiled;
      EXPECT_NEAR((near - plain).area() + (plain - near).area(), 0.0, 1e-9) << k;
      partial += plain.area() > 0 && plain.area() < v.area();
    }
    EXPECT_GT(partial, 20);
  }
  Region r = Region::from_ring(rect(0, 0, 1, 1));
  EXPECT_TRUE(r.intersect_near(Region()).empty());
}

}  // namespace
}  // namespace vigil::test
