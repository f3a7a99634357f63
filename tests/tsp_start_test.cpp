// The penalised start tour (LkOptions::penalised_start): the ascent's penalties raise the 1-tree
// of the complete graph (Prim over all pairs, written here), the start is the greedy matching of
// the penalised candidate edges (a greedy and union-find written here), and the solver starts
// from exactly that tour, also with callback costs and when a time limit cuts the ascent short.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>

#include "tests/euc2d_oracle.hpp"
#include "tests/one_tree_oracle.hpp"
#include "tsp/chained_lk.hpp"
#include "tsp/neighbours.hpp"
#include "tsp/one_tree.hpp"

namespace {

using namespace vigil::tsp;

using vigil::test::nint_distance;  // TSPLIB's EUC_2D, written in tests/euc2d_oracle.hpp

std::vector<Point> uniform_points(int n, std::uint64_t seed) { return vigil::test::uniform_points(n, seed, 10000); }

// The minimum 1-tree of the complete graph under c + pi, minus 2 sum(pi), over the costs computed
// here (tests/one_tree_oracle.hpp).
double one_tree_value(const std::vector<Point>& p, const std::vector<double>& pi) {
  return vigil::test::all_pairs_one_tree(static_cast<int>(p.size()), [&p](int i, int j) { return nint_distance(p, i, j); }, pi);
}

std::set<std::pair<int, int>> tour_edges(const std::vector<int>& tour) {
  std::set<std::pair<int, int>> e;
  for (std::size_t k = 0; k < tour.size(); ++k) {
    const int a = tour[k], b = tour[(k + 1) % tour.size()];
    e.insert({std::min(a, b), std::max(a, b)});
  }
  return e;
}

// The greedy matching: candidate edges by penalised cost (ties by the pair), each taken while both
// ends have degree < 2 and it closes no cycle.
std::set<std::pair<int, int>> greedy_fragments(const std::vector<Point>& p, const std::vector<std::vector<Neighbour>>& cand,
                                               const std::vector<double>& pi) {
  const int n = static_cast<int>(p.size());
  std::vector<std::tuple<double, int, int>> edges;
  for (int i = 0; i < n; ++i)
    for (const Neighbour& nb : cand[i])
      if (i < nb.node) edges.emplace_back(nint_distance(p, i, nb.node) + pi[i] + pi[nb.node], i, nb.node);
  std::sort(edges.begin(), edges.end());
  std::vector<int> root(static_cast<std::size_t>(n)), degree(static_cast<std::size_t>(n), 0);
  std::iota(root.begin(), root.end(), 0);
  const auto find = [&](int x) {
    while (root[x] != x) x = root[x];
    return x;
  };
  std::set<std::pair<int, int>> taken;
  for (const auto& [c, a, b] : edges) {
    if (degree[a] == 2 || degree[b] == 2 || find(a) == find(b)) continue;
    root[find(a)] = find(b);
    ++degree[a], ++degree[b];
    taken.insert({a, b});
  }
  return taken;
}

TEST(StartPenalties, RaiseTheCompleteGraphsOneTree) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const std::vector<Point> p = uniform_points(400, seed);
    const CostFunction cost(Metric::Euc2D, p);
    const auto cand = symmetric_closure(candidate_lists(cost, 8, 2));
    const std::vector<int> greedy = greedy_tour(cost, cand);
    const std::vector<double> pi = start_penalties(cost, cand, greedy);
    ASSERT_EQ(pi.size(), p.size());
    const double before = one_tree_value(p, std::vector<double>(p.size(), 0.0));
    const double after = one_tree_value(p, pi);
    const double tour = vigil::test::resummed(p, greedy);
    // Uniform points: the plain 1-tree lies some 8-10 % below the optimum, an ascent's within
    // about 1 %; every 1-tree value lies below every tour.
    EXPECT_GT(after, 1.04 * before) << "seed " << seed;
    EXPECT_LT(after, tour) << "seed " << seed;
  }
}

// Stopped after its kStartMinIterations-th 1-tree, the ascent gives the penalties of the best of
// those: a 1-tree of the complete graph above the plain one and below the full ascent's. (After
// five the best is still the plain one here: the first steps overshoot.)
TEST(StartPenalties, StoppedEarlyAndZeroForTinyInstances) {
  const std::vector<Point> p = uniform_points(200, 4);
  const CostFunction cost(Metric::Euc2D, p);
  const auto cand = symmetric_closure(candidate_lists(cost, 8, 2));
  const std::vector<int> greedy = greedy_tour(cost, cand);
  int asked = 0;
  const std::vector<double> cut = start_penalties(cost, cand, greedy, [&] { return ++asked >= kStartMinIterations; });
  EXPECT_EQ(asked, kStartMinIterations);
  ASSERT_EQ(cut.size(), p.size());
  const double plain = one_tree_value(p, std::vector<double>(p.size(), 0.0));
  EXPECT_GT(one_tree_value(p, cut), plain);
  EXPECT_LT(one_tree_value(p, cut), one_tree_value(p, start_penalties(cost, cand, greedy)));
  const std::vector<Point> three = {{0, 0}, {1, 0}, {0, 1}};
  const CostFunction small(Metric::Euc2D, three);
  EXPECT_EQ(start_penalties(small, symmetric_closure(candidate_lists(small, 2, 0)), {0, 1, 2}),
            std::vector<double>(3, 0.0));
}

