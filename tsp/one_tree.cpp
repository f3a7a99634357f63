#include "tsp/one_tree.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "common/clock.hpp"
#include "tsp/frontier_heap.hpp"
#include "tsp/neighbours.hpp"
#include "tsp/planar_grid.hpp"

namespace vigil::tsp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct TreeValue {
  double w = -kInf;  // L(T) - 2 sum(pi)
  bool complete = false;
  double largest = 0;  // the largest edge of the tree on nodes 1..n-1 (under c + pi)
};

// Node 0's two cheapest edges, offered one at a time (ties keep the earlier one).
struct TwoCheapest {
  double e1 = kInf, e2 = kInf;
  int j1 = -1, j2 = -1;
  void offer(double c, int v) {
    if (c < e1) {
      e2 = e1, j2 = j1;
      e1 = c, j1 = v;
    } else if (c < e2) {
      e2 = c, j2 = v;
    }
  }
};

// The 1-tree from a spanning tree of nodes 1..n-1 of weight `total` and node 0's two cheapest
// edges: its value L(T) - 2 sum(pi), with degree[] completed.
TreeValue with_node_zero(double total, const TwoCheapest& zero, const std::vector<double>& pi, std::vector<int>& degree,
                         double largest) {
  total += zero.e1 + zero.e2;
  degree[0] = 2;
  ++degree[zero.j1];
  ++degree[zero.j2];
  double sum_pi = 0;
  for (double p : pi) sum_pi += p;
  return {total - 2 * sum_pi, true, largest};
}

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
  TwoCheapest zero;
  for (int v = 1; v < n; ++v) zero.offer(cost(0, v) + pi[0] + pi[v], v);
  return with_node_zero(total, zero, pi, degree, 0);
}

// The sparse graph of the iterations for n > 150, in compressed rows with the edges to node 0
// left out (Prim spans nodes 1..n-1; node 0 takes its two cheapest edges from its own list), and
// Prim's arrays kept from one iteration to the next. The same edges in the same order as the lists
// it is built from, and the heap pops by (key, node), so the trees and penalties are the ones of
// the lists and per-iteration arrays before. With FrontierHeap's inline keys the bound takes
// 0.81-0.87x its time before, with the same bounds (scripts/tsp-ab against 9efb585's build
// on rw1621, lu980, fnl4461, u2000, c2000, u5000, u10000; README, "The bound's cost").
class SparseOneTree {
 public:
  // Takes the lists by value: the caller moves them in, and they go once the rows are built.
  explicit SparseOneTree(std::vector<std::vector<Neighbour>> adj)
      : n_(static_cast<int>(adj.size())),
        zero_(adj.empty() ? std::vector<Neighbour>{} : adj[0]),
        key_(static_cast<std::size_t>(n_)),
        parent_(static_cast<std::size_t>(n_)),
        heap_(n_) {
    first_.reserve(static_cast<std::size_t>(n_) + 1);
    first_.push_back(0);
    for (int u = 0; u < n_; ++u) {
      if (u > 0)
        for (const Neighbour& nb : adj[static_cast<std::size_t>(u)])
          if (nb.node != 0) {
            head_.push_back(nb.node);
            cost_.push_back(nb.cost);
          }
      first_.push_back(static_cast<int>(head_.size()));
    }
  }

