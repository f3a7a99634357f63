#include "distance/tour.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <future>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>

#include "common/clock.hpp"
#include "tsp/one_tree.hpp"

namespace vigil::distance {

namespace {

DisconnectedWorkspace disconnected(int i, int j) {
  return DisconnectedWorkspace("guards[" + std::to_string(i) + "] and guards[" + std::to_string(j) +
                               "] lie in different connected parts of the workspace: no closed tour");
}

// §7 "Integer edge costs": the solver sees shortest-path lengths in whole millimetres.
double millimetres(double metres) { return std::round(metres * 1000.0); }

// The solver's costs in sparse mode. The graph stays the paper's complete one (§2: "Without loss
// of generality G(V, E) is assumed to be complete."): every pair has its cost, only computed when
// the solver asks, not stored. Lookup order: a guard's candidate list first (it holds the costs the
// solver asks for most), then a direct-mapped cache of fixed size O(n), then the exact length
// computed on demand. Every answer is the computed value, so what the cache holds never changes
// a result, only the time.
class OnDemandCosts {
 public:
  OnDemandCosts(const GuardDistances& distances, const std::vector<std::vector<tsp::Neighbour>>& candidates)
      : distances_(distances), candidates_(candidates) {
    // 64 slots (1 KiB) per guard for LK's queries off the candidate lists (closing edges, kick
    // edges).
    std::size_t slots = 1 << 16;
    while (slots < 64 * static_cast<std::size_t>(distances.size())) slots *= 2;
    keys_.assign(slots, 0);
    values_.assign(slots, 0.0);
  }
  double operator()(int i, int j) {
    if (i == j) return 0.0;
    for (const tsp::Neighbour& nb : candidates_[i])
      if (nb.node == j) return ++hits_, nb.cost;
    const auto a = static_cast<std::uint64_t>(std::min(i, j)), b = static_cast<std::uint64_t>(std::max(i, j));
    const std::uint64_t key = (a << 32 | b) + 1;  // 0 marks an empty slot
    const std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & (keys_.size() - 1);
    if (keys_[slot] == key) return ++hits_, values_[slot];
    ++evaluations_;
    const double c = millimetres(distances_.distance(i, j));
    keys_[slot] = key;
    values_[slot] = c;
    return c;
  }
  std::size_t hits() const { return hits_; }
  std::size_t evaluations() const { return evaluations_; }

