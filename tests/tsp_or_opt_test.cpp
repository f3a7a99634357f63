// Or-opt moves (tsp/or_opt.hpp) on the two-level list and on a plain vector tour written here: every
// move keeps a permutation, and the tour length re-summed here from the coordinates (own EUC_2D
// rounding, not the solver's CostFunction) drops by exactly the claimed gain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/random.hpp"
#include "tsp/neighbours.hpp"
#include "tsp/or_opt.hpp"
#include "tsp/two_level_tour.hpp"

namespace {

using namespace vigil::tsp;

// A tour as a plain sequence with linear-search positions.
struct VectorTour {
  std::vector<int> seq;
  int size() const { return static_cast<int>(seq.size()); }
  int index(int v) const { return static_cast<int>(std::find(seq.begin(), seq.end(), v) - seq.begin()); }
  int next(int v) const { return seq[(index(v) + 1) % size()]; }
  int prev(int v) const { return seq[(index(v) + size() - 1) % size()]; }
  bool between(int a, int b, int c) const {
    for (int v = a;; v = next(v)) {
      if (v == b) return true;
      if (v == c) return false;
    }
  }
  bool reverse_path(int a, int b) {
    std::vector<int> pos;
    for (int i = index(a);; i = (i + 1) % size()) {
      pos.push_back(i);
      if (seq[i] == b) break;
    }
    for (std::size_t l = 0, r = pos.size() - 1; l < r; ++l, --r) std::swap(seq[pos[l]], seq[pos[r]]);
    return false;
  }
  std::vector<int> order() const { return seq; }
};

double resum(const std::vector<Point>& p, const std::vector<int>& order) {
  double sum = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Point& a = p[order[i]];
    const Point& b = p[order[(i + 1) % order.size()]];
    sum += std::floor(std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)) + 0.5);
  }
  return sum;
}

bool permutation(std::vector<int> order, int n) {
  std::sort(order.begin(), order.end());
  std::vector<int> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), 0);
  return order == all;
}

template <class Tour>
int run_moves(Tour& tour, const std::vector<Point>& p, const CostFunction& cost,
              const std::vector<std::vector<Neighbour>>& cand, int rounds) {
  const int n = static_cast<int>(p.size());
  int moves = 0;
  std::vector<int> ends;
  double length = resum(p, tour.order());
  for (int r = 0; r < rounds; ++r)
    for (int t1 = 0; t1 < n; ++t1) {
      const double gain = or_opt_move(tour, cost, cand, t1, 3, 1e-9, [&](int a, int b) { tour.reverse_path(a, b); }, ends);
      const std::vector<int> order = tour.order();
      EXPECT_TRUE(permutation(order, n)) << "after a move from " << t1;
      const double after = resum(p, order);
      EXPECT_EQ(length - gain, after) << "move from " << t1 << " claimed " << gain;
      if (gain > 0) ++moves;
      length = after;
      if (::testing::Test::HasFailure()) return moves;
    }
  return moves;
}

TEST(OrOpt, MovesKeepATourAndGainWhatTheyClaim) {
  vigil::Rng rng(5);
  for (int n : {9, 40, 150}) {
    std::vector<Point> p(static_cast<std::size_t>(n));
    for (auto& q : p) q = {std::floor(rng.uniform(0, 1000)), std::floor(rng.uniform(0, 1000))};
    const CostFunction cost(Metric::Euc2D, p);
    const auto cand = candidate_lists(cost, 8, 2);
    std::vector<int> start(static_cast<std::size_t>(n));
    std::iota(start.begin(), start.end(), 0);
    for (int i = n - 1; i > 0; --i) std::swap(start[i], start[rng.below(static_cast<std::uint64_t>(i) + 1)]);
    VectorTour plain{start};
    EXPECT_GT(run_moves(plain, p, cost, cand, 3), 0) << "n=" << n;
    for (int group : {1, 3, 0}) {
      TwoLevelTour list(start, group);
      EXPECT_GT(run_moves(list, p, cost, cand, 3), 0) << "n=" << n << " group=" << group;
    }
  }
}

}  // namespace