  // The minimum 1-tree of the graph under c(i,j) + pi_i + pi_j; fills degree[]. Not complete when
  // the graph does not span nodes 1..n-1 or node 0 has fewer than two edges.
  TreeValue operator()(const std::vector<double>& pi, std::vector<int>& degree) {
    const int n = n_;
    std::fill(degree.begin(), degree.end(), 0);
    std::fill(key_.begin(), key_.end(), kInf);
    std::fill(parent_.begin(), parent_.end(), -1);
    key_[1] = 0;
    heap_.push_or_decrease(1, 0.0);
    double total = 0, largest = 0;
    int count = 0;
    while (!heap_.empty()) {
      const int u = heap_.pop();
      const double k = key_[u];
      // In the tree from now on: no edge can lower a key of -inf, so the loop below needs no
      // separate in-tree test (one load and branch less per edge: 12-15 % of the bound's time on
      // rw1621, lu980 and fnl4461).
      key_[u] = -kInf;
      ++count;
      if (parent_[u] >= 0) {
        total += k;
        largest = std::max(largest, k);
        ++degree[u];
        ++degree[parent_[u]];
      }
      const double pi_u = pi[u];
      for (int e = first_[u], stop = first_[u + 1]; e < stop; ++e) {
        const int v = head_[e];
        const double c = cost_[e] + pi_u + pi[v];
        if (c < key_[v]) {
          key_[v] = c;
          parent_[v] = u;
          heap_.push_or_decrease(v, c);
        }
      }
    }
    if (count < n - 1) return {-kInf, false};
    TwoCheapest zero;
    for (const Neighbour& nb : zero_) zero.offer(nb.cost + pi[0] + pi[nb.node], nb.node);
    if (zero.j2 < 0) return {-kInf, false};
    return with_node_zero(total, zero, pi, degree, largest);
  }

 private:
  int n_;
  std::vector<int> first_;   // node u's edges are head_/cost_[first_[u] .. first_[u + 1])
  std::vector<int> head_;
  std::vector<double> cost_;
  std::vector<Neighbour> zero_;  // node 0's edges
  std::vector<double> key_;  // -inf once in the tree
  std::vector<int> parent_;
  FrontierHeap heap_;
};

// The largest Euclidean distance between two points whose cost is at most c (planar metrics are
// non-decreasing in it): EUC_2D rounds to nearest, CEIL_2D up, ATT is ceil-ish of e / sqrt(10).
double euclidean_radius(Metric metric, double c) {
  double r = c;
  if (metric == Metric::Euc2D) r = c + 0.5;
  else if (metric == Metric::Att) r = std::sqrt(10.0) * (c + 1.0);
  return r * (1 + 1e-9) + 1e-9;
}

// The exact minimum 1-tree under c(i,j) + pi_i + pi_j for planar costs, without all n^2 pairs.
// The minimum spanning tree of the sparse graph on nodes 1..n-1 (candidates and tour edges, so
// connected) has a largest edge B (`largest`, from sparse_one_tree). Every edge of the complete graph's minimum spanning tree is a
// cheapest edge across some cut, which the sparse tree also crosses with an edge of at most B, so
// it weighs at most B; hence the spanning tree of the edges of weight <= B alone is a minimum one
// of the complete graph. Such an edge has c(u,v) <= B - pi_u - min(pi), so a grid search around
// u within that Euclidean radius finds them all. Returns false (and leaves `w` alone) when that
// edge set would exceed `max_edges`, e.g. for tight clusters far apart; the caller then runs Prim
// over all pairs.
bool planar_one_tree(const CostFunction& cost, double largest, const std::vector<double>& pi, std::size_t max_edges,
                     double& w) {
  const int n = cost.size();
  double pi_min = kInf;
  for (int v = 1; v < n; ++v) pi_min = std::min(pi_min, pi[v]);

  struct Edge {
    double c;
    int a, b;
  };
  std::vector<Edge> edges;
  const auto& pts = cost.points();
  const PlanarGrid grid(pts);
  for (int u = 1; u < n; ++u) {
    const double reach = largest - pi[u] - pi_min;
    if (reach < 0) continue;
    const double radius = euclidean_radius(cost.metric(), reach);
    const Point& p = pts[u];
    const int cx = grid.column(p.x), cy = grid.row(p.y);
    bool too_many = false;
    for (int r = 0;; ++r) {
      grid.visit_ring(cx, cy, r, [&](int v) {
        if (v <= u) return;  // each pair once, node 0 apart
        const double dx = pts[v].x - p.x, dy = pts[v].y - p.y;
        if (dx * dx + dy * dy > radius * radius) return;
        const double c = cost(u, v) + pi[u] + pi[v];
        if (c <= largest) edges.push_back({c, u, v});
      });
      if (edges.size() > max_edges) {
        too_many = true;
        break;
      }
      if (grid.covers_all(cx, cy, r)) break;
      const PlanarGrid::Block b = grid.block(cx, cy, r);
      const double slack = 1e-9 * (b.right - b.left);
      double beyond = kInf;
      if (!b.left_done) beyond = std::min(beyond, p.x - b.left);
      if (!b.right_done) beyond = std::min(beyond, b.right - p.x);
      if (!b.bottom_done) beyond = std::min(beyond, p.y - b.bottom);
      if (!b.top_done) beyond = std::min(beyond, b.top - p.y);
      if (beyond - slack > radius) break;
    }
    if (too_many) return false;
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return std::tie(x.c, x.a, x.b) < std::tie(y.c, y.a, y.b); });
  std::vector<int> parent(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) parent[i] = i;
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  double total = 0;
  int joined = 0;
  for (const Edge& e : edges) {
    const int a = find(e.a), b = find(e.b);
    if (a == b) continue;
    parent[a] = b;
    total += e.c;
    if (++joined == n - 2) break;
  }
  if (joined != n - 2) return false;  // cannot happen by the argument above; Prim decides then
  TwoCheapest zero;
  for (int v = 1; v < n; ++v) zero.offer(cost(0, v) + pi[0] + pi[v], v);
  double sum_pi = 0;
  for (double x : pi) sum_pi += x;
  w = total + zero.e1 + zero.e2 - 2 * sum_pi;
  return true;
}

