// The candidate lists of the solver (tsp/neighbours, searched on a bucket grid) against a brute
// force over all pairs written here: the same k nearest and quadrant nearest and the same ties,
// on spread, clustered, collinear, duplicated and integer-lattice points; and their closure under
// symmetry against the undirected edge set of the brute-force lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "common/random.hpp"
#include "tsp/neighbours.hpp"

namespace {

using namespace vigil::tsp;

// The definition in neighbours.hpp, by brute force: for node i, the `quadrant` nearest in each
// quadrant (0: dx >= 0, dy > 0; 1: dx > 0, dy <= 0; 2: dx <= 0, dy < 0; 3: dx < 0, dy >= 0;
// a coincident point counts in 0), then the nearest overall until k, all by squared distance with
// ties by rank in (x, index) order: first the points after i by increasing rank, then those
// before it by decreasing rank; the list sorted by (cost, index).
std::vector<int> brute_list(const std::vector<Point>& p, const CostFunction& cost, int i, int k, int quadrant) {
  const int n = static_cast<int>(p.size());
  std::vector<int> order(static_cast<std::size_t>(n)), rank(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) order[j] = j;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::tie(p[a].x, a) < std::tie(p[b].x, b); });
  for (int r = 0; r < n; ++r) rank[order[r]] = r;
  std::vector<std::tuple<double, int, int, int>> all;  // (d2, tie, j, quadrant)
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    const double dx = p[j].x - p[i].x, dy = p[j].y - p[i].y;
    int q = 0;
    if (dx >= 0 && dy > 0) q = 0;
    else if (dx > 0 && dy <= 0) q = 1;
    else if (dx <= 0 && dy < 0) q = 2;
    else if (dx < 0 && dy >= 0) q = 3;
    const int tie = rank[j] > rank[i] ? rank[j] - rank[i] : n + rank[i] - rank[j];
    all.emplace_back(dx * dx + dy * dy, tie, j, q);
  }
  std::sort(all.begin(), all.end());
  std::set<int> chosen;
  for (int q = 0; q < 4 && quadrant > 0; ++q) {
    int taken = 0;
    for (const auto& [d2, tie, j, qq] : all)
      if (qq == q && taken < quadrant) chosen.insert(j), ++taken;
  }
  const int cap = std::min(k, n - 1);
  int nearest_taken = 0;
  for (const auto& [d2, tie, j, qq] : all) {
    if (static_cast<int>(chosen.size()) >= cap || nearest_taken >= cap) break;
    ++nearest_taken;
    chosen.insert(j);
  }
  std::vector<std::pair<double, int>> out;
  for (int j : chosen) out.emplace_back(cost(i, j), j);
  std::sort(out.begin(), out.end());
  std::vector<int> nodes;
  for (const auto& [c, j] : out) nodes.push_back(j);
  return nodes;
}

void expect_lists_match(const std::vector<Point>& p, Metric metric, int k, int quadrant, const std::string& what) {
  const CostFunction cost(metric, p);
  const auto lists = candidate_lists(cost, k, quadrant);
  ASSERT_EQ(lists.size(), p.size());
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    std::vector<int> got;
    for (const Neighbour& nb : lists[i]) {
      got.push_back(nb.node);
      EXPECT_EQ(nb.cost, cost(i, nb.node));
    }
    ASSERT_EQ(got, brute_list(p, cost, i, k, quadrant)) << what << ", node " << i;
  }
}

std::vector<Point> uniform(int n, double side, vigil::Rng& rng) {
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {rng.uniform(0, side), rng.uniform(0, side)};
  return p;
}

TEST(CandidateLists, EqualBruteForceOnSpreadPoints) {
  vigil::Rng rng(7);
  for (int n : {14, 60, 400}) {
    const auto p = uniform(n, 1000, rng);
    expect_lists_match(p, Metric::Euclidean, 10, 2, "uniform n=" + std::to_string(n));
    expect_lists_match(p, Metric::Euc2D, 8, 0, "uniform EUC_2D no quadrants n=" + std::to_string(n));
  }
}

