// Guard-to-guard shortest paths in W (distance/guard_distances.hpp, ALGORITHMS.md §7) against an
// independent brute force: a visibility graph over every vertex of W plus the guards, built with
// a midpoint-splitting segment oracle (no triangulation, no pruning), closed by Floyd-Warshall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/random.hpp"
#include "distance/guard_distances.hpp"
#include "distance/tour.hpp"
#include "distance/tour_check.hpp"
#include "geometry/errors.hpp"
#include "geometry/visibility/visibility.hpp"
#include "geometry_fixtures.hpp"

namespace vigil::test {
namespace {

using distance::GuardDistances;

// The same oracle as distance_walk_test.cpp (kept local: each test file is its own executable).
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

std::vector<std::vector<double>> floyd_warshall(const geometry::Workspace& w, const std::vector<Point>& guards) {
  std::vector<Point> nodes = guards;
  for (const auto& polygon : w.polygons) {
    nodes.insert(nodes.end(), polygon.outer.begin(), polygon.outer.end());
    for (const Ring& h : polygon.holes) nodes.insert(nodes.end(), h.begin(), h.end());
  }
  const std::size_t n = nodes.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i == j || oracle_segment_in(w, nodes[i], nodes[j])) d[i][j] = geometry::distance(nodes[i], nodes[j]);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  d.resize(guards.size());
  for (auto& row : d) row.resize(guards.size());
  return d;
}

std::vector<Point> random_points(const geometry::Workspace& w, int count, std::uint64_t seed) {
  Rng rng(seed);
  const auto box = w.region.bbox();
  std::vector<Point> out;
  while (static_cast<int>(out.size()) < count) {
    const Point p{rng.uniform(box.xmin, box.xmax), rng.uniform(box.ymin, box.ymax)};
    if (w.region.locate(p) >= 0) out.push_back(p);
  }
  return out;
}

// The path polyline starts and ends at the guards, every leg lies in W (walk and sampled points),
// and its length is the matrix entry.
void expect_valid_path(const geometry::Workspace& w, const GuardDistances& gd, int i, int j) {
  const auto path = gd.path(i, j);
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), gd.guards()[i]);
  EXPECT_EQ(path.back(), gd.guards()[j]);
  for (std::size_t k = 1; k < path.size(); ++k) {
    EXPECT_TRUE(gd.walker().contains(path[k - 1], path[k]));
    for (double t : {0.25, 0.5, 0.75}) EXPECT_GE(w.region.locate(path[k - 1] + t * (path[k] - path[k - 1])), 0);
  }
  EXPECT_NEAR(distance::polyline_length(path), gd(i, j), 1e-9 * (1 + gd(i, j)));
}

struct Case {
  geometry::Workspace workspace;
  std::vector<Point> guards;
};

void check_against_brute_force(const Case& c, bool pruning) {
  const geometry::VisibilityIndex index(c.workspace.polygons);
  const GuardDistances gd(index.mesh(), c.guards, {pruning});
  const auto expected = floyd_warshall(c.workspace, c.guards);
  const int n = static_cast<int>(c.guards.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      ASSERT_NEAR(gd(i, j), expected[i][j], 1e-9) << "guards " << i << ", " << j;
      if (i != j) expect_valid_path(c.workspace, gd, i, j);
    }
}

Case maze_case() {
  // Obstacles of several shapes, a notched border, guards random plus on vertices and on walls.
  Case c{workspace_of({{0, 0}, {12, 0}, {12, 10}, {6, 10}, {6, 8}, {5, 8}, {5, 10}, {0, 10}},
                      {rect(1, 1, 3, 6), rect(4, 2, 9, 3), {{7, 5}, {10, 6}, {8, 8}}, rect(3, 7, 4, 9)}),
         {}};
  c.guards = random_points(c.workspace, 25, 3);
  for (Point p : std::vector<Point>{{1, 1}, {3, 6}, {9, 3}, {10, 6}, {5, 8}, {12, 10}}) c.guards.push_back(p);  // vertices
  for (Point p : std::vector<Point>{{2, 6}, {6.5, 2}, {9, 7}, {5.5, 8}, {0, 5}}) c.guards.push_back(p);   // walls
  return c;
}

TEST(GuardDistances, MatchesFloydWarshallWithPruning) { check_against_brute_force(maze_case(), true); }
TEST(GuardDistances, MatchesFloydWarshallWithoutPruning) { check_against_brute_force(maze_case(), false); }