double round_bound(const CostFunction& cost, double w) {
  // Optimal tours of integral instances have integral length; 1e-6 absorbs summation noise.
  return cost.integral() ? std::ceil(w - 1e-6) : w;
}

// The sparse graph of the iterations: `adj` closed under symmetry (Prim relaxes the edges of the
// node it adds, so an edge listed at one end only would be missed from the other), with the edges
// of `tour` added, which keeps it connected.
std::vector<std::vector<Neighbour>> iteration_graph(const CostFunction& cost, std::vector<std::vector<Neighbour>> adj,
                                                    const std::vector<int>& tour) {
  const int n = static_cast<int>(adj.size());
  auto add = [&](int a, int b) {
    for (const Neighbour& nb : adj[a])
      if (nb.node == b) return;
    adj[a].push_back({b, cost(a, b)});
  };
  for (int a = 0; a < n; ++a)
    for (std::size_t s = 0; s < adj[a].size(); ++s) add(adj[a][s].node, a);
  for (int i = 0; i < n; ++i) {
    add(tour[i], tour[(i + 1) % n]);
    add(tour[(i + 1) % n], tour[i]);
  }
  return adj;
}

struct Ascent {
  double best_w = -kInf;     // the largest 1-tree value L(T) - 2 sum(pi) met (of the graph iterated on)
  std::vector<double> best_pi;
  int iterations = 0;
  bool tour_found = false;   // a 1-tree with every degree 2 (a tour) was met
};

// The subgradient ascent (Held and Karp 1971; steps after Volgenant and Jonker 1982): at most
// `max_iterations` 1-trees by `one_tree(pi, degree)`, steered by the upper bound `ub`, the step
// halving after `period` iterations without a better value; `out_of_time()` ends it early.
template <class OneTree, class OutOfTime>
Ascent ascend(const CostFunction& cost, OneTree&& one_tree, double ub, int max_iterations, int period,
              OutOfTime&& out_of_time) {
  const int n = cost.size();
  Ascent a;
  std::vector<double> pi(static_cast<std::size_t>(n), 0.0);
  a.best_pi = pi;
  std::vector<int> degree(static_cast<std::size_t>(n), 0);
  std::vector<double> last_g(static_cast<std::size_t>(n), 0.0);
  double lambda = 2.0;
  int since_improvement = 0;
  bool first = true;
  for (int iter = 0; iter < max_iterations; ++iter) {
    const TreeValue tv = one_tree(pi, degree);
    ++a.iterations;
    if (!tv.complete) break;  // cannot happen with tour edges in the graph; the exact check follows
    if (a.best_w == -kInf || tv.w > a.best_w + 1e-9 * std::abs(a.best_w)) {
      a.best_w = tv.w;
      a.best_pi = pi;
      since_improvement = 0;
    } else if (++since_improvement >= period) {
      lambda *= 0.5;
      since_improvement = 0;
    }
    double norm = 0;
    for (int i = 0; i < n; ++i) norm += double(degree[i] - 2) * double(degree[i] - 2);
    if (norm == 0) {
      a.tour_found = true;
      break;
    }
    if (round_bound(cost, a.best_w) >= ub || lambda < 1e-5) break;
    if (out_of_time()) break;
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
  return a;
}

// The step halves after `period` iterations without a better bound. A period of at most 15 and
// 300 iterations on the sparse graph (n > 150) are measured (at 7c06433, 40 and
// 3e6 / n, the bound cost 1-3x the tour search at n ~ 1,000): on lu980, rw1621 and 2,000-node
// uniform and clustered instances 300 iterations end within 0.03-0.25 points of the gap that
// running until the step vanishes reaches (1,000-2,400 iterations), at 0.25-0.45x the search
// time. Stopping early cannot make the bound invalid: every penalty vector pi gives one, as
// every tour is a 1-tree whose weight under c + pi exceeds its length by exactly 2 sum(pi), and
// the value returned is re-evaluated exactly over the complete graph (one_tree_bound).
int bound_period(int n) { return std::clamp(n / 20, 10, 15); }
constexpr int kSparseIterations = 300;

}  // namespace

