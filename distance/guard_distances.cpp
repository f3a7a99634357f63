#include "distance/guard_distances.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/clock.hpp"
#include "geometry/errors.hpp"

namespace vigil::distance {

using geometry::orientation;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double polyline_length(const std::vector<Point>& polyline) {
  double sum = 0;
  for (std::size_t k = 1; k < polyline.size(); ++k) sum += geometry::distance(polyline[k - 1], polyline[k]);
  return sum;
}

std::vector<RoadmapNode> roadmap_nodes(const TriangleMesh& mesh) {
  int vertex_count = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int v : mesh.triangle(static_cast<int>(t))) vertex_count = std::max(vertex_count, v + 1);
  std::vector<RoadmapNode> nodes;
  for (int v = 0; v < vertex_count; ++v) {
    const auto fans = mesh.fans_around_vertex(v);
    if (fans.empty()) continue;
    const Point pv = mesh.vertex(v);
    if (fans.size() > 1) {
      nodes.push_back({pv, v, true, pv, pv});
      continue;
    }
    const auto& fan = fans.front();
    auto corner = [&](int t) {
      const auto& tri = mesh.triangle(t);
      return tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
    };
    const int t0 = fan.front(), tl = fan.back();
    const int k0 = corner(t0), kl = corner(tl);
    if (mesh.neighbor(t0, k0) == tl && fan.size() > 1) continue;  // closed fan: v is not on a wall
    const int first = mesh.triangle(t0)[(k0 + 1) % 3], last = mesh.triangle(tl)[(kl + 2) % 3];
    const Point e1 = mesh.vertex(first), e2 = mesh.vertex(last);
    // The free wedge sweeps counter-clockwise from v->e1 to v->e2; it exceeds pi (reflex) when e2
    // is right of v->e1, or is a full turn when both rays are the same wall (a spike).
    if (orientation(pv, e1, e2) < 0 || first == last) nodes.push_back({pv, v, false, e1, e2});
  }
  return nodes;
}

bool GuardDistances::tangent(int node, Point from) const {
  const RoadmapNode& n = nodes_[node];
  if (!options_.tangent_pruning || n.pinch || from == n.position) return true;
  // The blocked wedge at a reflex vertex is convex, so the line from->node avoids its interior
  // iff both boundary neighbours lie on one (closed) side of the line.
  return orientation(from, n.position, n.ray_first) * orientation(from, n.position, n.ray_last) >= 0;
}

