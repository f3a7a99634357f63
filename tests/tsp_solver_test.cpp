// Chained LK against the Held-Karp oracle, tour validity, and the TSPLIB reference optima.
#include <gtest/gtest.h>

#include <cmath>

#include "common/random.hpp"
#include "test_support.hpp"
#include "tsp/chained_lk.hpp"
#include "tsp/held_karp.hpp"
#include "tsp/neighbours.hpp"
#include "tsp/one_tree.hpp"
#include "tsp/tsplib.hpp"

namespace {

using namespace vigil::tsp;

DistanceMatrix random_euclidean(int n, vigil::Rng& rng) {
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {rng.uniform(0, 100), rng.uniform(0, 100)};
  DistanceMatrix m(n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) m.set(i, j, std::hypot(p[i].x - p[j].x, p[i].y - p[j].y));
  return m;
}

// Metric-free random symmetric weights: LK must not rely on the triangle inequality.
DistanceMatrix random_symmetric(int n, vigil::Rng& rng) {
  DistanceMatrix m(n);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) m.set(i, j, static_cast<double>(1 + rng.below(100)));
  return m;
}

double brute_force(const CostFunction& c) {
  const int n = c.size();
  std::vector<int> perm;
  for (int i = 1; i < n; ++i) perm.push_back(i);
  double best = INFINITY;
  do {
    double len = c(0, perm.front()) + c(perm.back(), 0);
    for (std::size_t k = 0; k + 1 < perm.size(); ++k) len += c(perm[k], perm[k + 1]);
    best = std::min(best, len);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(HeldKarp, MatchesBruteForceUpToNine) {
  vigil::Rng rng(7);
  for (int n = 4; n <= 9; ++n) {
    const CostFunction c(random_symmetric(n, rng));
    const ExactTour t = held_karp(c);
    EXPECT_TRUE(is_permutation_of(t.order, n));
    EXPECT_DOUBLE_EQ(t.length, tour_length(c, t.order));
    EXPECT_DOUBLE_EQ(t.length, brute_force(c)) << "n=" << n;
  }
}

TEST(ChainedLk, TinyInstances) {
  EXPECT_EQ(solve_tsp(DistanceMatrix(0)).order.size(), 0u);
  const TspResult one = solve_tsp(DistanceMatrix(1));
  EXPECT_EQ(one.order, std::vector<int>{0});
  EXPECT_EQ(one.length, 0.0);
  DistanceMatrix two(2);
  two.set(0, 1, 3.5);
  EXPECT_DOUBLE_EQ(solve_tsp(two).length, 7.0);
  DistanceMatrix three(3);
  three.set(0, 1, 1), three.set(1, 2, 2), three.set(0, 2, 4);
  EXPECT_DOUBLE_EQ(solve_tsp(three).length, 7.0);
}

// The LK engine itself (no Held-Karp shortcut: n >= 13) against the DP on 13..16 nodes.
TEST(ChainedLk, EqualsHeldKarpJustAboveTheShortcut) {
  vigil::Rng rng(11);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 13 + trial % 4;
    const CostFunction c(trial % 2 ? random_symmetric(n, rng) : random_euclidean(n, rng));
    LkOptions o;
    o.seed = static_cast<std::uint64_t>(trial + 1);
    o.kicks = 200;
    const TspResult r = solve_tsp(c, o);
    EXPECT_FALSE(r.exact);
    EXPECT_TRUE(is_permutation_of(r.order, n));
    EXPECT_NEAR(r.length, held_karp(c).length, 1e-9) << "trial " << trial;
    EXPECT_LE(r.lower_bound, r.length + 1e-9);
  }
}

TEST(ChainedLk, SmallRandomEqualsHeldKarp) {
  vigil::Rng rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 12;
    const CostFunction c(trial % 2 ? random_symmetric(n, rng) : random_euclidean(n, rng));
    const TspResult r = solve_tsp(c);
    EXPECT_TRUE(is_permutation_of(r.order, n));
    EXPECT_NEAR(r.length, held_karp(c).length, 1e-9);
    EXPECT_NEAR(r.length, tour_length(c, r.order), 1e-9);
  }
}

TEST(ChainedLk, DeterministicAndValidOnRandomMatrix) {
  vigil::Rng rng(5);
  const DistanceMatrix m = random_euclidean(300, rng);
  LkOptions o;
  o.seed = 42;
  const TspResult a = solve_tsp(m, o), b = solve_tsp(m, o);
  EXPECT_EQ(a.order, b.order);
  EXPECT_TRUE(is_permutation_of(a.order, 300));
  EXPECT_EQ(a.order.front(), 0);
  EXPECT_NEAR(a.length, tour_length(CostFunction(m), a.order), 1e-9);
  EXPECT_EQ(a.kicks, 300);
  EXPECT_GT(a.lower_bound, 0.97 * a.length);
  EXPECT_LE(a.lower_bound, a.length);
  EXPECT_NEAR(a.gap, 100 * (a.length - a.lower_bound) / a.lower_bound, 1e-9);
}

