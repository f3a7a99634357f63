// CPP's primal convex partitions, the vertical trapezoidal decomposition above all (ALGORITHMS.md
// §3, the paper's "Seidel's algorithm [23]"): hand-counted trapezoids on small polygons with
// vertical edges, shared x-coordinates, a comb and a pinch, and a partition check whose oracle is
// exact rational arithmetic (CGAL::Exact_rational) with its own convex clipping, sharing no code
// with planners/cpp. Then CPP on that partition covers the shared maps exactly.
#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <cmath>

#include "geometry/map/map_source.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/cpp/partition.hpp"
#include "planners/registry.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/test_support.hpp"

namespace vigil::planners {
namespace {

using geometry::Point;
using geometry::PolygonWithHoles;
using geometry::Ring;
using Q = CGAL::Exact_rational;

constexpr double kInf = std::numeric_limits<double>::infinity();

// --- the oracle: exact rational geometry, written here -----------------------------------------
struct QPoint {
  Q x, y;
};
using QRing = std::vector<QPoint>;

QRing exact(const Ring& r) {
  QRing out;
  for (const Point& p : r) out.push_back({Q(p.x), Q(p.y)});
  return out;
}
Q cross(const QPoint& o, const QPoint& a, const QPoint& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
Q signed_area(const QRing& r) {
  Q twice = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& a = r[i];
    const auto& b = r[(i + 1) % r.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return twice / 2;
}
// Sutherland-Hodgman: `subject` (any simple ring, CCW) clipped by the convex CCW `window`. For a
// non-convex subject the result may hold zero-width bridges, but its signed area is exact.
QRing clip(QRing subject, const QRing& window) {
  for (std::size_t i = 0; i < window.size() && !subject.empty(); ++i) {
    const QPoint& a = window[i];
    const QPoint& b = window[(i + 1) % window.size()];
    QRing next;
    for (std::size_t j = 0; j < subject.size(); ++j) {
      const QPoint& p = subject[j];
      const QPoint& q = subject[(j + 1) % subject.size()];
      const Q fp = cross(a, b, p), fq = cross(a, b, q);
      if (fp >= 0) next.push_back(p);
      if ((fp > 0 && fq < 0) || (fp < 0 && fq > 0)) {
        const Q t = fp / (fp - fq);
        next.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
      }
    }
    subject = std::move(next);
  }
  return subject;
}
QRing ccw(QRing r) {
  if (signed_area(r) < 0) std::reverse(r.begin(), r.end());
  return r;
}
Q area_in_w(const QRing& piece, const std::vector<PolygonWithHoles>& w) {
  Q total = 0;
  for (const auto& polygon : w) {
    total += signed_area(clip(ccw(exact(polygon.outer)), piece));
    for (const Ring& h : polygon.holes) total -= signed_area(clip(ccw(exact(h)), piece));
  }
  return total;
}
Q area_of(const std::vector<PolygonWithHoles>& w) {
  Q total = 0;
  for (const auto& polygon : w) {
    total += CGAL::abs(signed_area(exact(polygon.outer)));
    for (const Ring& h : polygon.holes) total -= CGAL::abs(signed_area(exact(h)));
  }
  return total;
}
bool on_segment(const QPoint& a, const QPoint& b, const QPoint& p) {
  return cross(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
struct Box {
  double x0, y0, x1, y1;
};
Box box_of(const Ring& r) {
  Box b{kInf, kInf, -kInf, -kInf};
  for (const Point& p : r) b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)};
  return b;
}

// The partition properties, exactly on the pieces' own (double) vertices. `tolerance` bounds,
// relative to |W|, what the rounded corners may cost: 0 where every corner is exact.
// `strict`: every turn is a left turn (the trapezoid partitions drop collinear vertices; the
// merged triangulation keeps them).
void expect_partition(const std::vector<Ring>& pieces, const std::vector<PolygonWithHoles>& w, double tolerance,
                      const std::string& what, bool strict = true) {
  const Q w_area = area_of(w);
  const Q slack = Q(tolerance) * w_area;
  std::vector<QRing> q;
  Q sum = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    q.push_back(exact(pieces[i]));
    const QRing& r = q.back();
    ASSERT_GE(r.size(), 3u) << what << " piece " << i;
    // Strictly convex and counter-clockwise: every turn is a left turn, and every vertex is left
    // of or on every edge (which rules out a ring winding twice); no vertex twice.
    for (std::size_t k = 0; k < r.size(); ++k) {
      const QPoint& a = r[k];
      const QPoint& b = r[(k + 1) % r.size()];
      if (strict) {
        ASSERT_GT(cross(a, b, r[(k + 2) % r.size()]), 0) << what << " piece " << i << " vertex " << k;
      }
      for (const QPoint& c : r) ASSERT_GE(cross(a, b, c), 0) << what << " piece " << i << " edge " << k;
      for (std::size_t m = k + 1; m < r.size(); ++m) ASSERT_FALSE(a.x == r[m].x && a.y == r[m].y) << what << " piece " << i;
    }
    const Q a = signed_area(r);
    ASSERT_GT(a, 0) << what << " piece " << i;
    sum += a;
    // Inside W: the part of the piece in W is all of it.
    const Q inside = area_in_w(r, w);
    EXPECT_LE(CGAL::abs(a - inside), slack) << what << " piece " << i << " sticks out of W by " << CGAL::to_double(a - inside);
  }
  EXPECT_LE(CGAL::abs(sum - w_area), slack) << what << ": pieces sum to " << CGAL::to_double(sum) << ", |W| = " << CGAL::to_double(w_area);
  // Interior-disjoint: every pair's intersection has area 0 (up to the slack).
  std::vector<Box> boxes;
  for (const Ring& p : pieces) boxes.push_back(box_of(p));
  for (std::size_t i = 0; i < q.size(); ++i)
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      if (boxes[i].x1 <= boxes[j].x0 || boxes[j].x1 <= boxes[i].x0 || boxes[i].y1 <= boxes[j].y0 || boxes[j].y1 <= boxes[i].y0)
        continue;
      const Q overlap = signed_area(clip(q[i], q[j]));
      EXPECT_LE(overlap, slack) << what << " pieces " << i << " and " << j << " overlap by " << CGAL::to_double(overlap);
    }
  // Every vertex of W lies on the boundary of some piece.
  for (const auto& polygon : w) {
    std::vector<const Ring*> rings{&polygon.outer};
    for (const Ring& h : polygon.holes) rings.push_back(&h);
    for (const Ring* ring : rings)
      for (const Point& v : *ring) {
        const QPoint qv{Q(v.x), Q(v.y)};
        bool found = false;
        for (std::size_t i = 0; i < q.size() && !found; ++i) {
          const Box& b = boxes[i];
          if (v.x < b.x0 || v.x > b.x1 || v.y < b.y0 || v.y > b.y1) continue;
          for (std::size_t k = 0; k < q[i].size() && !found; ++k) found = on_segment(q[i][k], q[i][(k + 1) % q[i].size()], qv);
        }
        EXPECT_TRUE(found) << what << ": vertex (" << v.x << ", " << v.y << ") is on no piece's boundary";
      }
  }
}

std::vector<PolygonWithHoles> domain(const Ring& outer, const std::vector<Ring>& holes = {}) {
  PolygonWithHoles p{outer, {}};
  for (const Ring& h : holes) p.holes.push_back(test::reversed(h));  // holes given CCW, stored CW
  return {p};
}

std::size_t count(const std::vector<PolygonWithHoles>& w, Partition partition) { return convex_partition(w, partition).pieces.size(); }

// --- hand-counted decompositions --------------------------------------------------------------

TEST(PlannersTrapezoids, SquareIsOneTrapezoid) {
  const auto w = domain(test::rect(0, 0, 10, 10));
  const auto result = convex_partition(w, Partition::trapezoids);
  ASSERT_EQ(result.pieces.size(), 1u);
  // The left and right sides are vertical: the sweep's shear leaves a zero-width piece beside each.
  EXPECT_EQ(result.degenerate_dropped, 2u);
  expect_partition(result.pieces, w, 0, "square");
  EXPECT_EQ(count(w, Partition::trapezoids_merged), 1u);
}

// Walls from the hole's four corners: [0,4]x[0,10], [4,6]x[0,4], [4,6]x[6,10], [6,10]x[0,10].
TEST(PlannersTrapezoids, SquareWithSquareHoleIsFour) {
  const auto w = domain(test::rect(0, 0, 10, 10), {test::rect(4, 4, 6, 6)});
  const auto pieces = convex_partition(w, Partition::trapezoids).pieces;
  EXPECT_EQ(pieces.size(), 4u);
  expect_partition(pieces, w, 0, "square with hole");
  EXPECT_EQ(count(w, Partition::trapezoids_merged), 4u);  // no two unions are convex
}

// L shapes with vertical edges: the reflex vertex's one extension cuts each into two rectangles,
// whichever way the L opens (up-extension into the interior, or only a down-extension).
TEST(PlannersTrapezoids, VerticalEdges) {
  const auto l1 = domain({{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}});
  EXPECT_EQ(count(l1, Partition::trapezoids), 2u);
  expect_partition(convex_partition(l1, Partition::trapezoids).pieces, l1, 0, "L1");
  const auto l2 = domain({{0, 0}, {10, 0}, {10, 10}, {6, 10}, {6, 4}, {0, 4}});
  const auto pieces = convex_partition(l2, Partition::trapezoids).pieces;
  ASSERT_EQ(pieces.size(), 2u);
  expect_partition(pieces, l2, 0, "L2");
  // [0,6]x[0,4] and [6,10]x[0,10]: the wall is the down-extension of (6, 4).
  std::vector<double> areas;
  for (const auto& p : pieces) areas.push_back(geometry::signed_area(p));
  std::sort(areas.begin(), areas.end());
  EXPECT_EQ(areas, (std::vector<double>{24, 40}));
}

// Two diamonds stacked on x = 6 in a 12 x 12 square: vertices share x = 5, 6 and 7 across the
// two holes. Left of x = 5 one piece, right of x = 7 one, and each of the slabs [5,6], [6,7]
// three (below, between and above the diamonds): 8.
TEST(PlannersTrapezoids, VerticesSharingX) {
  const Ring d1{{6, 2}, {7, 3}, {6, 4}, {5, 3}}, d2{{6, 8}, {7, 9}, {6, 10}, {5, 9}};
  const auto w = domain(test::rect(0, 0, 12, 12), {d1, d2});
  const auto pieces = convex_partition(w, Partition::trapezoids).pieces;
  EXPECT_EQ(pieces.size(), 8u);
  expect_partition(pieces, w, 0, "diamonds");
  expect_partition(convex_partition(w, Partition::trapezoids_merged).pieces, w, 0, "diamonds merged");
}

// A comb of k = 4 teeth of width 1 on a 10 x 2 base: every tooth with the base below it is one
// rectangle, and so is every gap between teeth: 2k + 1 = 9.
TEST(PlannersTrapezoids, Comb) {
  Ring comb{{0, 0}, {10, 0}, {10, 2}};
  for (double x : {7.0, 5.0, 3.0, 1.0})
    for (const Point p : {Point{x + 1, 2}, Point{x + 1, 6}, Point{x, 6}, Point{x, 2}}) comb.push_back(p);
  comb.push_back({0, 2});
  const auto w = domain(comb);
  const auto pieces = convex_partition(w, Partition::trapezoids).pieces;
  EXPECT_EQ(pieces.size(), 9u);
  expect_partition(pieces, w, 0, "comb");
  EXPECT_EQ(count(w, Partition::trapezoids_merged), 9u);
}

// A triangular hole whose apex touches the outer ring's vertex (5, 0): the pinch vertex has four
// edges and no extension (inside the hole above, outside W below). Pieces: [0,4]x[0,10], the two
// triangles beside the apex, [4,6]x[3,10] and [6,10]x[0,10].
TEST(PlannersTrapezoids, HoleTouchingTheOuterRing) {
  const std::vector<PolygonWithHoles> w{{{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{5, 0}, {4, 3}, {6, 3}}}}};
  const auto pieces = convex_partition(w, Partition::trapezoids).pieces;
  EXPECT_EQ(pieces.size(), 5u);
  expect_partition(pieces, w, 0, "pinch");
}

// The same hole with its apex inside the outer ring's bottom edge (no vertex there): the sweep
// splits that edge at the apex, and the pieces are those of the pinch.
TEST(PlannersTrapezoids, HoleTouchingAnOuterEdge) {
  const std::vector<PolygonWithHoles> w{{test::rect(0, 0, 10, 10), {{{5, 0}, {4, 3}, {6, 3}}}}};
  const auto pieces = convex_partition(w, Partition::trapezoids).pieces;
  EXPECT_EQ(pieces.size(), 5u);
  expect_partition(pieces, w, 0, "T-touch");
}

// A convex hexagon with vertices at x = 0, 1, 3, 4: three trapezoids, merged back into one.
TEST(PlannersTrapezoids, MergedConvexPolygonIsOnePiece) {
  const auto w = domain({{0, 1}, {1, 0}, {3, 0}, {4, 1}, {3, 2}, {1, 2}});
  EXPECT_EQ(count(w, Partition::trapezoids), 3u);
  EXPECT_EQ(count(w, Partition::trapezoids_merged), 1u);
  expect_partition(convex_partition(w, Partition::trapezoids_merged).pieces, w, 0, "hexagon merged");
}

// Slopes whose corners are not representable: the pieces are still convex and disjoint, and the
// rounding of the corners costs at most a few ulps of area.
TEST(PlannersTrapezoids, RoundedCornersStayWithinABound) {
  const auto w = domain({{0, 0}, {7, 1}, {9, 5}, {3, 7}, {-1, 3}}, {{{2, 2}, {3, 4.1}, {1, 3.3}}, {{5, 2}, {7.3, 3}, {5.2, 4.7}}});
  for (Partition p : {Partition::trapezoids, Partition::trapezoids_merged})
    expect_partition(convex_partition(w, p).pieces, w, 1e-12, partition_name(p));
}

TEST(PlannersTrapezoids, NamesRoundTrip) {
  for (Partition p : {Partition::triangles, Partition::hertel_mehlhorn, Partition::trapezoids, Partition::trapezoids_merged})
    EXPECT_EQ(partition_from_name(partition_name(p)), p);
  EXPECT_FALSE(partition_from_name("seidel"));
}

TEST(PlannersTrapezoids, GeneratedOfficeIsPartitioned) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:office:1"), {0.05, 0});
  for (Partition p : {Partition::trapezoids, Partition::trapezoids_merged, Partition::hertel_mehlhorn})
    expect_partition(convex_partition(w.polygons, p).pieces, w.polygons, 1e-12, partition_name(p), p != Partition::hertel_mehlhorn);
  // An axis-parallel office: two trapezoids beside one wall never have the same y-range, so no
  // union is convex and merging changes nothing.
  EXPECT_LE(count(w.polygons, Partition::trapezoids_merged), count(w.polygons, Partition::trapezoids));
}

