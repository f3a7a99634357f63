// The sparse inspection tour (GuardDistances without a matrix, distance/tour.hpp) against the
// dense one and against an independent brute force: a visibility graph over every vertex of W
// plus the guards, built with a midpoint-splitting segment oracle (no triangulation, no roadmap),
// closed by Floyd-Warshall. Sparse mode is forced on small maps; no test is timed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/random.hpp"
#include "distance/guard_distances.hpp"
#include "distance/tour.hpp"
#include "geometry/visibility/visibility.hpp"
#include "geometry_fixtures.hpp"

namespace vigil::test {
namespace {

using distance::DistanceStorage;
using distance::GuardDistances;

// The same oracle as distance_paths_test.cpp (kept local: each test file is its own executable).
// ab is in closed W iff a, b and the midpoint of every piece between consecutive wall contacts
// are in closed W. Floating-point contact parameters: fixtures with small integer coordinates.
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
      if (i == j || oracle_segment_in(w, nodes[i], nodes[j])) d[i][j] = std::hypot(nodes[i].x - nodes[j].x, nodes[i].y - nodes[j].y);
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

struct Case {
  geometry::Workspace workspace;
  std::vector<Point> guards;
};

Case maze_case(int guards, std::uint64_t seed) {
  Case c{workspace_of({{0, 0}, {12, 0}, {12, 10}, {6, 10}, {6, 8}, {5, 8}, {5, 10}, {0, 10}},
                      {rect(1, 1, 3, 6), rect(4, 2, 9, 3), {{7, 5}, {10, 6}, {8, 8}}, rect(3, 7, 4, 9)}),
         {}};
  c.guards = random_points(c.workspace, guards, seed);
  for (Point p : std::vector<Point>{{1, 1}, {3, 6}, {9, 3}, {10, 6}, {5, 8}, {12, 10}}) c.guards.push_back(p);  // vertices
  for (Point p : std::vector<Point>{{2, 6}, {6.5, 2}, {9, 7}, {5.5, 8}, {0, 5}}) c.guards.push_back(p);   // walls
  return c;
}

Case comb_case(int guards, std::uint64_t seed) {
  // Narrow teeth: shortest paths far longer than the straight line, so the Euclidean nearest
  // guards are often not the nearest by path.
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
  c.guards = random_points(c.workspace, guards, seed);
  return c;
}

// Tour checks that share no code with distance/: each leg of the path against the oracle, every
// guard once and in order along the path, the length re-summed with hypot, and the length against
// the Floyd-Warshall legs (each leg a shortest path: the sum of the oracle's distances).
void expect_valid_tour(const Case& c, const std::vector<std::vector<double>>& oracle, const distance::InspectionTour& tour) {
  const int n = static_cast<int>(c.guards.size());
  std::vector<int> sorted = tour.order;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < n; ++k) ASSERT_EQ(sorted[k], k) << "not a permutation";
  ASSERT_GE(tour.path.size(), 2u);
  EXPECT_EQ(tour.path.front(), tour.path.back());
  double resummed = 0;
  for (std::size_t k = 1; k < tour.path.size(); ++k) {
    EXPECT_TRUE(oracle_segment_in(c.workspace, tour.path[k - 1], tour.path[k])) << "segment " << k - 1;
    resummed += std::hypot(tour.path[k].x - tour.path[k - 1].x, tour.path[k].y - tour.path[k - 1].y);
  }
  std::size_t at = 0;
  for (int g : tour.order) {
    while (at < tour.path.size() && !(tour.path[at] == c.guards[g])) ++at;
    EXPECT_LT(at, tour.path.size()) << "guard " << g << " not on the path in order";
  }
  EXPECT_NEAR(tour.length, resummed, 1e-9 * (1 + resummed));
  double legs = 0;
  for (int k = 0; k < n; ++k) legs += oracle[tour.order[k]][tour.order[(k + 1) % n]];
  EXPECT_NEAR(tour.length, legs, 1e-9 * (1 + legs));
  EXPECT_LE(tour.lower_bound, tour.length);
}

void check_sparse_against_dense(const Case& c, std::uint64_t seed) {
  const geometry::VisibilityIndex index(c.workspace.polygons);
  const GuardDistances dense(index.mesh(), c.guards);
  const GuardDistances sparse(index.mesh(), c.guards, {}, DistanceStorage::on_demand);
  EXPECT_TRUE(dense.dense());
  EXPECT_FALSE(sparse.dense());
  EXPECT_EQ(sparse.matrix().size(), 0);  // no matrix in sparse mode
  const auto oracle = floyd_warshall(c.workspace, c.guards);
  const int n = static_cast<int>(c.guards.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // Same formula, same order of operations: equal to the matrix bit for bit.
      ASSERT_EQ(sparse.distance(i, j), dense.matrix()(i, j)) << "guards " << i << ", " << j;
      ASSERT_EQ(sparse(i, j), dense(i, j));
      ASSERT_NEAR(sparse.distance(i, j), oracle[i][j], 1e-9) << "guards " << i << ", " << j;
    }
  tsp::LkOptions options;
  options.seed = seed;
  const auto dense_tour = distance::inspection_tour(dense, options);
  const auto sparse_tour = distance::inspection_tour(sparse, options);
  expect_valid_tour(c, oracle, dense_tour);
  expect_valid_tour(c, oracle, sparse_tour);
  EXPECT_EQ(distance::check_tour(sparse, sparse_tour), "");
  EXPECT_EQ(sparse_tour.lower_bound_kind, "euclidean_one_tree");
  EXPECT_EQ(dense_tour.lower_bound_kind, "shortest_path_one_tree");
  // The Euclidean bound is below every tour, the dense path's best included.
  EXPECT_GT(sparse_tour.lower_bound, 0);
  EXPECT_LE(sparse_tour.lower_bound, dense_tour.length);
  EXPECT_LE(sparse_tour.lower_bound, sparse_tour.length);
  // Below the straight-line length of the dense tour's order too (an independent Euclidean tour).
  double straight = 0;
  for (int k = 0; k < n; ++k) {
    const Point a = c.guards[dense_tour.order[k]], b = c.guards[dense_tour.order[(k + 1) % n]];
    straight += std::hypot(a.x - b.x, a.y - b.y);
  }
  EXPECT_LE(sparse_tour.lower_bound, straight + 1e-9);
  // Sparse candidates cost little: within 2 % of the dense tour on these small maps.
  EXPECT_LE(sparse_tour.length, 1.02 * dense_tour.length);
  EXPECT_GT(sparse_tour.sparse.candidate_edges, 0u);
  // Same inputs and seed, same tour.
  const auto again = distance::inspection_tour(sparse, options);
  EXPECT_EQ(again.order, sparse_tour.order);
  EXPECT_EQ(again.length, sparse_tour.length);
  EXPECT_EQ(again.lower_bound, sparse_tour.lower_bound);
}

TEST(SparseTour, MazeMatchesDenseAndOracle) {
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    check_sparse_against_dense(maze_case(60, seed), seed);
  }
}

