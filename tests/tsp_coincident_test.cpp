// Coincident nodes (tsp/coincident.hpp): the grouping against a pairwise comparison of the
// coordinates, and solve_tsp on instances with copies against lengths and optima computed here
// (TSPLIB's EUC_2D rounding written out in tests/euc2d_oracle.hpp, brute force over the distinct
// points).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "common/random.hpp"
#include "tests/euc2d_oracle.hpp"
#include "tsp/chained_lk.hpp"
#include "tsp/coincident.hpp"
#include "tsp/held_karp.hpp"

namespace {

using namespace vigil::tsp;

using vigil::test::resummed;  // TSPLIB's EUC_2D, written in tests/euc2d_oracle.hpp

// Every point's nodes form one run of the cycle: the number of tour edges between different
// points equals the number of distinct points (when there are at least two).
void expect_copies_together(const std::vector<Point>& p, const std::vector<int>& order, int distinct) {
  int changes = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Point& a = p[order[k]];
    const Point& b = p[order[(k + 1) % order.size()]];
    if (a.x != b.x || a.y != b.y) ++changes;
  }
  EXPECT_EQ(changes, distinct > 1 ? distinct : 0);
}

// `distinct` points on an integer grid, each given 1-4 nodes, the nodes shuffled.
std::vector<Point> with_copies(int distinct, vigil::Rng& rng, int extent) {
  std::vector<Point> base;
  while (static_cast<int>(base.size()) < distinct) {
    const Point q{static_cast<double>(rng.below(extent)), static_cast<double>(rng.below(extent))};
    if (std::none_of(base.begin(), base.end(), [&](const Point& b) { return b.x == q.x && b.y == q.y; }))
      base.push_back(q);
  }
  std::vector<Point> nodes;
  for (const Point& q : base) nodes.insert(nodes.end(), 1 + rng.below(4), q);
  for (int i = static_cast<int>(nodes.size()) - 1; i > 0; --i)
    std::swap(nodes[i], nodes[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  return nodes;
}

double brute_force_distinct(std::vector<Point> q) {
  std::vector<int> perm(q.size());
  std::iota(perm.begin(), perm.end(), 0);
  double best = INFINITY;
  do {
    best = std::min(best, resummed(q, perm));
  } while (std::next_permutation(perm.begin() + 1, perm.end()));
  return best;
}

TEST(CoincidentNodes, GroupsExactlyTheEqualCoordinates) {
  // -0.0 equals 0.0; a point 1e-12 away is another point.
  const std::vector<Point> p{{0, 0}, {1, 2}, {-0.0, 0}, {1, 2 + 1e-12}, {1, 2}, {5, 5}, {0, -0.0}, {1e300, -1e300}};
  const CoincidentNodes g = coincident_nodes(CostFunction(Metric::Euclidean, p));
  ASSERT_TRUE(g.reduced());
  ASSERT_EQ(g.representative.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      EXPECT_EQ(g.representative[i] == g.representative[j], p[i].x == p[j].x && p[i].y == p[j].y) << i << " " << j;
  // Points numbered by their smallest node; members ascending; points as given.
  EXPECT_EQ(g.representative, (std::vector<int>{0, 1, 0, 2, 1, 3, 0, 4}));
  EXPECT_EQ(g.members[0], (std::vector<int>{0, 2, 6}));
  EXPECT_EQ(g.members[1], (std::vector<int>{1, 4}));
  EXPECT_EQ(g.points.size(), 5u);
  EXPECT_EQ(g.points[2].y, 2 + 1e-12);
}

TEST(CoincidentNodes, OnlyForMetricsWhereEqualPointsCostZero) {
  const std::vector<Point> p{{10, 10}, {10, 10}, {20, 30}};
  EXPECT_TRUE(coincident_nodes(CostFunction(Metric::Euc2D, p)).reduced());
  EXPECT_TRUE(coincident_nodes(CostFunction(Metric::Ceil2D, p)).reduced());
  EXPECT_TRUE(coincident_nodes(CostFunction(Metric::Att, p)).reduced());
  // TSPLIB's GEO formula gives 1 between equal points, so they are not interchangeable.
  EXPECT_EQ(CostFunction(Metric::Geo, p)(0, 1), 1.0);
  EXPECT_FALSE(coincident_nodes(CostFunction(Metric::Geo, p)).reduced());
  DistanceMatrix m(3);
  m.set(0, 2, 5), m.set(1, 2, 5);
  EXPECT_FALSE(coincident_nodes(CostFunction(m)).reduced());
  const std::vector<Point> apart{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_FALSE(coincident_nodes(CostFunction(Metric::Euc2D, apart)).reduced());
}

TEST(CoincidentNodes, ExpandAndReduceTours) {
  const std::vector<Point> p{{0, 0}, {3, 4}, {0, 0}, {3, 4}, {6, 0}};
  const CoincidentNodes g = coincident_nodes(CostFunction(Metric::Euc2D, p));
  EXPECT_EQ(expand_tour(g, {2, 0, 1}), (std::vector<int>{4, 0, 2, 1, 3}));
  EXPECT_EQ(reduce_tour(g, {3, 4, 2, 1, 0}), (std::vector<int>{1, 2, 0}));
}

// Above Held-Karp's shortcut (n > 12) with 6-8 distinct points: the solver's tour has every
// point's copies in a row, its length is the re-summed one and the brute-force optimum of the
// distinct points, and for n <= 16 also Held-Karp's optimum of all nodes.
TEST(CoincidentNodes, SolveEqualsTheOptimumOfTheDistinctPoints) {
  vigil::Rng rng(23);
  int held_karp_checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int distinct = 6 + trial % 3;
    std::vector<Point> p;
    do {
      p = with_copies(distinct, rng, 1000);
    } while (p.size() <= 12);
    const CostFunction cost(Metric::Euc2D, p);
    LkOptions o;
    o.seed = static_cast<std::uint64_t>(trial + 1);
    const TspResult r = solve_tsp(cost, o);
    ASSERT_TRUE(is_permutation_of(r.order, static_cast<int>(p.size())));
    EXPECT_FALSE(r.exact);
    EXPECT_EQ(r.length, resummed(p, r.order));
    EXPECT_EQ(r.search_length, r.length);
    expect_copies_together(p, r.order, distinct);
    std::map<std::pair<double, double>, int> seen;
    std::vector<Point> q;
    for (const Point& x : p)
      if (seen.emplace(std::make_pair(x.x, x.y), 0).second) q.push_back(x);
    EXPECT_EQ(r.length, brute_force_distinct(q)) << "trial " << trial;
    EXPECT_LE(r.lower_bound, r.length);
    if (p.size() <= static_cast<std::size_t>(kHeldKarpMaxNodes)) {
      EXPECT_EQ(r.length, held_karp(cost).length) << "trial " << trial;
      ++held_karp_checked;
    }
  }
  EXPECT_GT(held_karp_checked, 3);
}

TEST(CoincidentNodes, DegenerateInstances) {
  // All nodes at one point: length 0.
  const std::vector<Point> one(20, Point{7, 7});
  const TspResult a = solve_tsp(CostFunction(Metric::Euc2D, one));
  EXPECT_TRUE(is_permutation_of(a.order, 20));
  EXPECT_EQ(a.length, 0.0);
  // Two points 13 apart, 9 and 11 nodes: there and back.
  std::vector<Point> two(9, Point{0, 0});
  two.insert(two.end(), 11, Point{5, 12});
  const TspResult b = solve_tsp(CostFunction(Metric::Euc2D, two));
  EXPECT_TRUE(is_permutation_of(b.order, 20));
  EXPECT_EQ(b.length, 26.0);
  EXPECT_LE(b.lower_bound, 26.0);
  expect_copies_together(two, b.order, 2);
}

// A larger instance, half its points doubled (as rw1621): a valid tour, the re-summed length,
// copies together, the same tour on every run for a seed, and a caller's start tour (which
// splits copies) accepted.
TEST(CoincidentNodes, LargerInstanceDeterministicAndValid) {
  vigil::Rng rng(31);
  std::vector<Point> p;
  for (int i = 0; i < 300; ++i) {
    const Point q{rng.uniform(0, 10000), rng.uniform(0, 10000)};
    p.push_back(q);
    if (i % 2 == 0) p.push_back(q);
  }
  const int n = static_cast<int>(p.size());
  const CostFunction cost(Metric::Euc2D, p);
  LkOptions o;
  o.seed = 5;
  const TspResult a = solve_tsp(cost, o), b = solve_tsp(cost, o);
  EXPECT_EQ(a.order, b.order);
  ASSERT_TRUE(is_permutation_of(a.order, n));
  EXPECT_EQ(a.order.front(), 0);
  EXPECT_EQ(a.length, resummed(p, a.order));
  EXPECT_EQ(a.kicks, 300);  // one per point
  expect_copies_together(p, a.order, 300);
  EXPECT_GT(a.lower_bound, 0.97 * a.length);
  EXPECT_LE(a.lower_bound, a.length);
  std::vector<int> start(static_cast<std::size_t>(n));
  std::iota(start.begin(), start.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(start[i], start[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  o.initial_tour = start;
  o.kicks = 0;
  const TspResult c = solve_tsp(cost, o);
  ASSERT_TRUE(is_permutation_of(c.order, n));
  EXPECT_EQ(c.length, resummed(p, c.order));
  expect_copies_together(p, c.order, 300);
}

}  // namespace
