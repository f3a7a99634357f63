#include "tsp/one_tree.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "tsp/neighbours.hpp"

namespace vigil::tsp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct TreeValue {
  double w = -kInf;  // L(T) - 2 sum(pi)
  bool complete = false;
};

// Exact minimum 1-tree under c(i,j) + pi_i + pi_j: Prim on nodes 1..n-1, then the two cheapest
// edges at node 0 (the special node). Fills degree[].
TreeValue dense_one_tree(const CostFunction& cost, const std::vector<double>& pi, std::vector<int>& degree) {
  const int n = cost.size();
  std::fill(degree.begin(), degree.end(), 0);
  std::vector<double> key(static_cast<std::size_t>(n), kInf);
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  std::vector<char> in_tree(static_cast<std::size_t>(n), 0);
  double total = 0;
  int u = 1;
  in_tree[1] = 1;
  for (int added = 1; added < n - 1; ++added) {
    int best = -1;
    double best_key = kInf;
    for (int v = 1; v < n; ++v) {
      if (in_tree[v]) continue;
      const double c = cost(u, v) + pi[u] + pi[v];
      if (c < key[v]) {
        key[v] = c;
        parent[v] = u;
      }
      if (key[v] < best_key) {
        best_key = key[v];
        best = v;
      }
    }
    in_tree[best] = 1;
    total += best_key;
    ++degree[best];
    ++degree[parent[best]];
    u = best;
  }
  double e1 = kInf, e2 = kInf;
  int j1 = -1, j2 = -1;
  for (int v = 1; v < n; ++v) {
    const double c = cost(0, v) + pi[0] + pi[v];
    if (c < e1) {
      e2 = e1, j2 = j1;
      e1 = c, j1 = v;
    } else if (c < e2) {
      e2 = c, j2 = v;
    }
  }
  total += e1 + e2;
  degree[0] = 2;
  ++degree[j1];
  ++degree[j2];
  double sum_pi = 0;
  for (double p : pi) sum_pi += p;
  return {total - 2 * sum_pi, true};
}

struct SparseGraph {
  std::vector<std::vector<Neighbour>> adj;
};

TreeValue sparse_one_tree(const SparseGraph& g, const std::vector<double>& pi, std::vector<int>& degree) {
  const int n = static_cast<int>(g.adj.size());
  std::fill(degree.begin(), degree.end(), 0);
  std::vector<double> key(static_cast<std::size_t>(n), kInf);
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  std::vector<char> in_tree(static_cast<std::size_t>(n), 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  key[1] = 0;
  heap.push({0.0, 1});
  double total = 0;
  int count = 0;
  while (!heap.empty()) {
    const auto [k, u] = heap.top();
    heap.pop();
    if (in_tree[u] || k > key[u]) continue;
    in_tree[u] = 1;
    ++count;
    if (parent[u] >= 0) {
      total += k;
      ++degree[u];
      ++degree[parent[u]];
    }
    for (const Neighbour& nb : g.adj[u]) {
      const int v = nb.node;
      if (v == 0 || in_tree[v]) continue;
      const double c = nb.cost + pi[u] + pi[v];
      if (c < key[v]) {
        key[v] = c;
        parent[v] = u;
        heap.push({c, v});
      }
    }
  }
  if (count < n - 1) return {-kInf, false};
  double e1 = kInf, e2 = kInf;
  int j1 = -1, j2 = -1;
  for (const Neighbour& nb : g.adj[0]) {
    const double c = nb.cost + pi[0] + pi[nb.node];
    if (c < e1) {
      e2 = e1, j2 = j1;
      e1 = c, j1 = nb.node;
    } else if (c < e2) {
      e2 = c, j2 = nb.node;
    }
  }
  if (j2 < 0) return {-kInf, false};
  total += e1 + e2;
  degree[0] = 2;
  ++degree[j1];
  ++degree[j2];
  double sum_pi = 0;
  for (double p : pi) sum_pi += p;
  return {total - 2 * sum_pi, true};
}

double round_bound(const CostFunction& cost, double w) {
  // Optimal tours of integral instances have integral length; 1e-6 absorbs summation noise.
  return cost.integral() ? std::ceil(w - 1e-6) : w;
}

}  // namespace