TEST(ChainedLk, TimeLimitStopsEarly) {
  vigil::Rng rng(9);
  const DistanceMatrix m = random_euclidean(400, rng);
  LkOptions o;
  o.kicks = 100000000;
  o.time_limit = 0.2;
  o.lower_bound = false;
  const TspResult r = solve_tsp(m, o);
  EXPECT_LT(r.kicks, 100000000);  // stopped by the clock, not by the kick budget
  EXPECT_TRUE(is_permutation_of(r.order, 400));
}

// The search evaluates EUC_2D costs itself (chained_lk.cpp's SearchCost) instead of through
// CostFunction. Oracle: the same instance as a Callback cost computing TSPLIB's nint(sqrt(dx^2 +
// dy^2)) here, with the same candidate lists and start tour, must give the same tour and length for
// every seed, on the array (n = 600) and on the two-level list (from 100 nodes on). Integer
// coordinates on a small grid give many ties and coincident points.
TEST(ChainedLk, Euc2DSearchCostEqualsACallbackComputingIt) {
  vigil::Rng rng(17);
  const int n = 600;
  std::vector<Point> pts(static_cast<std::size_t>(n));
  for (auto& p : pts) p = {static_cast<double>(rng.below(300)), static_cast<double>(rng.below(300))};
  const CostFunction euc(Metric::Euc2D, pts);
  const auto nint_distance = [pts](int i, int j) {
    const double dx = pts[i].x - pts[j].x, dy = pts[i].y - pts[j].y;
    return static_cast<double>(static_cast<long long>(std::sqrt(dx * dx + dy * dy) + 0.5));
  };
  const CostFunction callback(n, nint_distance, true, 500.0);
  const auto cand = candidate_lists(euc, 10, 2);
  const std::vector<int> start = greedy_tour(euc, cand);
  for (int two_level_from : {0, 100}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      LkOptions o;
      o.seed = seed;
      o.lower_bound = false;
      o.initial_tour = start;
      o.two_level_from = two_level_from;
      const TspResult a = solve_tsp(euc, cand, o), b = solve_tsp(callback, cand, o);
      EXPECT_EQ(a.order, b.order) << "seed " << seed << ", two-level from " << two_level_from;
      EXPECT_EQ(a.length, b.length);
      EXPECT_TRUE(is_permutation_of(a.order, n));
    }
  }
}

// The same with the limits counted in this process's CPU seconds (LkOptions::cpu_clock, linkern's
// -t): the search stops by the clock, and the bound, cut short too, is still at most the length.
TEST(ChainedLk, CpuClockTimeLimitStopsEarly) {
  vigil::Rng rng(9);
  const DistanceMatrix m = random_euclidean(400, rng);
  LkOptions o;
  o.kicks = 100000000;
  o.time_limit = 0.2;
  o.bound_time_limit = 0.05;
  o.cpu_clock = true;
  const TspResult r = solve_tsp(m, o);
  EXPECT_LT(r.kicks, 100000000);
  EXPECT_TRUE(is_permutation_of(r.order, 400));
  EXPECT_NEAR(r.length, tour_length(CostFunction(m), r.order), 1e-9);
  EXPECT_GT(r.lower_bound, 0);
  EXPECT_LE(r.lower_bound, r.length);
}

// The closed tour's length summed here, edge by edge, independently of tour_length.
double resum(const CostFunction& c, const std::vector<int>& order) {
  double sum = 0;
  for (std::size_t i = 0; i < order.size(); ++i) sum += c(order[i], order[(i + 1) % order.size()]);
  return sum;
}

// Nearest-neighbour tour from node 0 (lowest index on ties), built here as an explicit start tour.
std::vector<int> nearest_neighbour(const CostFunction& c) {
  const int n = c.size();
  std::vector<int> order{0};
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  used[0] = true;
  while (static_cast<int>(order.size()) < n) {
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!used[j] && (best < 0 || c(order.back(), j) < c(order.back(), best))) best = j;
    used[best] = true;
    order.push_back(best);
  }
  return order;
}

struct TsplibCase {
  const char* name;
  double optimum;     // ../shared/tsplib/optima.csv
  double max_gap_pct; // bound on 100 (length - optimum) / optimum, for EVERY seed 1..5
};

void PrintTo(const TsplibCase& c, std::ostream* os) { *os << c.name; }  // readable test names in CTest

class TsplibEverySeed : public ::testing::TestWithParam<TsplibCase> {};