OneTreeBound one_tree_bound(const CostFunction& cost, const OneTreeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = vigil::process_cpu_seconds();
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
  std::vector<std::vector<Neighbour>> adj;  // the sparse graph (n > 150): candidates and tour edges
  std::vector<int> tour = options.tour;
  double ub = options.upper_bound;
  if (!dense || ub <= 0) {
    auto cand = candidate_lists(cost, 10, 2);
    if (static_cast<int>(tour.size()) != n) tour = greedy_tour(cost, cand);
    if (ub <= 0) ub = tour_length(cost, tour);
    if (!dense) adj = iteration_graph(cost, std::move(cand), tour);
  }

  SparseOneTree sparse_one_tree(std::move(adj));  // empty (unused) for dense n
  const int max_iterations = options.max_iterations > 0 ? options.max_iterations
                             : dense                    ? std::clamp(3'000'000 / std::max(n, 1), 100, 3000)
                                                        : kSparseIterations;
  const auto out_of_time = [&] {
    return options.time_limit > 0 &&
           (options.cpu_clock ? vigil::process_cpu_seconds() - cpu_start
                              : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()) >
               options.time_limit;
  };
  const auto one_tree = [&](const std::vector<double>& pi, std::vector<int>& degree) {
    return dense ? dense_one_tree(cost, pi, degree) : sparse_one_tree(pi, degree);
  };
  const Ascent ascent = ascend(cost, one_tree, ub, max_iterations, bound_period(n), out_of_time);
  result.iterations = ascent.iterations;
  result.tour_found = dense && ascent.tour_found;
  const std::vector<double>& best_pi = ascent.best_pi;
  double w = ascent.best_w;
  // Exact over the complete graph: a valid bound for these penalties (the iterations above ran on
  // the sparse graph, whose 1-tree may weigh more than the complete graph's).
  if (!dense) {
    std::vector<int> degree(static_cast<std::size_t>(n), 0);
    const std::size_t max_edges = 64 * static_cast<std::size_t>(n);
    if (cost.has_coordinates()) {
      const TreeValue sparse = sparse_one_tree(best_pi, degree);
      result.planar_final = sparse.complete && planar_one_tree(cost, sparse.largest, best_pi, max_edges, w);
    }
    if (!result.planar_final) w = dense_one_tree(cost, best_pi, degree).w;
  }
  result.bound = round_bound(cost, w);
  result.pi = best_pi;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<double> start_penalties(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& graph,
                                    const std::vector<int>& tour, const std::function<bool()>& stop) {
  const int n = cost.size();
  if (n <= 3) return std::vector<double>(static_cast<std::size_t>(n), 0.0);
  SparseOneTree sparse_one_tree(iteration_graph(cost, graph, tour));
  const Ascent ascent = ascend(cost, sparse_one_tree, tour_length(cost, tour), kStartIterations,
                               (bound_period(n) + 1) / 2, [&] { return stop && stop(); });
  return ascent.best_pi;
}

}  // namespace vigil::tsp
