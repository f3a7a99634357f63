// The penalised search (LkOptions::penalised_search): LK over c(i,j) + pi_i + pi_j of the
// penalised start's pi. Every claimed gain is exact on integral costs, up to costs of 1e9, on the
// array and on the two-level list (lengths re-summed with TSPLIB's rounding written out in
// tests/euc2d_oracle.hpp), and the search is the plain one where costs are too large for that;
// the tours are optimal on small instances (a Held-Karp recursion written here); and the option
// changes the search (the same start gives another first local optimum).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tests/euc2d_oracle.hpp"
#include "tsp/chained_lk.hpp"

namespace {

using namespace vigil::tsp;

using vigil::test::nint_distance;
using vigil::test::resummed;
using vigil::test::uniform_points;

// The optimal tour length by the Held-Karp recursion over subsets (n <= 16).
double optimum(const std::vector<Point>& p) {
  const int n = static_cast<int>(p.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best((std::size_t{1} << n) * n, inf);  // best[S * n + j]: 0 .. S .. j
  best[(1u << 0) * n + 0] = 0;
  for (unsigned s = 1; s < (1u << n); s += 2)
    for (int j = 0; j < n; ++j) {
      const double here = best[s * n + j];
      if (here == inf) continue;
      for (int k = 1; k < n; ++k)
        if (!(s & (1u << k))) {
          double& next = best[(s | (1u << k)) * n + k];
          next = std::min(next, here + nint_distance(p, j, k));
        }
    }
  double tour = inf;
  for (int j = 1; j < n; ++j) tour = std::min(tour, best[((1u << n) - 1) * n + j] + nint_distance(p, j, 0));
  return tour;
}

LkOptions penalised(std::uint64_t seed) {
  LkOptions o;
  o.seed = seed;
  o.lower_bound = false;
  EXPECT_TRUE(o.penalised_search);  // the default
  return o;
}

// On integral costs every penalised cost and every gain is a multiple of the quantum of pi, so the
// tracked length minus 2 sum(pi) is the tour's length exactly: on points spread over 1e4 and over
// 1e9 (costs up to 1.4e9, pi of the same order), on the array and on the list.
TEST(PenalisedSearch, EveryClaimedGainIsExact) {
  for (double side : {1e4, 1e9}) {
    for (int two_level_from : {13, 1 << 30}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const std::vector<Point> p = uniform_points(900, seed + 40, side);
        const CostFunction cost(Metric::Euc2D, p);
        LkOptions o = penalised(seed);
        o.two_level_from = two_level_from;
        const TspResult r = solve_tsp(cost, o);
        ASSERT_TRUE(is_permutation_of(r.order, 900));
        EXPECT_EQ(r.length, resummed(p, r.order)) << "side " << side << ", seed " << seed;
        EXPECT_EQ(r.search_length, r.length) << "side " << side << ", seed " << seed << ", list from " << two_level_from;
      }
    }
  }
}

// Where n costs could add up to 2^50 (here 900 costs of up to 1.4e12) the penalised sums could
// leave the doubles' exact range: the search is the plain one.
TEST(PenalisedSearch, PlainWhereThePenalisedSumsCouldBeInexact) {
  const std::vector<Point> p = uniform_points(900, 12, 1e12);
  const CostFunction cost(Metric::Euc2D, p);
  LkOptions plain = penalised(3);
  plain.penalised_search = false;
  const TspResult a = solve_tsp(cost, penalised(3)), b = solve_tsp(cost, plain);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.search_length, resummed(p, a.order));
}

// Callback costs without rounding (not integral): the gains are exact only up to rounding, which
// the tracked length must stay within.
TEST(PenalisedSearch, ClaimedGainsHoldForRealCosts) {
  const std::vector<Point> p = uniform_points(600, 9, 1000);
  const CostFunction cost(static_cast<int>(p.size()),
                          [&p](int i, int j) { return std::hypot(p[i].x - p[j].x, p[i].y - p[j].y); }, false, 1500.0);
  const CostFunction euclid(Metric::Euc2D, p);
  const auto cand = symmetric_closure(candidate_lists(euclid, 8, 2));
  std::vector<std::vector<Neighbour>> real = cand;
  for (int i = 0; i < 600; ++i)
    for (Neighbour& nb : real[i]) nb.cost = cost(i, nb.node);
  for (auto& list : real)
    std::sort(list.begin(), list.end(), [](const Neighbour& a, const Neighbour& b) { return a.cost < b.cost; });
  const TspResult r = solve_tsp(cost, real, penalised(2));
  ASSERT_TRUE(is_permutation_of(r.order, 600));
  double L = 0;
  for (int k = 0; k < 600; ++k) L += std::hypot(p[r.order[k]].x - p[r.order[(k + 1) % 600]].x,
                                                p[r.order[k]].y - p[r.order[(k + 1) % 600]].y);
  EXPECT_NEAR(r.length, L, 1e-9 * L);
  EXPECT_NEAR(r.search_length, L, 1e-9 * L);
}

TEST(PenalisedSearch, FindsTheOptimumOfSmallInstances) {
  for (std::uint64_t trial = 1; trial <= 6; ++trial) {
    const std::vector<Point> p = uniform_points(13 + static_cast<int>(trial % 3), 100 + trial, 1000);
    LkOptions o = penalised(trial);
    o.kicks = 100;
    const TspResult r = solve_tsp(CostFunction(Metric::Euc2D, p), o);
    EXPECT_EQ(resummed(p, r.order), optimum(p)) << "trial " << trial << ", n " << p.size();
  }
}

// The option changes the search, not only the start: from the same start (the penalised start of
// both) the first LK pass ends in other local optima.
TEST(PenalisedSearch, IsAnotherSearch) {
  const std::vector<Point> p = uniform_points(700, 11, 1e4);
  const CostFunction cost(Metric::Euc2D, p);
  int differ = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    LkOptions plain = penalised(seed);
    plain.penalised_search = false;
    plain.kicks = 0;
    LkOptions search = penalised(seed);
    search.kicks = 0;
    const TspResult a = solve_tsp(cost, plain), b = solve_tsp(cost, search);
    differ += a.order != b.order;
    EXPECT_EQ(b.search_length, resummed(p, b.order));
  }
  EXPECT_EQ(differ, 3);
}

}  // namespace