TEST(PenalisedStart, IsTheGreedyMatchingOfThePenalisedCosts) {
  for (std::uint64_t seed : {5, 6}) {
    const std::vector<Point> p = uniform_points(500, seed);
    const CostFunction cost(Metric::Euc2D, p);
    const auto cand = symmetric_closure(candidate_lists(cost, 8, 2));
    const std::vector<double> pi = start_penalties(cost, cand, greedy_tour(cost, cand));
    const std::vector<int> start = penalised_greedy_tour(cost, cand, pi);
    ASSERT_TRUE(is_permutation_of(start, 500));
    const auto fragments = greedy_fragments(p, cand, pi);
    const auto edges = tour_edges(start);
    EXPECT_GT(fragments.size(), 400u);  // the matching is most of the tour
    for (const auto& e : fragments) EXPECT_TRUE(edges.count(e)) << e.first << "-" << e.second << ", seed " << seed;
    // Penalties that differ from zero change the tour: the plain greedy matching is another one.
    EXPECT_NE(fragments, greedy_fragments(p, cand, std::vector<double>(p.size(), 0.0)));
  }
}

// The solver starts from that tour: the solve from the option equals the solve from that tour
// given as initial_tour, after the first LK pass (no kicks) and after kicks, and the plain greedy
// start is another tour. A callback computing the same costs gets the same penalties from the same
// steering tour; its greedy tour joins fragments by candidates instead of all endpoints
// (greedy_tour), which steers its ascent differently, so its start is compared with its own
// penalised greedy tour, which must hold the greedy matching of its penalties.
TEST(PenalisedStart, TheSolverStartsFromIt) {
  const std::vector<Point> p = uniform_points(700, 7);
  const CostFunction cost(Metric::Euc2D, p);
  const auto cand = symmetric_closure(candidate_lists(cost, 8, 2));
  const std::vector<int> greedy = greedy_tour(cost, cand);
  const std::vector<double> pi = start_penalties(cost, cand, greedy);
  const std::vector<int> start = penalised_greedy_tour(cost, cand, pi);
  const CostFunction callback(static_cast<int>(p.size()), [&p](int i, int j) { return nint_distance(p, i, j); }, true,
                              15000.0);
  const std::vector<int> callback_greedy = greedy_tour(callback, cand);
  EXPECT_EQ(start_penalties(callback, cand, greedy), pi);
  const std::vector<double> callback_pi = start_penalties(callback, cand, callback_greedy);
  const std::vector<int> callback_start = penalised_greedy_tour(callback, cand, callback_pi);
  const auto edges = tour_edges(callback_start);
  for (const auto& e : greedy_fragments(p, cand, callback_pi)) EXPECT_TRUE(edges.count(e)) << e.first << "-" << e.second;
  for (long long kicks : {0LL, 300LL}) {
    LkOptions o;
    o.seed = 2;
    o.kicks = kicks;
    o.lower_bound = false;
    // Over the plain costs, so that the solves from the option and from the tour given differ only
    // in where they start: a given tour brings no penalties to search over (the penalised search:
    // tests/tsp_penalised_search_test.cpp).
    o.penalised_search = false;
    LkOptions given = o, plain = o, greedy_given = o, callback_given = o;
    given.initial_tour = start;
    plain.penalised_start = false;
    greedy_given.initial_tour = greedy;
    callback_given.initial_tour = callback_start;
    const TspResult a = solve_tsp(cost, cand, o), g = solve_tsp(cost, cand, plain);
    EXPECT_EQ(a.order, solve_tsp(cost, cand, given).order) << kicks;
    EXPECT_EQ(g.order, solve_tsp(cost, cand, greedy_given).order) << kicks;
    EXPECT_NE(a.order, g.order) << kicks;
    EXPECT_EQ(a.length, vigil::test::resummed(p, a.order));
    EXPECT_EQ(solve_tsp(callback, cand, o).order, solve_tsp(callback, cand, callback_given).order) << kicks;
  }
  // A limit of 1 ns is over before the ascent's first step: the plain greedy start. The search then
  // stops at its first look at the clock (after 64 queue pops), the same for both.
  LkOptions cut;
  cut.lower_bound = false;
  cut.time_limit = 1e-9;
  LkOptions cut_plain = cut;
  cut_plain.initial_tour = greedy;
  EXPECT_EQ(solve_tsp(cost, cand, cut).order, solve_tsp(cost, cand, cut_plain).order);
}

}  // namespace