// A property of the solver, not of one lucky seed: for every seed 1..5 the tour is a valid
// permutation, its length re-summed equals the reported one, it is never shorter than the
// optimum nor longer than the stated gap bound, and, started from an explicit tour, it never
// returns anything worse than that start. Bounds: berlin52 and eil101 reach the optimum on every
// seed; rat195 reaches it on four of five with the penalised start (two of five before; 2328 =
// +0.215 % on the others, `bm_tsp --seed-spread 5 rat195`), bounded here by 0.5 %. The spread itself is the benchmark's output, not a test's.
TEST_P(TsplibEverySeed, ValidAndWithinTheGapBound) {
  VIGIL_REQUIRE_SHARED(shared);
  const TsplibCase c = GetParam();
  const TsplibInstance inst = read_tsplib((shared / "tsplib" / (std::string(c.name) + ".tsp")).string());
  const int n = inst.cost.size();
  const std::vector<int> start = nearest_neighbour(inst.cost);
  const double start_length = resum(inst.cost, start);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    LkOptions o;
    o.seed = seed;
    o.lower_bound = seed == 1;
    const TspResult r = solve_tsp(inst.cost, o);
    EXPECT_TRUE(is_permutation_of(r.order, n)) << "seed " << seed;
    EXPECT_EQ(r.order.front(), 0);
    EXPECT_DOUBLE_EQ(r.length, resum(inst.cost, r.order)) << "seed " << seed;
    EXPECT_GE(r.length, c.optimum) << "seed " << seed;
    EXPECT_LE(100 * (r.length - c.optimum) / c.optimum, c.max_gap_pct) << "seed " << seed << ": " << r.length;
    if (seed == 1) {
      EXPECT_LE(r.lower_bound, c.optimum);
      EXPECT_GT(r.lower_bound, 0.95 * c.optimum);
    }
    o.lower_bound = false;
    o.initial_tour = start;
    const TspResult from_start = solve_tsp(inst.cost, o);
    EXPECT_TRUE(is_permutation_of(from_start.order, n)) << "seed " << seed;
    EXPECT_DOUBLE_EQ(from_start.length, resum(inst.cost, from_start.order));
    EXPECT_LE(from_start.length, start_length) << "seed " << seed;
    EXPECT_LE(100 * (from_start.length - c.optimum) / c.optimum, c.max_gap_pct) << "seed " << seed << " from NN";
  }
}

INSTANTIATE_TEST_SUITE_P(Tsplib, TsplibEverySeed,
                         ::testing::Values(TsplibCase{"berlin52", 7542.0, 0.0}, TsplibCase{"eil101", 629.0, 0.0},
                                           TsplibCase{"rat195", 2323.0, 0.5}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace

namespace {

// The bound beside the kicks (no time limit): its value is the 1-tree bound steered by the first
// LK pass's tour, which a solve with no kicks returns (same seed, same lists); computed here by
// one_tree_bound directly, after the solve. The same with coincident nodes, where the first-pass
// tour is of the points and the bound of all nodes. With a time limit it is steered by the final
// tour instead.
TEST(ChainedLk, BoundBesideTheKicksIsTheFirstPassTourSteeredBound) {
  vigil::Rng rng(41);
  std::vector<Point> p;
  for (int i = 0; i < 400; ++i) p.push_back({std::floor(rng.uniform(0, 5000)), std::floor(rng.uniform(0, 5000))});
  std::vector<Point> doubled = p;
  doubled.insert(doubled.end(), p.begin(), p.begin() + 150);
  for (const auto& points : {p, doubled}) {
    const CostFunction cost(Metric::Euc2D, points);
    LkOptions o;
    o.seed = 3;
    const TspResult full = solve_tsp(cost, o), again = solve_tsp(cost, o);
    LkOptions first = o;
    first.kicks = 0;
    first.lower_bound = false;
    const TspResult pass = solve_tsp(cost, first);
    OneTreeOptions bo;
    bo.upper_bound = pass.length;
    bo.tour = pass.order;
    const double expected = std::min(one_tree_bound(cost, bo).bound, full.length);
    EXPECT_EQ(full.lower_bound, expected) << points.size();
    EXPECT_EQ(again.lower_bound, full.lower_bound);
    EXPECT_EQ(again.order, full.order);
    EXPECT_LE(full.lower_bound, full.length);
    EXPECT_GT(full.kicks, 0);
    EXPECT_GT(full.bound_seconds, 0.0);
    EXPECT_LE(full.bound_wait_seconds, full.bound_seconds);  // only the wait for the thread
    // With a time limit (long enough not to cut the kicks): after the search, on the final tour.
    LkOptions limited = o;
    limited.time_limit = 1000;
    const TspResult late = solve_tsp(cost, limited);
    ASSERT_EQ(late.order, full.order);
    EXPECT_GE(late.bound_wait_seconds, late.bound_seconds);  // all of it, after the search
    OneTreeOptions fo;
    fo.upper_bound = late.length;
    fo.tour = late.order;
    EXPECT_EQ(late.lower_bound, std::min(one_tree_bound(cost, fo).bound, late.length)) << points.size();
    // The two steerings give different bounds here, so the checks above tell them apart.
    EXPECT_NE(late.lower_bound, full.lower_bound) << points.size();
  }
}

}  // namespace
