// The exact segment-in-W walk (distance/segment_walk.hpp) on the degenerate cases of
// ALGORITHMS.md §1 (W closed: grazing vertices and running along walls are lines of sight), and
// against an independent oracle that splits the segment at every wall contact and locates the
// pieces' midpoints.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/random.hpp"
#include "distance/segment_walk.hpp"
#include "geometry/visibility/visibility.hpp"
#include "geometry_fixtures.hpp"

namespace vigil::test {
namespace {

using distance::SegmentWalker;

// Oracle: ab is in closed W iff a, b and the midpoint of every piece between consecutive wall
// contacts (vertices on ab, crossings of ab with walls) are in closed W. Exact point location,
// floating-point contact parameters: only used on fixtures with small integer coordinates.
bool oracle_segment_in(const geometry::Workspace& w, Point a, Point b) {
  auto inside = [&](Point p) {
    for (const auto& polygon : w.polygons)
      if (geometry::locate_in_polygon(polygon, p) >= 0) return true;
    return false;
  };
  if (!inside(a) || !inside(b)) return false;
  std::vector<double> ts{0.0, 1.0};
  const Point d = b - a;
  auto add_ring = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point p = r[i], q = r[(i + 1) % r.size()];
      const Point e = q - p;
      const double denom = geometry::cross(d, e);
      if (denom != 0) {
        const double t = geometry::cross(p - a, e) / denom, s = geometry::cross(p - a, d) / denom;
        if (t > 0 && t < 1 && s >= -1e-12 && s <= 1 + 1e-12) ts.push_back(t);
      }
      if (geometry::orientation(a, b, p) == 0) {
        const double t = geometry::dot(p - a, d) / geometry::dot(d, d);
        if (t > 0 && t < 1) ts.push_back(t);
      }
    }
  };
  for (const auto& polygon : w.polygons) {
    add_ring(polygon.outer);
    for (const Ring& h : polygon.holes) add_ring(h);
  }
  std::sort(ts.begin(), ts.end());
  for (std::size_t k = 1; k < ts.size(); ++k) {
    if (ts[k] - ts[k - 1] < 1e-12) continue;
    const double t = 0.5 * (ts[k] + ts[k - 1]);
    if (!inside(a + t * d)) return false;
  }
  return true;
}

struct Room {
  geometry::Workspace workspace;
  geometry::VisibilityIndex index;
  SegmentWalker walker;
  explicit Room(geometry::Workspace w)
      : workspace(std::move(w)), index(workspace.polygons), walker(index.mesh()) {}
  bool in(Point a, Point b) const { return walker.contains(a, b); }
};

// 10 x 10 square with a pillar [4,6]^2.
Room pillar_room() { return Room(workspace_of(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)})); }

TEST(SegmentWalk, PillarBlocksAndGrazes) {
  const Room room = pillar_room();
  EXPECT_FALSE(room.in({1, 1}, {9, 9}));     // through the pillar
  EXPECT_TRUE(room.in({4, 0}, {4, 10}));     // along the pillar's left wall
  EXPECT_TRUE(room.in({0, 2}, {8, 10}));     // grazes the corner (4, 6)
  EXPECT_TRUE(room.in({8, 10}, {0, 2}));     // same, reversed
  EXPECT_FALSE(room.in({4, 4}, {6, 6}));     // diagonal of the pillar, corner to corner
  EXPECT_TRUE(room.in({4, 4}, {6, 4}));      // one wall, vertex to vertex
  EXPECT_TRUE(room.in({4, 4}, {0, 0}));      // from a corner outward
  EXPECT_TRUE(room.in({0, 0}, {10, 0}));     // along the border
  EXPECT_TRUE(room.in({0, 0}, {0, 10}));
  EXPECT_TRUE(room.in({0, 0}, {10, 10}) == false);
  EXPECT_TRUE(room.in({4, 5}, {0, 5}));      // from a wall point outward
  EXPECT_FALSE(room.in({4, 5}, {6, 5}));     // from a wall point into the pillar and across
  EXPECT_FALSE(room.in({4, 5}, {5, 5}));     // ends inside the pillar
  EXPECT_TRUE(room.in({2, 4}, {8, 4}));      // through both corners along the bottom wall
  EXPECT_TRUE(room.in({3, 3}, {3, 3}));      // a point of W
  EXPECT_FALSE(room.in({5, 5}, {5, 5}));     // a point outside W
  EXPECT_FALSE(room.in({1, 1}, {11, 1}));    // leaves through the border
  EXPECT_FALSE(room.in({-1, 5}, {1, 5}));    // starts outside
  EXPECT_TRUE(room.in({10, 10}, {6, 6}));    // border corner to pillar corner
  EXPECT_TRUE(room.in({4, 6}, {6, 6}));      // top wall of the pillar
  EXPECT_TRUE(room.in({5, 6}, {5, 10}));     // wall midpoint straight up
}

