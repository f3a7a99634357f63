// Shortest paths in W between guards (ALGORITHMS.md §7 steps 1-2): a roadmap over the reflex
// vertices of W, all-pairs shortest paths on it by Boost.Graph Dijkstra, then the symmetric
// DistanceMatrix among the guards (or, for many guards, no matrix: any distance on demand) and,
// on demand, the polyline of any guard-to-guard path.
#pragma once

#include <vector>

#include "distance/segment_walk.hpp"
#include "tsp/distance_matrix.hpp"

namespace vigil::distance {

struct RoadmapOptions {
  // Keep a roadmap edge only when its line is tangent to the obstacle at each reflex end: a
  // shortest path bends only around a reflex vertex it touches tangentially. Off: full graph.
  bool tangent_pruning = true;
};

struct DistanceTimings {
  double roadmap_s = 0;   // reflex vertices and their visibility edges
  double dijkstra_s = 0;  // Boost.Graph Dijkstra from every roadmap node
  double guards_s = 0;    // guard-to-node visibility
  double matrix_s = 0;    // guard-to-guard combination and direct visibility
  double total() const { return roadmap_s + dijkstra_s + guards_s + matrix_s; }
};

// The roadmap nodes: mesh vertices where W's boundary turns reflex (interior angle > pi), plus
// vertices where several boundary fans meet (two obstacles touching), through which a path may
// also bend.
struct RoadmapNode {
  Point position;
  int mesh_vertex = -1;
  bool pinch = false;  // several fans: the tangent test does not apply
  Point ray_first, ray_last;  // boundary neighbours bounding the free wedge (single fan only)
};
std::vector<RoadmapNode> roadmap_nodes(const TriangleMesh& mesh);

// Whether GuardDistances fills the n x n matrix (8 n^2 bytes) or keeps only the roadmap and the
// guard-to-node edges (O(n * visible nodes)) and computes each distance when asked.
enum class DistanceStorage { dense, on_demand };

class GuardDistances {
 public:
  // Throws std::invalid_argument naming the first guard that lies outside W.
  GuardDistances(const TriangleMesh& mesh, std::vector<Point> guards, const RoadmapOptions& options = {},
                 DistanceStorage storage = DistanceStorage::dense);

  int size() const { return static_cast<int>(guards_.size()); }
  const std::vector<Point>& guards() const { return guards_; }
  bool dense() const { return storage_ == DistanceStorage::dense; }
  // Shortest-path lengths in metres; +inf between guards in different connected parts of W.
  // Dense storage only (empty otherwise).
  const tsp::DistanceMatrix& matrix() const { return matrix_; }
  double operator()(int i, int j) const { return dense() ? matrix_(i, j) : distance(i, j); }
  // The same length computed now, in either storage, by the same formula and order of floating
  // point operations as the matrix: equal to matrix()(i, j) bit for bit. O(|visible nodes of i| *
  // |visible nodes of j|) plus one segment walk.
  double distance(int i, int j) const;
  // Number of roadmap nodes guard i sees (its edges into the roadmap).
  std::size_t visible_nodes(int i) const { return guard_nodes_[i].size(); }
  // The shortest path from guard i to guard j: starts at guards[i], ends at guards[j], bends only
  // at roadmap nodes; consecutive duplicates removed. Empty when j is unreachable from i.
  std::vector<Point> path(int i, int j) const;

  const std::vector<RoadmapNode>& nodes() const { return nodes_; }
  std::size_t roadmap_edges() const { return roadmap_edges_; }
  const DistanceTimings& timings() const { return timings_; }
  const SegmentWalker& walker() const { return walker_; }

 private:
  bool tangent(int node, Point from) const;
  SegmentWalker walker_;
  RoadmapOptions options_;
  DistanceStorage storage_;
  std::vector<TriangleMesh::Location> where_;  // the guards' locations in the mesh
  std::vector<Point> guards_;
  std::vector<RoadmapNode> nodes_;
  std::size_t roadmap_edges_ = 0;
  std::vector<double> node_dist_;  // R x R shortest-path lengths between nodes
  std::vector<int> node_pred_;     // R x R: row s is Dijkstra's predecessor map from source s
  std::vector<std::vector<std::pair<int, double>>> guard_nodes_;  // visible nodes and distances
  tsp::DistanceMatrix matrix_;
  DistanceTimings timings_;
};

// Euclidean length of a polyline.
double polyline_length(const std::vector<Point>& polyline);

}  // namespace vigil::distance