TEST(SparseTour, CombMatchesDenseAndOracle) {
  for (std::uint64_t seed : {1, 2}) {
    SCOPED_TRACE(seed);
    check_sparse_against_dense(comb_case(50, seed), seed);
  }
}

TEST(SparseTour, SmallCountsAreExact) {
  const Case c = maze_case(0, 1);  // the 11 vertex and wall guards
  const geometry::VisibilityIndex index(c.workspace.polygons);
  const GuardDistances sparse(index.mesh(), c.guards, {}, DistanceStorage::on_demand);
  const GuardDistances dense(index.mesh(), c.guards);
  const auto s = distance::inspection_tour(sparse);
  const auto d = distance::inspection_tour(dense);
  EXPECT_TRUE(s.exact);
  EXPECT_EQ(s.lower_bound_kind, "held_karp_optimum");
  EXPECT_EQ(s.order, d.order);  // both Held-Karp over the same millimetre costs
  EXPECT_EQ(s.length, d.length);
  expect_valid_tour(c, floyd_warshall(c.workspace, c.guards), s);
}

TEST(SparseTour, DisconnectedPartsGiveTheDenseError) {
  geometry::Workspace two = workspace_of(rect(0, 0, 2, 2));
  const auto other = workspace_of(rect(5, 0, 7, 2));
  two.polygons.push_back(other.polygons.front());
  const geometry::VisibilityIndex both(two.polygons);
  for (const std::vector<Point>& guards :
       {std::vector<Point>{{1, 1}, {1.5, 1.5}, {6, 1}, {6.5, 0.5}, {0.5, 0.5}},
        std::vector<Point>{{6, 1}, {1, 1}, {1.5, 1.5}, {6.5, 0.5}, {0.5, 0.5}, {5.5, 1.5}}}) {
    const GuardDistances dense(both.mesh(), guards);
    const GuardDistances sparse(both.mesh(), guards, {}, DistanceStorage::on_demand);
    std::string dense_error, sparse_error;
    try {
      distance::inspection_tour(dense);
    } catch (const std::invalid_argument& e) {
      dense_error = e.what();
    }
    try {
      distance::inspection_tour(sparse);
    } catch (const std::invalid_argument& e) {
      sparse_error = e.what();
    }
    EXPECT_NE(dense_error, "");
    EXPECT_EQ(sparse_error, dense_error);
  }
}

TEST(SparseTour, CheckTourFindsBrokenTours) {
  const Case c = maze_case(30, 4);
  const geometry::VisibilityIndex index(c.workspace.polygons);
  const GuardDistances sparse(index.mesh(), c.guards, {}, DistanceStorage::on_demand);
  const auto tour = distance::inspection_tour(sparse);
  ASSERT_EQ(distance::check_tour(sparse, tour), "");
  auto twice = tour;
  twice.order[1] = twice.order[0];
  EXPECT_NE(distance::check_tour(sparse, twice), "");
  auto shortcut = tour;  // straight from the first to the last guard through the obstacles
  shortcut.path = {c.guards[tour.order[0]], Point{2, 3.5}, c.guards[tour.order[0]]};
  EXPECT_NE(distance::check_tour(sparse, shortcut), "");
  auto longer = tour;
  longer.length += 1e-6;
  EXPECT_NE(distance::check_tour(sparse, longer), "");
}

}  // namespace
}  // namespace vigil::test
