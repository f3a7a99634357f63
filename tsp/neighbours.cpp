#include "tsp/neighbours.hpp"

#include "tsp/planar_grid.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <tuple>

namespace vigil::tsp {

namespace {

// A candidate with the rank that breaks ties in cost.
struct Ranked {
  int node;
  double cost;
  int tie;
};

// Inserts (j, c) into an array of at most `cap` entries sorted by (cost, tie): the result does
// not depend on the order in which candidates arrive.
void keep_best(std::vector<Ranked>& best, int cap, int j, double c, int tie) {
  if (cap <= 0) return;
  const auto before = [](const Ranked& a, const Ranked& b) { return std::tie(a.cost, a.tie) < std::tie(b.cost, b.tie); };
  const Ranked candidate{j, c, tie};
  if (static_cast<int>(best.size()) == cap && !before(candidate, best.back())) return;
  if (static_cast<int>(best.size()) < cap) best.push_back(candidate);
  else best.back() = candidate;
  for (std::size_t p = best.size() - 1; p > 0 && before(best[p], best[p - 1]); --p) std::swap(best[p - 1], best[p]);
}

int quadrant_of(const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (dx >= 0 && dy > 0) return 0;
  if (dx > 0 && dy <= 0) return 1;
  if (dx <= 0 && dy < 0) return 2;
  if (dx < 0 && dy >= 0) return 3;
  return 0;  // coincident points
}

// The order of every candidate list: by cost, ties by node.
bool by_cost(const Neighbour& a, const Neighbour& b) { return std::tie(a.cost, a.node) < std::tie(b.cost, b.node); }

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
  if (!cost.has_coordinates()) {
    std::vector<Ranked> nearest;
    for (int i = 0; i < n; ++i) {
      nearest.clear();
      for (int j = 0; j < n; ++j)
        if (j != i) keep_best(nearest, k, j, cost(i, j), j);
      for (const Ranked& r : nearest) lists[i].push_back({r.node, r.cost});
    }
    return lists;
  }
  // Planar metrics are monotone in the squared Euclidean distance, so the selection runs on
  // squared distances over the cells of a bucket grid in square rings around the node, until no
  // unvisited point can still enter a list; only the chosen neighbours are costed. Ties in
  // distance (coincident points, lattices) are broken as the x-sorted sweep that came before the
  // grid broke them, so that the lists, and every tour, stay what they were: by rank in
  // (x, index) order, first the points after i in increasing rank, then those before it in
  // decreasing rank.
  const auto& pts = cost.points();
  const PlanarGrid grid(pts);
  std::vector<int> by_x(static_cast<std::size_t>(n));
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(), [&](int a, int b) { return std::tie(pts[a].x, a) < std::tie(pts[b].x, b); });
  std::vector<int> rank(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) rank[by_x[r]] = r;
  const int q = std::max(0, quadrant);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<Ranked> nearest;
  std::vector<Ranked> quad[4];
  // The largest squared distance a list still accepts (infinite while it is not full).
  const auto worst = [](const std::vector<Ranked>& v, int cap) { return static_cast<int>(v.size()) < cap ? kInf : v.back().cost; };
  for (int i = 0; i < n; ++i) {
    nearest.clear();
    for (auto& qq : quad) qq.clear();
    const Point& p = pts[i];
    const auto consider = [&](int j) {
      if (j == i) return;
      const double dx = pts[j].x - p.x, dy = pts[j].y - p.y;
      const double d2 = dx * dx + dy * dy;
      const int tie = rank[j] > rank[i] ? rank[j] - rank[i] : n + rank[i] - rank[j];
      keep_best(nearest, k, j, d2, tie);
      if (q > 0) keep_best(quad[quadrant_of(p, pts[j])], q, j, d2, tie);
    };
    const int cx = grid.column(p.x), cy = grid.row(p.y);
    for (int r = 0;; ++r) {
      grid.visit_ring(cx, cy, r, consider);
      if (grid.covers_all(cx, cy, r)) break;
      // Lower bounds on the distance from p to an unvisited point: overall, and in each quadrant
      // (whose points lie beyond the block only on that quadrant's two sides). A side that already
      // reaches past the bounding box has no point beyond it. The slack absorbs the rounding of
      // the cell assignment, so that a tie at the block's edge is never cut off.
      const PlanarGrid::Block b = grid.block(cx, cy, r);
      const double slack = 1e-9 * (b.right - b.left);
      const double l = b.left_done ? kInf : p.x - b.left, rr = b.right_done ? kInf : b.right - p.x;
      const double lo = b.bottom_done ? kInf : p.y - b.bottom, hi = b.top_done ? kInf : b.top - p.y;
      const auto beyond = [&](double a, double c) {
        const double d = std::max(0.0, std::min(a, c) - slack);
        return d * d;
      };
      bool done = beyond(std::min(l, rr), std::min(lo, hi)) > worst(nearest, k);
      if (done && q > 0) {
        // quadrant_of: 0 = (dx >= 0, dy > 0), 1 = (dx > 0, dy <= 0), 2 = (dx <= 0, dy < 0), 3 = (dx < 0, dy >= 0).
        done = beyond(rr, hi) > worst(quad[0], q) && beyond(rr, lo) > worst(quad[1], q) &&
               beyond(l, lo) > worst(quad[2], q) && beyond(l, hi) > worst(quad[3], q);
      }
      if (done) break;
    }
    std::vector<Neighbour>& out = lists[i];
    for (auto& qq : quad)
      for (const Ranked& r : qq) out.push_back({r.node, r.cost});
    // Fill up to k with the nearest not yet present; quadrant picks may push the list past k.
    for (const Ranked& nb : nearest) {
      if (static_cast<int>(out.size()) >= k) break;
      if (std::none_of(out.begin(), out.end(), [&](const Neighbour& o) { return o.node == nb.node; }))
        out.push_back({nb.node, nb.cost});
    }
    for (Neighbour& nb : out) nb.cost = cost(i, nb.node);
    std::sort(out.begin(), out.end(), by_cost);
  }
  return lists;
}