 private:
  const GuardDistances& distances_;
  const std::vector<std::vector<tsp::Neighbour>>& candidates_;
  std::vector<std::uint64_t> keys_;
  std::vector<double> values_;
  std::size_t hits_ = 0, evaluations_ = 0;
};

// The k guards nearest to each guard by shortest-path length, plus the nearest in each quadrant.
// Guard i examines the `euclidean_neighbours` guards nearest to it in the plane and the
// `quadrant` nearest per quadrant, costs each by its exact shortest path, and keeps the quadrant
// picks and the k shortest. Since no path is shorter than the segment, a guard j outside the
// examined set has sp(i, j) >= |g_i g_j| >= r_i, the distance of the farthest of the plain
// nearest; so when the k-th shortest path found is <= r_i the list is provably the k nearest by
// shortest path (counted as certified), otherwise the best among those examined.
std::vector<std::vector<tsp::Neighbour>> sparse_candidates(const GuardDistances& distances,
                                                           const SparseTourOptions& options, SparseTourStats& stats) {
  const int n = distances.size();
  std::vector<tsp::Point> points;
  points.reserve(static_cast<std::size_t>(n));
  for (const Point& g : distances.guards()) points.push_back({g.x, g.y});
  const tsp::CostFunction euclidean(tsp::Metric::Euclidean, points);
  const auto nearest = tsp::candidate_lists(euclidean, std::max(1, options.euclidean_neighbours), 0);
  const auto quadrant = tsp::candidate_lists(euclidean, 1, std::max(0, options.quadrant));
  const int k = std::max(1, options.neighbours);
  std::vector<std::vector<tsp::Neighbour>> lists(static_cast<std::size_t>(n));
  struct Examined {
    int node;
    double metres;
    bool quadrant;
  };
  std::vector<Examined> examined;
  for (int i = 0; i < n; ++i) {
    examined.clear();
    for (const tsp::Neighbour& nb : nearest[i]) examined.push_back({nb.node, distances.distance(i, nb.node), false});
    for (const tsp::Neighbour& nb : quadrant[i]) {
      const auto it = std::find_if(examined.begin(), examined.end(), [&](const Examined& e) { return e.node == nb.node; });
      if (it != examined.end()) it->quadrant = true;
      else examined.push_back({nb.node, distances.distance(i, nb.node), true});
    }
    stats.distance_evaluations += examined.size();
    std::sort(examined.begin(), examined.end(),
              [](const Examined& a, const Examined& b) { return std::tie(a.metres, a.node) < std::tie(b.metres, b.node); });
    const double r = nearest[i].empty() ? 0.0 : nearest[i].back().cost;
    const bool all = static_cast<int>(nearest[i].size()) == n - 1;
    if (all || (static_cast<int>(examined.size()) >= k && examined[static_cast<std::size_t>(k) - 1].metres <= r))
      ++stats.certified_lists;
    auto& list = lists[i];
    for (std::size_t e = 0; e < examined.size(); ++e)
      if ((static_cast<int>(e) < k || examined[e].quadrant) && std::isfinite(examined[e].metres))
        list.push_back({examined[e].node, millimetres(examined[e].metres)});
    std::sort(list.begin(), list.end(),
              [](const tsp::Neighbour& a, const tsp::Neighbour& b) { return std::tie(a.cost, a.node) < std::tie(b.cost, b.node); });
    stats.candidate_edges += list.size();
  }
  return lists;
}

// An upper bound on every shortest path in millimetres: a shortest path bends only at roadmap
// nodes, each at most once, so it has at most R + 1 segments, each inside the bounding box of
// the guards and nodes.
double largest_cost(const GuardDistances& distances) {
  double x0 = distances.guards().front().x, x1 = x0, y0 = distances.guards().front().y, y1 = y0;
  const auto extend = [&](Point p) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  };
  for (const Point& g : distances.guards()) extend(g);
  for (const RoadmapNode& v : distances.nodes()) extend(v.position);
  return (static_cast<double>(distances.nodes().size()) + 1.0) * std::hypot(x1 - x0, y1 - y0) * 1000.0 + 1.0;
}

void solve_dense(const GuardDistances& distances, const tsp::LkOptions& options, InspectionTour& tour) {
  const int n = distances.size();
  tsp::DistanceMatrix mm(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) mm.set(i, j, millimetres(distances(i, j)));
  const tsp::TspResult result = tsp::solve_tsp(mm, options);
  tour.order = result.order;
  tour.exact = result.exact;
  tour.lower_bound = std::max(0.0, result.lower_bound - 0.5 * n) / 1000.0;
  tour.lower_bound_kind = result.exact ? "held_karp_optimum" : "shortest_path_one_tree";
}

void solve_sparse(const GuardDistances& distances, const tsp::LkOptions& options, const SparseTourOptions& sparse,
                  InspectionTour& tour) {
  const int n = distances.size();
  auto start = Clock::now();
  const auto candidates = sparse_candidates(distances, sparse, tour.sparse);
  tour.sparse.candidates_s = seconds_since(start);
  // The bound depends on the guards only, so it runs on the second core while the solver runs:
  // one_tree_bound steers its steps with its own greedy tour on the Euclidean candidates, and
  // gives the same value on every run (its iteration budget depends on n alone).
  std::vector<tsp::Point> points;
  points.reserve(static_cast<std::size_t>(n));
  for (const Point& g : distances.guards()) points.push_back({g.x, g.y});
  const tsp::CostFunction euclidean(tsp::Metric::Euclidean, std::move(points));
  std::future<tsp::OneTreeBound> bound;
  if (options.lower_bound && n > 12)
    bound = std::async(std::launch::async, [&euclidean, &options, &tour] {
      const auto bound_start = Clock::now();
      tsp::OneTreeOptions bo;
      bo.time_limit = options.bound_time_limit;
      auto b = tsp::one_tree_bound(euclidean, bo);
      tour.sparse.bound_s = seconds_since(bound_start);
      return b;
    });
  auto costs = std::make_shared<OnDemandCosts>(distances, candidates);
  const tsp::CostFunction cost(n, [costs](int i, int j) { return (*costs)(i, j); }, true, largest_cost(distances));
  tsp::LkOptions lk = options;
  lk.lower_bound = false;  // the 1-tree over all n^2 shortest paths is what sparse mode avoids
  const tsp::TspResult result = tsp::solve_tsp(cost, candidates, lk);
  const tsp::OneTreeBound euclidean_bound = bound.valid() ? bound.get() : tsp::OneTreeBound{};
  tour.order = result.order;
  tour.exact = result.exact;
  tour.sparse.cache_hits = costs->hits();
  tour.sparse.distance_evaluations += costs->evaluations();
  if (result.exact) {
    tour.lower_bound = std::max(0.0, result.lower_bound - 0.5 * n) / 1000.0;
    tour.lower_bound_kind = "held_karp_optimum";
    return;
  }
  // The bound. No path in W between two guards is shorter than the segment between them, so
  // every closed tour is at least as long under the Euclidean distances as under the shortest
  // paths, and the optimal shortest-path tour is at least the optimal Euclidean tour. Any
  // Held-Karp 1-tree value of the Euclidean costs (min 1-tree under c + pi, less 2 sum pi) bounds
  // the latter, a tour being a 1-tree. one_tree_bound's final value is the exact minimum 1-tree
  // over the complete Euclidean graph (Prim over all n^2 pairs, costs on the fly, O(n) memory),
  // not over a subgraph: a 1-tree over the sparse candidate graph would not be a bound, its MST
  // can exceed the complete graph's. In metres, unrounded: no n/2 mm correction is needed.
  tour.lower_bound = std::max(0.0, euclidean_bound.bound);
  tour.lower_bound_kind = "euclidean_one_tree";
}

}  // namespace