TEST(GuardDistances, MatchesFloydWarshallOnComb) {
  // A comb: narrow teeth force long detours with many bends.
  Ring border{{0, 0}, {10, 0}, {10, 6}};
  for (int k = 4; k >= 0; --k) {
    const double x = 2.0 * k;
    border.push_back({x + 1.5, 6});
    border.push_back({x + 1.5, 1});
    border.push_back({x + 0.5, 1});
    border.push_back({x + 0.5, 6});
  }
  border.push_back({0, 6});
  Case c{workspace_of(border), {}};
  c.guards = random_points(c.workspace, 20, 5);
  check_against_brute_force(c, true);
}

TEST(GuardDistances, AroundThePillar) {
  // Room [0,10]x[0,4] with a pillar [4,6]x[1,3]; hand-computed lengths.
  const auto w = workspace_of(rect(0, 0, 10, 4), {rect(4, 1, 6, 3)});
  const geometry::VisibilityIndex index(w.polygons);
  const GuardDistances gd(index.mesh(), {{2, 2}, {8, 2}, {4, 3}, {5, 3}, {5, 1}, {2, 3.5}});
  EXPECT_NEAR(gd(0, 1), 2 * std::sqrt(5.0) + 2, 1e-12);  // around a pair of corners
  EXPECT_NEAR(gd(2, 1), 2 + std::sqrt(5.0), 1e-12);      // from a corner (a vertex guard)
  EXPECT_NEAR(gd(3, 0), 1 + std::sqrt(5.0), 1e-12);      // from the middle of a wall
  EXPECT_NEAR(gd(4, 3), 4, 1e-12);                        // bottom wall to top wall
  EXPECT_NEAR(gd(5, 3), std::hypot(3, 0.5), 1e-12);       // in sight
  const auto path = gd.path(0, 1);
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[1].x, 4);
  EXPECT_EQ(path[2].x, 6);
  EXPECT_EQ(path[1].y, path[2].y);
}

TEST(GuardDistances, RejectsGuardOutsideAndDisconnectedParts) {
  const auto w = workspace_of(rect(0, 0, 10, 4), {rect(4, 1, 6, 3)});
  const geometry::VisibilityIndex index(w.polygons);
  EXPECT_THROW(GuardDistances(index.mesh(), {{1, 1}, {5, 2}}), geometry::OutsideWorkspace);
  EXPECT_THROW(GuardDistances(index.mesh(), {{1, 1}, {11, 2}}), geometry::OutsideWorkspace);
  // Two rooms: no finite distance, no tour.
  geometry::Workspace two = workspace_of(rect(0, 0, 2, 2));
  const auto other = workspace_of(rect(5, 0, 7, 2));
  two.polygons.push_back(other.polygons.front());
  const geometry::VisibilityIndex both(two.polygons);
  const GuardDistances gd(both.mesh(), {{1, 1}, {6, 1}, {1.5, 1.5}, {6.5, 0.5}});
  EXPECT_TRUE(std::isinf(gd(0, 1)));
  EXPECT_NEAR(gd(0, 2), std::sqrt(0.5), 1e-12);
  EXPECT_TRUE(gd.path(0, 1).empty());
  EXPECT_THROW(distance::inspection_tour(gd), distance::DisconnectedWorkspace);
}

// The closed tour: visits each guard once, legs in W and joined, length as reported.
void expect_valid_tour(const geometry::Workspace& w, const GuardDistances& gd, const distance::InspectionTour& tour) {
  const int n = gd.size();
  ASSERT_TRUE(tsp::is_permutation_of(tour.order, n));
  ASSERT_GE(tour.path.size(), 2u);
  EXPECT_EQ(tour.path.front(), tour.path.back());
  EXPECT_EQ(tour.path.front(), gd.guards()[tour.order.front()]);
  for (std::size_t k = 1; k < tour.path.size(); ++k) {
    EXPECT_TRUE(gd.walker().contains(tour.path[k - 1], tour.path[k]));
    for (double t : {0.1, 0.5, 0.9})
      EXPECT_GE(w.region.locate(tour.path[k - 1] + t * (tour.path[k] - tour.path[k - 1])), 0);
  }
  // The guards appear along the path in tour order.
  std::size_t at = 0;
  for (int g : tour.order) {
    while (at < tour.path.size() && !(tour.path[at] == gd.guards()[g])) ++at;
    EXPECT_LT(at, tour.path.size()) << "guard " << g << " not on the path in order";
  }
  EXPECT_DOUBLE_EQ(tour.length, distance::polyline_length(tour.path));
  double legs = 0;
  for (int k = 0; k < n; ++k) legs += gd(tour.order[k], tour.order[(k + 1) % n]);
  EXPECT_NEAR(tour.length, legs, 1e-9 * (1 + legs));
  EXPECT_LE(tour.lower_bound, tour.length + 1e-9);
}