GuardDistances::GuardDistances(const TriangleMesh& mesh, std::vector<Point> guards, const RoadmapOptions& options,
                               DistanceStorage storage)
    : walker_(mesh), options_(options), storage_(storage), guards_(std::move(guards)) {
  auto start = Clock::now();
  const int G = size();
  std::vector<TriangleMesh::Location>& where = where_;
  where.resize(guards_.size());
  for (int i = 0; i < G; ++i) {
    where[i] = mesh.locate(guards_[i]);
    if (where[i].kind == TriangleMesh::Location::Kind::outside)
      throw geometry::OutsideWorkspace("guards[" + std::to_string(i) + "] = (" + std::to_string(guards_[i].x) + ", " +
                                       std::to_string(guards_[i].y) + ") lies outside the workspace");
  }

  // Step 1 (§7): roadmap over reflex vertices; an edge joins two nodes that see each other.
  nodes_ = roadmap_nodes(mesh);
  const int R = static_cast<int>(nodes_.size());
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                      boost::property<boost::edge_weight_t, double>>;
  Graph graph(static_cast<std::size_t>(R));
  std::vector<TriangleMesh::Location> node_where(nodes_.size());
  for (int u = 0; u < R; ++u) node_where[u] = mesh.locate(nodes_[u].position);
  for (int u = 0; u < R; ++u)
    for (int w = u + 1; w < R; ++w) {
      const Point pu = nodes_[u].position, pw = nodes_[w].position;
      if (!tangent(u, pw) || !tangent(w, pu)) continue;
      if (!walker_.contains(node_where[u], pu, pw)) continue;
      boost::add_edge(u, w, geometry::distance(pu, pw), graph);
      ++roadmap_edges_;
    }
  timings_.roadmap_s = seconds_since(start);

  // Step 2 (§7), node part: Dijkstra from every roadmap node. There are far fewer nodes than
  // guards, and guard-to-guard paths are then combined from the node distances below, so the
  // graph never carries the O(G^2) guard-guard edges.
  start = Clock::now();
  node_dist_.assign(static_cast<std::size_t>(R) * R, kInf);
  node_pred_.assign(static_cast<std::size_t>(R) * R, -1);
  {
    std::vector<double> dist(static_cast<std::size_t>(R));
    std::vector<Graph::vertex_descriptor> pred(static_cast<std::size_t>(R));
    for (int s = 0; s < R; ++s) {
      boost::dijkstra_shortest_paths(graph, static_cast<Graph::vertex_descriptor>(s),
                                     boost::predecessor_map(pred.data()).distance_map(dist.data()));
      for (int w = 0; w < R; ++w) {
        node_dist_[static_cast<std::size_t>(s) * R + w] = dist[w];
        node_pred_[static_cast<std::size_t>(s) * R + w] = static_cast<int>(pred[w]);
      }
    }
  }
  timings_.dijkstra_s = seconds_since(start);

  // Guard-to-node edges of the roadmap.
  start = Clock::now();
  guard_nodes_.assign(guards_.size(), {});
  for (int i = 0; i < G; ++i)
    for (int u = 0; u < R; ++u) {
      const Point pu = nodes_[u].position;
      if (!tangent(u, guards_[i])) continue;
      if (walker_.contains(where[i], guards_[i], pu)) guard_nodes_[i].emplace_back(u, geometry::distance(guards_[i], pu));
    }
  timings_.guards_s = seconds_since(start);

  // Guard pairs: a shortest path is either the direct segment or g_i -> u ... w -> g_j with u, w
  // roadmap nodes visible from g_i and g_j. h[w] = min_u |g_i u| + D(u, w) is computed once per i.
  if (storage_ == DistanceStorage::on_demand) return;
  start = Clock::now();
  matrix_ = tsp::DistanceMatrix(G, 0.0);
  std::vector<double> h(static_cast<std::size_t>(R));
  for (int i = 0; i < G; ++i) {
    std::fill(h.begin(), h.end(), kInf);
    for (const auto& [u, du] : guard_nodes_[i]) {
      const double* row = &node_dist_[static_cast<std::size_t>(u) * R];
      for (int w = 0; w < R; ++w) h[w] = std::min(h[w], du + row[w]);
    }
    for (int j = i + 1; j < G; ++j) {
      double best = kInf;
      for (const auto& [w, dw] : guard_nodes_[j]) best = std::min(best, h[w] + dw);
      const double straight = geometry::distance(guards_[i], guards_[j]);
      // The direct segment can only improve on a path through the roadmap that is longer.
      if (best > straight && walker_.contains(where[i], guards_[i], guards_[j])) best = straight;
      matrix_.set(i, j, best);
    }
  }
  timings_.matrix_s = seconds_since(start);
}

double GuardDistances::distance(int i, int j) const {
  if (i == j) return 0.0;
  if (i > j) std::swap(i, j);  // the matrix computes the pair (min, max): same rounding
  const int R = static_cast<int>(nodes_.size());
  // min over w of (min over u of |g_i u| + D(u, w)) + |w g_j|, as the matrix loop associates it.
  double best = kInf;
  for (const auto& [w, dw] : guard_nodes_[j]) {
    double h = kInf;
    for (const auto& [u, du] : guard_nodes_[i]) h = std::min(h, du + node_dist_[static_cast<std::size_t>(u) * R + w]);
    best = std::min(best, h + dw);
  }
  const double straight = geometry::distance(guards_[i], guards_[j]);
  if (best > straight && walker_.contains(where_[i], guards_[i], guards_[j])) best = straight;
  return best;
}

std::vector<Point> GuardDistances::path(int i, int j) const {
  const Point a = guards_[i], b = guards_[j];
  if (i == j || a == b) return {a, b};
  const int R = static_cast<int>(nodes_.size());
  double best = kInf;
  int bu = -1, bw = -1;
  for (const auto& [u, du] : guard_nodes_[i])
    for (const auto& [w, dw] : guard_nodes_[j]) {
      const double d = du + node_dist_[static_cast<std::size_t>(u) * R + w] + dw;
      if (d < best) best = d, bu = u, bw = w;
    }
  if (best > geometry::distance(a, b) && walker_.contains(a, b)) return {a, b};
  if (bu < 0) return {};
  std::vector<Point> reversed{b};
  for (int w = bw;; w = node_pred_[static_cast<std::size_t>(bu) * R + w]) {
    reversed.push_back(nodes_[w].position);
    if (w == bu) break;
  }
  reversed.push_back(a);
  std::vector<Point> out;
  for (auto it = reversed.rbegin(); it != reversed.rend(); ++it)
    if (out.empty() || !(out.back() == *it)) out.push_back(*it);
  if (out.size() == 1) out.push_back(out.front());
  return out;
}

}  // namespace vigil::distance