OneTreeBound one_tree_bound(const CostFunction& cost, const OneTreeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int n = cost.size();
  OneTreeBound result;
  result.pi.assign(static_cast<std::size_t>(n), 0.0);
  if (n <= 1) return result;
  if (n == 2) {
    result.bound = 2 * cost(0, 1);
    result.tour_found = true;
    return result;
  }
  if (n == 3) {
    result.bound = cost(0, 1) + cost(1, 2) + cost(2, 0);
    result.tour_found = true;
    return result;
  }
  const bool dense = n <= 150;
  SparseGraph graph;
  std::vector<int> tour = options.tour;
  double ub = options.upper_bound;
  if (!dense || ub <= 0) {
    auto cand = candidate_lists(cost, 10, 2);
    if (static_cast<int>(tour.size()) != n) tour = greedy_tour(cost, cand);
    if (ub <= 0) ub = tour_length(cost, tour);
    if (!dense) {
      graph.adj = std::move(cand);
      auto add = [&](int a, int b) {
        for (const Neighbour& nb : graph.adj[a])
          if (nb.node == b) return;
        graph.adj[a].push_back({b, cost(a, b)});
      };
      for (int a = 0; a < n; ++a)
        for (std::size_t s = 0; s < graph.adj[a].size(); ++s) add(graph.adj[a][s].node, a);
      for (int i = 0; i < n; ++i) {
        add(tour[i], tour[(i + 1) % n]);
        add(tour[(i + 1) % n], tour[i]);
      }
    }
  }

  std::vector<double> pi(static_cast<std::size_t>(n), 0.0), best_pi = pi;
  std::vector<int> degree(static_cast<std::size_t>(n), 0);
  std::vector<double> last_g(static_cast<std::size_t>(n), 0.0);
  double best_w = -kInf;
  double lambda = 2.0;
  const int period = std::clamp(n / 20, 10, 40);
  int since_improvement = 0;
  bool first = true;
  const int max_iterations =
      options.max_iterations > 0 ? options.max_iterations : std::clamp(3'000'000 / std::max(n, 1), 100, 3000);
  for (int iter = 0; iter < max_iterations; ++iter) {
    const TreeValue tv = dense ? dense_one_tree(cost, pi, degree) : sparse_one_tree(graph, pi, degree);
    ++result.iterations;
    if (!tv.complete) break;  // cannot happen with tour edges in the graph; the exact check follows
    if (best_w == -kInf || tv.w > best_w + 1e-9 * std::abs(best_w)) {
      best_w = tv.w;
      best_pi = pi;
      since_improvement = 0;
    } else if (++since_improvement >= period) {
      lambda *= 0.5;
      since_improvement = 0;
    }
    double norm = 0;
    for (int i = 0; i < n; ++i) norm += double(degree[i] - 2) * double(degree[i] - 2);
    if (norm == 0) {
      result.tour_found = dense;
      break;
    }
    if (round_bound(cost, best_w) >= ub || lambda < 1e-5) break;
    if (options.time_limit > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.time_limit)
      break;
    const double t = lambda * (ub - tv.w) / norm;
    for (int i = 0; i < n; ++i) {
      const double g = degree[i] - 2;
      // Volgenant-Jonker: mix in the previous subgradient to damp zig-zagging.
      const double dir = first ? g : 0.7 * g + 0.3 * last_g[i];
      pi[i] += t * dir;
      last_g[i] = g;
    }
    first = false;
  }
  double w = best_w;
  if (!dense) w = dense_one_tree(cost, best_pi, degree).w;  // exact: a valid bound for these penalties
  result.bound = round_bound(cost, w);
  result.pi = best_pi;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace vigil::tsp