// --- CPP on the trapezoids, on the shared maps --------------------------------------------------

geometry::Workspace shared_workspace(const std::filesystem::path& file) {
  return geometry::make_workspace(geometry::resolve_map(file.string()), {0.05, 0});
}

void expect_cpp_complete(const geometry::Workspace& w, double d, const std::string& partition) {
  const geometry::VisibilityIndex index(w.polygons);
  const geometry::RangeModel range{d, 24};
  PlanResult result;
  ASSERT_NO_THROW(result = plan_guards("cpp", {w, index, range, {{"partition", partition}}, 0})) << w.name << " d=" << d;
  const auto report = geometry::verify_coverage(w, index, result.placement.guards, range);
  EXPECT_TRUE(report.complete()) << w.name << " " << partition << " d=" << d << " uncovered " << report.uncovered_area;
  EXPECT_EQ(result.placement.stats["planner"]["partition"], partition);
  EXPECT_EQ(result.placement.stats["planner"]["unplaceable_pieces"], 0);
}

TEST(PlannersTrapezoids, SharedMapsPartitionAndCoverage) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const std::string name : {"dense.txt", "potholes.txt"}) {
    const auto w = shared_workspace(shared / "maps" / name);
    expect_partition(convex_partition(w.polygons, Partition::trapezoids).pieces, w.polygons, 1e-12, name);
    expect_partition(convex_partition(w.polygons, Partition::trapezoids_merged).pieces, w.polygons, 1e-12, name + " merged");
    // Merging never adds a piece; on dense's slanted walls it removes some (on potholes it only
    // absorbs the zero-area pieces, which the unmerged partition drops anyway).
    if (name == "dense.txt") {
      EXPECT_LT(count(w.polygons, Partition::trapezoids_merged), count(w.polygons, Partition::trapezoids));
    } else {
      EXPECT_LE(count(w.polygons, Partition::trapezoids_merged), count(w.polygons, Partition::trapezoids));
    }
    for (double d : {kInf, 4.0, 2.0}) expect_cpp_complete(w, d, "trapezoids");
    expect_cpp_complete(w, 2.0, "trapezoids_merged");
  }
}

TEST(PlannersTrapezoids, IronHarvestCoverage) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const std::string name : {"pol01_smoothed.txt", "rus02_smoothed.txt"}) {
    const auto w = shared_workspace(shared / "maps/ironharvest" / name);
    for (double d : {kInf, 5.0}) expect_cpp_complete(w, d, "trapezoids");
  }
}

}  // namespace
}  // namespace vigil::planners