TEST(CandidateLists, EqualBruteForceOnClustersAndOutliers) {
  vigil::Rng rng(11);
  std::vector<Point> p;
  for (int c = 0; c < 5; ++c) {
    const double cx = rng.uniform(0, 1e6), cy = rng.uniform(0, 1e6);
    for (int m = 0; m < 60; ++m) p.push_back({cx + rng.uniform(-50, 50), cy + rng.uniform(-50, 50)});
  }
  p.push_back({-5e6, 3e6});  // far outliers: nearly empty quadrants, lists reaching across the grid
  p.push_back({9e6, -2e6});
  expect_lists_match(p, Metric::Euclidean, 10, 2, "clusters");
  expect_lists_match(p, Metric::Euclidean, 5, 3, "clusters, 3 per quadrant");
}

TEST(CandidateLists, EqualBruteForceOnDegenerateLayouts) {
  std::vector<Point> line, column, lattice, dup;
  for (int i = 0; i < 80; ++i) line.push_back({static_cast<double>((i * 37) % 80), 5.0});
  for (int i = 0; i < 80; ++i) column.push_back({-2.0, static_cast<double>((i * 17) % 80)});
  for (int x = 0; x < 12; ++x)
    for (int y = 0; y < 12; ++y) lattice.push_back({10.0 * x, 10.0 * y});  // many equal distances
  for (int i = 0; i < 40; ++i) dup.push_back({static_cast<double>(i % 4), static_cast<double>(i % 3)});
  expect_lists_match(line, Metric::Euclidean, 10, 2, "horizontal line");
  expect_lists_match(column, Metric::Euclidean, 10, 2, "vertical line");
  expect_lists_match(lattice, Metric::Euc2D, 10, 2, "lattice (ties)");
  expect_lists_match(lattice, Metric::Att, 6, 1, "lattice, ATT");
  expect_lists_match(dup, Metric::Ceil2D, 10, 2, "coincident points");
}

// symmetric_closure(candidate_lists(...)) against the lists written out from the brute force:
// node j is in i's closed list iff j is in i's brute-force list or i in j's, ordered by
// (cost(i, j), j), each node once.
void expect_closure_matches(const std::vector<Point>& p, Metric metric, int k, int quadrant, const std::string& what) {
  const CostFunction cost(metric, p);
  const int n = static_cast<int>(p.size());
  std::vector<std::set<int>> undirected(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int j : brute_list(p, cost, i, k, quadrant)) undirected[i].insert(j), undirected[j].insert(i);
  const auto closed = symmetric_closure(candidate_lists(cost, k, quadrant));
  ASSERT_EQ(closed.size(), p.size());
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<double, int>> want;
    for (int j : undirected[i]) want.push_back({cost(i, j), j});
    std::sort(want.begin(), want.end());
    std::vector<std::pair<double, int>> got;
    for (const Neighbour& nb : closed[i]) got.push_back({nb.cost, nb.node});
    ASSERT_EQ(got, want) << what << ", node " << i;
  }
}

TEST(CandidateLists, SymmetricClosureIsTheUndirectedEdgeSet) {
  vigil::Rng rng(5);
  const auto spread = uniform(300, 1000, rng);
  expect_closure_matches(spread, Metric::Euc2D, 8, 2, "uniform");
  expect_closure_matches(spread, Metric::Euclidean, 5, 0, "uniform, no quadrants");
  std::vector<Point> clusters;
  for (int c = 0; c < 4; ++c) {
    const double cx = rng.uniform(0, 1e6), cy = rng.uniform(0, 1e6);
    for (int m = 0; m < 50; ++m) clusters.push_back({cx + rng.uniform(-50, 50), cy + rng.uniform(-50, 50)});
  }
  clusters.push_back({-5e6, 3e6});  // an outlier: in many lists, its own list short of them
  expect_closure_matches(clusters, Metric::Euclidean, 8, 2, "clusters and an outlier");
  std::vector<Point> lattice, dup;
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 10; ++y) lattice.push_back({10.0 * x, 10.0 * y});
  for (int i = 0; i < 30; ++i) dup.push_back({static_cast<double>(i % 3), static_cast<double>(i % 2)});
  expect_closure_matches(lattice, Metric::Euc2D, 8, 2, "lattice (ties)");
  expect_closure_matches(dup, Metric::Ceil2D, 8, 2, "coincident points (zero costs)");
  expect_closure_matches({{0, 0}, {3, 4}}, Metric::Euclidean, 8, 2, "two nodes");
  // An undirected list may be longer than k: the closure keeps every reverse entry.
  std::size_t longest = 0;
  for (const auto& list : symmetric_closure(candidate_lists(CostFunction(Metric::Euclidean, clusters), 8, 2)))
    longest = std::max(longest, list.size());
  EXPECT_GT(longest, 8u);
}

}  // namespace
