#include "tsp/neighbours.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace vigil::tsp {

namespace {

// Inserts (c, j) into a cost-sorted array of at most `cap` entries.
void keep_best(std::vector<Neighbour>& best, int cap, int j, double c) {
  if (cap <= 0) return;
  if (static_cast<int>(best.size()) == cap && best.back().cost <= c) return;
  if (static_cast<int>(best.size()) < cap) best.push_back({j, c});
  else best.back() = {j, c};
  for (std::size_t p = best.size() - 1; p > 0 && best[p - 1].cost > best[p].cost; --p) std::swap(best[p - 1], best[p]);
}

int quadrant_of(const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (dx >= 0 && dy > 0) return 0;
  if (dx > 0 && dy <= 0) return 1;
  if (dx <= 0 && dy < 0) return 2;
  if (dx < 0 && dy >= 0) return 3;
  return 0;  // coincident points
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

}  // namespace

std::vector<std::vector<Neighbour>> candidate_lists(const CostFunction& cost, int k, int quadrant) {
  const int n = cost.size();
  std::vector<std::vector<Neighbour>> lists(static_cast<std::size_t>(n));
  k = std::min(k, n - 1);
  if (k <= 0) return lists;
  const bool use_quadrants = quadrant > 0 && cost.has_coordinates();
  const auto& pts = cost.points();
  std::vector<Neighbour> nearest;
  std::vector<Neighbour> quad[4];
  for (int i = 0; i < n; ++i) {
    nearest.clear();
    for (auto& q : quad) q.clear();
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const double c = cost(i, j);
      keep_best(nearest, k, j, c);
      if (use_quadrants) keep_best(quad[quadrant_of(pts[i], pts[j])], quadrant, j, c);
    }
    std::vector<Neighbour>& out = lists[i];
    if (use_quadrants) {
      for (auto& q : quad) out.insert(out.end(), q.begin(), q.end());
      // Fill up to k with the nearest not yet present; quadrant picks may push the list past k.
      for (const Neighbour& nb : nearest) {
        if (static_cast<int>(out.size()) >= k) break;
        if (std::none_of(out.begin(), out.end(), [&](const Neighbour& o) { return o.node == nb.node; })) out.push_back(nb);
      }
      std::sort(out.begin(), out.end(),
                [](const Neighbour& a, const Neighbour& b) { return std::tie(a.cost, a.node) < std::tie(b.cost, b.node); });
    } else {
      out = nearest;
    }
  }
  return lists;
}

std::vector<int> greedy_tour(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& candidates) {
  const int n = cost.size();
  std::vector<int> order;
  if (n <= 3) {
    for (int i = 0; i < n; ++i) order.push_back(i);
    return order;
  }
  struct Edge {
    double c;
    int a, b;
  };
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i)
    for (const Neighbour& nb : candidates[i])
      if (i < nb.node) edges.push_back({nb.cost, i, nb.node});
      else edges.push_back({nb.cost, nb.node, i});
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return std::tie(x.c, x.a, x.b) < std::tie(y.c, y.a, y.b); });
  std::vector<int> adj(2 * static_cast<std::size_t>(n), -1);
  std::vector<int> degree(static_cast<std::size_t>(n), 0);
  UnionFind uf(n);
  for (const Edge& e : edges) {
    if (degree[e.a] >= 2 || degree[e.b] >= 2) continue;
    const int ra = uf.find(e.a), rb = uf.find(e.b);
    if (ra == rb) continue;
    uf.parent[ra] = rb;
    adj[2 * e.a + degree[e.a]++] = e.b;
    adj[2 * e.b + degree[e.b]++] = e.a;
  }
  // Join the fragments: walk one to its far end, then jump to the nearest free endpoint.
  std::vector<int> endpoints;
  for (int i = 0; i < n; ++i)
    if (degree[i] < 2) endpoints.push_back(i);
  std::vector<char> visited(static_cast<std::size_t>(n), 0);
  int start = endpoints.empty() ? 0 : endpoints.front();
  while (true) {
    int prev = -1, cur = start;
    while (true) {
      visited[cur] = 1;
      order.push_back(cur);
      int next = -1;
      for (int s = 0; s < degree[cur]; ++s) {
        const int v = adj[2 * cur + s];
        if (v != prev && !visited[v]) next = v;
      }
      if (next < 0) break;
      prev = cur;
      cur = next;
    }
    if (static_cast<int>(order.size()) == n) break;
    double best = 0;
    int best_node = -1;
    for (int e : endpoints) {
      if (visited[e]) continue;
      const double c = cost(cur, e);
      if (best_node < 0 || c < best) {
        best = c;
        best_node = e;
      }
    }
    start = best_node;
  }
  return order;
}

}  // namespace vigil::tsp