InspectionTour inspection_tour(const GuardDistances& distances, const tsp::LkOptions& options,
                               const SparseTourOptions& sparse) {
  InspectionTour tour;
  const int n = distances.size();
  if (n == 0) return tour;
  if (distances.dense()) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (!std::isfinite(distances(i, j))) throw disconnected(i, j);
  } else {
    // The shortest-path metric is symmetric and obeys the triangle inequality, so all guards lie
    // in one part of W iff guard 0 reaches every other; the first pair the dense scan would
    // report is then (0, j) for the first j it does not reach.
    for (int j = 1; j < n; ++j)
      if (!std::isfinite(distances.distance(0, j))) throw disconnected(0, j);
  }
  const auto start = Clock::now();
  if (n <= 3) {
    // Every closed tour over at most three nodes has the same length.
    for (int i = 0; i < n; ++i) tour.order.push_back(i);
    tour.exact = true;
    tour.lower_bound_kind = "exact";
  } else if (distances.dense()) {
    solve_dense(distances, options, tour);
  } else {
    solve_sparse(distances, options, sparse, tour);
  }
  tour.solve_seconds = seconds_since(start);

  const auto& guards = distances.guards();
  tour.path.push_back(guards[tour.order.front()]);
  if (n >= 2) {
    for (int k = 0; k < n; ++k) {
      const auto leg = distances.path(tour.order[k], tour.order[(k + 1) % n]);
      for (std::size_t m = 1; m < leg.size(); ++m)
        if (!(tour.path.back() == leg[m])) tour.path.push_back(leg[m]);
    }
  }
  if (tour.path.size() == 1) tour.path.push_back(tour.path.front());
  tour.length = polyline_length(tour.path);
  if (n <= 3) tour.lower_bound = tour.length;  // the only tour is optimal
  if (!distances.dense()) tour.lower_bound = std::min(tour.lower_bound, tour.length);
  return tour;
}

std::string check_tour(const GuardDistances& distances, const InspectionTour& tour) {
  const int n = distances.size();
  if (n == 0) return tour.order.empty() && tour.path.empty() ? "" : "a tour over no guards";
  if (!tsp::is_permutation_of(tour.order, n)) return "the order does not visit every guard exactly once";
  if (tour.path.size() < 2 || !(tour.path.front() == tour.path.back())) return "the path is not closed";
  for (std::size_t k = 1; k < tour.path.size(); ++k)
    if (!distances.walker().contains(tour.path[k - 1], tour.path[k]))
      return "path segment " + std::to_string(k - 1) + " leaves the workspace";
  std::size_t at = 0;
  for (int g : tour.order) {
    while (at < tour.path.size() && !(tour.path[at] == distances.guards()[g])) ++at;
    if (at == tour.path.size()) return "guards[" + std::to_string(g) + "] is not on the path in tour order";
  }
  if (polyline_length(tour.path) != tour.length) return "the length is not the path's";
  return "";
}

}  // namespace vigil::distance
