// FrontierHeap (tsp/frontier_heap.hpp) against the lazy std::priority_queue that the 1-tree bound's
// sparse Prim used before it: the same order of nodes taken and the same parents on random sparse
// graphs with many equal keys, and a tree as light as Kruskal's over the same edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <queue>
#include <tuple>
#include <vector>

#include "common/random.hpp"
#include "tsp/frontier_heap.hpp"

namespace {

using vigil::tsp::FrontierHeap;

struct Edge {
  int a, b;
  double w;
};

struct PrimRun {
  std::vector<int> order, parent;
  double total = 0;
};

std::vector<std::vector<std::pair<int, double>>> adjacency(int n, const std::vector<Edge>& edges) {
  std::vector<std::vector<std::pair<int, double>>> adj(static_cast<std::size_t>(n));
  for (const Edge& e : edges) {
    adj[e.a].push_back({e.b, e.w});
    adj[e.b].push_back({e.a, e.w});
  }
  return adj;
}

PrimRun prim_frontier(int n, const std::vector<Edge>& edges) {
  const auto adj = adjacency(n, edges);
  PrimRun r;
  r.parent.assign(static_cast<std::size_t>(n), -1);
  std::vector<double> key(static_cast<std::size_t>(n), 1e300);
  std::vector<char> in(static_cast<std::size_t>(n), 0);
  FrontierHeap heap(n);
  key[0] = 0;
  heap.push_or_decrease(0, 0.0);
  while (!heap.empty()) {
    const int u = heap.pop();
    in[u] = 1;
    r.order.push_back(u);
    if (r.parent[u] >= 0) r.total += key[u];
    for (const auto& [v, w] : adj[u])
      if (!in[v] && w < key[v]) {
        key[v] = w;
        r.parent[v] = u;
        heap.push_or_decrease(v, w);
      }
  }
  return r;
}

// The code FrontierHeap replaced: one entry per key decrease, stale ones skipped on pop.
PrimRun prim_lazy(int n, const std::vector<Edge>& edges) {
  const auto adj = adjacency(n, edges);
  PrimRun r;
  r.parent.assign(static_cast<std::size_t>(n), -1);
  std::vector<double> key(static_cast<std::size_t>(n), 1e300);
  std::vector<char> in(static_cast<std::size_t>(n), 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  key[0] = 0;
  heap.push({0.0, 0});
  while (!heap.empty()) {
    const auto [k, u] = heap.top();
    heap.pop();
    if (in[u] || k > key[u]) continue;
    in[u] = 1;
    r.order.push_back(u);
    if (r.parent[u] >= 0) r.total += k;
    for (const auto& [v, w] : adj[u])
      if (!in[v] && w < key[v]) {
        key[v] = w;
        r.parent[v] = u;
        heap.push({w, v});
      }
  }
  return r;
}

double kruskal(int n, std::vector<Edge> edges) {
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.w < y.w; });
  std::vector<int> root(static_cast<std::size_t>(n));
  std::iota(root.begin(), root.end(), 0);
  const std::function<int(int)> find = [&](int x) { return root[x] == x ? x : root[x] = find(root[x]); };
  double total = 0;
  for (const Edge& e : edges) {
    const int a = find(e.a), b = find(e.b);
    if (a == b) continue;
    root[a] = b;
    total += e.w;
  }
  return total;
}

// A ring (so the graph is connected) plus random chords; weights from a small set of integers
// plus a penalty per end drawn from a few values, so that equal keys are common.
std::vector<Edge> random_graph(vigil::Rng& rng, int n, int chords) {
  std::vector<double> pi(static_cast<std::size_t>(n));
  for (double& p : pi) p = 0.5 * static_cast<double>(rng.below(4));
  std::vector<Edge> edges;
  const auto add = [&](int a, int b) { edges.push_back({a, b, static_cast<double>(rng.below(8)) + pi[a] + pi[b]}); };
  for (int i = 0; i < n; ++i) add(i, (i + 1) % n);
  for (int c = 0; c < chords; ++c) {
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
    const int b = static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
    if (a != b) add(a, b);
  }
  return edges;
}

}  // namespace

TEST(TspFrontierHeap, PopsInTheLazyHeapsOrder) {
  vigil::Rng rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + static_cast<int>(rng.below(400));
    const std::vector<Edge> edges = random_graph(rng, n, static_cast<int>(rng.below(static_cast<std::uint64_t>(6 * n))));
    const PrimRun a = prim_frontier(n, edges), b = prim_lazy(n, edges);
    ASSERT_EQ(a.order.size(), static_cast<std::size_t>(n)) << "trial " << trial;
    EXPECT_EQ(a.order, b.order) << "trial " << trial;
    EXPECT_EQ(a.parent, b.parent) << "trial " << trial;
    EXPECT_DOUBLE_EQ(a.total, kruskal(n, edges)) << "trial " << trial;
  }
}

TEST(TspFrontierHeap, DecreaseKeyMovesANodeUp) {
  std::vector<double> key = {5, 4, 3, 2, 1, 6};
  FrontierHeap heap(6);
  for (int v = 0; v < 6; ++v) heap.push_or_decrease(v, key[v]);
  heap.push_or_decrease(5, 0.5);
  heap.push_or_decrease(0, 3);  // ties with node 2: the smaller node comes first
  std::vector<int> popped;
  while (!heap.empty()) popped.push_back(heap.pop());
  EXPECT_EQ(popped, (std::vector<int>{5, 4, 3, 0, 2, 1}));
}