std::vector<std::vector<Neighbour>> symmetric_closure(std::vector<std::vector<Neighbour>> lists) {
  // The reverse entries are appended in place; each list's own entries are the first `own[i]`.
  std::vector<std::size_t> own(lists.size());
  for (std::size_t i = 0; i < lists.size(); ++i) own[i] = lists[i].size();
  for (std::size_t i = 0; i < lists.size(); ++i)
    for (std::size_t s = 0; s < own[i]; ++s) {
      const Neighbour nb = lists[i][s];  // a copy: the push below may reallocate another list only
      lists[static_cast<std::size_t>(nb.node)].push_back({static_cast<int>(i), nb.cost});
    }
  // Repeats are found by node, not as neighbours in cost order, so that a cost that differed in
  // its last bit between the two directions could not keep both copies.
  const auto by_node = [](const Neighbour& a, const Neighbour& b) { return a.node < b.node; };
  const auto same_node = [](const Neighbour& a, const Neighbour& b) { return a.node == b.node; };
  for (auto& list : lists) {
    std::stable_sort(list.begin(), list.end(), by_node);
    list.erase(std::unique(list.begin(), list.end(), same_node), list.end());
    std::sort(list.begin(), list.end(), by_cost);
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
  std::size_t next_free = 0;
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
    if (cost.metric() == Metric::Callback) {
      // Costs on demand: scanning every free endpoint would ask for O(fragments^2) of them. Join
      // the nearest free endpoint among cur's candidates, else the first free one in node order.
      for (const Neighbour& nb : candidates[cur])
        if (!visited[nb.node] && degree[nb.node] < 2 && (best_node < 0 || nb.cost < best)) best = nb.cost, best_node = nb.node;
      while (best_node < 0 && visited[endpoints[next_free]]) ++next_free;
      start = best_node >= 0 ? best_node : endpoints[next_free];
      continue;
    }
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

std::vector<int> penalised_greedy_tour(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& candidates,
                                       const std::vector<double>& pi) {
  std::vector<std::vector<Neighbour>> penalised = candidates;
  for (std::size_t i = 0; i < penalised.size(); ++i)
    for (Neighbour& nb : penalised[i]) nb.cost += pi[i] + pi[static_cast<std::size_t>(nb.node)];
  return greedy_tour(cost, penalised);
}

}  // namespace vigil::tsp