TEST(InspectionTour, OneAndTwoGuards) {
  const auto w = workspace_of(rect(0, 0, 10, 4), {rect(4, 1, 6, 3)});
  const geometry::VisibilityIndex index(w.polygons);
  const GuardDistances one(index.mesh(), {{2, 2}});
  const auto t1 = distance::inspection_tour(one);
  EXPECT_EQ(t1.order, std::vector<int>{0});
  EXPECT_EQ(t1.length, 0);
  const GuardDistances two(index.mesh(), {{2, 2}, {8, 2}});
  const auto t2 = distance::inspection_tour(two);
  EXPECT_NEAR(t2.length, 2 * (2 * std::sqrt(5.0) + 2), 1e-12);
  expect_valid_tour(w, two, t2);
  EXPECT_EQ(t2.path.size(), 7u);  // there and back around the pillar
}

// The raw-map tour check cuts the path into one leg per guard, also where guards share a
// position (CPP places such duplicates: the path does not repeat the point, and the cut used to
// wait for it, so the rest of the tour became one leg: 283 legs for 59,813 guards on 2p04).
TEST(TourCheckIn, CountsOneLegPerGuardWithDuplicatePositions) {
  const auto w = workspace_of(rect(0, 0, 10, 4), {rect(4, 1, 6, 3)});
  const geometry::VisibilityIndex index(w.polygons);
  // Four guards, the second and the last at the first one's position; the tour goes round the
  // pillar by its corners.
  const std::vector<Point> guards{{2, 2}, {2, 2}, {8, 2}, {2, 2}};
  const std::vector<int> order{0, 1, 2, 3};
  const std::vector<Point> path{{2, 2}, {4, 1}, {6, 1}, {8, 2}, {6, 3}, {4, 3}, {2, 2}};
  const auto check = distance::check_tour_in(w, index.mesh(), path, guards, order);
  EXPECT_EQ(check.legs, 4u);  // 0-1 (empty), 1-2, 2-3, 3-0 (empty)
  EXPECT_TRUE(check.valid());
  // The same with the way back through the pillar: one leg outside, 2 m of it in the pillar.
  const std::vector<Point> through{{2, 2}, {4, 1}, {6, 1}, {8, 2}, {2, 2}};
  const auto bad = distance::check_tour_in(w, index.mesh(), through, guards, order);
  EXPECT_EQ(bad.legs, 4u);
  EXPECT_EQ(bad.legs_outside, 1u);
  EXPECT_NEAR(bad.length_outside, 2.0, 1e-6);
  // All guards at one point: every leg is empty.
  const std::vector<Point> same{{2, 2}, {2, 2}, {2, 2}};
  const auto one = distance::check_tour_in(w, index.mesh(), std::vector<Point>{{2, 2}, {2, 2}}, same, {0, 1, 2});
  EXPECT_EQ(one.legs, 3u);
  EXPECT_TRUE(one.valid());
}

TEST(InspectionTour, ManyGuardsOnMaze) {
  const Case c = maze_case();
  const geometry::VisibilityIndex index(c.workspace.polygons);
  const GuardDistances gd(index.mesh(), c.guards);
  tsp::LkOptions options;
  options.seed = 3;
  const auto tour = distance::inspection_tour(gd, options);
  expect_valid_tour(c.workspace, gd, tour);
  EXPECT_GT(tour.lower_bound, 0.8 * tour.length);
}

TEST(InspectionTour, SmallCountsUseHeldKarp) {
  const Case c = maze_case();
  const geometry::VisibilityIndex index(c.workspace.polygons);
  const std::vector<Point> guards(c.guards.begin(), c.guards.begin() + 8);
  const GuardDistances gd(index.mesh(), guards);
  const auto tour = distance::inspection_tour(gd);
  expect_valid_tour(c.workspace, gd, tour);
  EXPECT_TRUE(tour.exact);
  // Optimal for millimetre costs: no other order beats it by more than the rounding.
  std::vector<int> order(8);
  for (int k = 0; k < 8; ++k) order[k] = k;
  double best = std::numeric_limits<double>::infinity();
  do {
    double len = 0;
    for (int k = 0; k < 8; ++k) len += gd(order[k], order[(k + 1) % 8]);
    best = std::min(best, len);
  } while (std::next_permutation(order.begin() + 1, order.end()));
  EXPECT_NEAR(tour.length, best, 8 * 0.0005 + 1e-9);
}

}  // namespace
}  // namespace vigil::test