TEST(SegmentWalk, ThroughAGap) {
  // Two obstacles [1,4]x[4,6] and [6,9]x[4,6] leave a gap x in [4,6].
  const Room room(workspace_of(rect(0, 0, 10, 10), {rect(1, 4, 4, 6), rect(6, 4, 9, 6)}));
  EXPECT_TRUE(room.in({5, 0}, {5, 10}));
  EXPECT_TRUE(room.in({3, 0}, {7, 10}));
  EXPECT_TRUE(room.in({2, 2}, {8, 8}));    // touches (4,4) and (6,6), the gap's corners
  EXPECT_TRUE(room.in({4, 6}, {6, 4}));    // the other diagonal of the gap
  EXPECT_TRUE(room.in({4, 4}, {4, 6}));    // along the left obstacle's wall
  EXPECT_FALSE(room.in({0, 5}, {10, 5}));  // across both obstacles
  EXPECT_FALSE(room.in({1, 3}, {9, 7}));   // clips the left obstacle
  EXPECT_FALSE(room.in({0, 0}, {4.5, 10}));  // line x = 0.45 y meets [1,4]x[4,6] at y in (4, 6)
}

TEST(SegmentWalk, ConvenienceFunctionAgrees) {
  const Room room = pillar_room();
  EXPECT_TRUE(distance::segment_in_workspace(room.index.mesh(), {0, 2}, {8, 10}));
  EXPECT_FALSE(distance::segment_in_workspace(room.index.mesh(), {1, 1}, {9, 9}));
}

TEST(SegmentWalk, MatchesOracleOnGridSegments) {
  // Rectilinear and diagonal obstacles with half-integer vertices; endpoints on the same grid make
  // grazing, along-wall and vertex-to-vertex segments frequent.
  const Ring triangle{{2, 6}, {4, 8}, {2, 8}};
  const Room room(workspace_of({{0, 0}, {10, 0}, {10, 10}, {5, 10}, {5, 9}, {0, 9}},
                               {rect(1, 1, 3, 3), rect(4, 2, 6, 5), rect(7, 5.5, 9, 8.5), triangle,
                                {{6, 6}, {6.5, 7}, {6, 8}, {5.5, 7}}}));
  Rng rng(7);
  auto grid_point = [&] {
    return Point{0.5 * static_cast<double>(rng.below(21)), 0.5 * static_cast<double>(rng.below(21))};
  };
  int inside = 0, total = 0, disagreements = 0;
  for (int k = 0; k < 40000; ++k) {
    const Point a = grid_point(), b = grid_point();
    const bool expected = oracle_segment_in(room.workspace, a, b);
    const bool got = room.in(a, b);
    if (expected != got && ++disagreements <= 10)
      ADD_FAILURE() << "(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << "): oracle " << expected
                    << ", walk " << got;
    inside += expected;
    ++total;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(inside, total / 10);  // the sample exercises both answers
  EXPECT_LT(inside, total - total / 10);
}

TEST(SegmentWalk, MatchesOracleOnRandomSegments) {
  const Room room(workspace_of(rect(0, 0, 20, 12), {rect(2, 2, 5, 4), rect(8, 1, 9, 10), {{12, 3}, {17, 5}, {13, 9}}}));
  Rng rng(11);
  int disagreements = 0;
  for (int k = 0; k < 20000; ++k) {
    const Point a{rng.uniform(-1, 21), rng.uniform(-1, 13)}, b{rng.uniform(-1, 21), rng.uniform(-1, 13)};
    if (oracle_segment_in(room.workspace, a, b) != room.in(a, b)) ++disagreements;
  }
  EXPECT_EQ(disagreements, 0);
}

}  // namespace
}  // namespace vigil::test
