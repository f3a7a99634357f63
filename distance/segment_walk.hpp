// Exact "does segment ab lie in W?" by walking the constrained triangulation of W from a to b.
// W is closed (ALGORITHMS.md §1): the segment may touch vertices and run along walls. Used for the
// visibility edges of the roadmap (ALGORITHMS.md §7 step 1) and to check tour legs.
#pragma once

#include <vector>

#include "geometry/triangulation/triangle_mesh.hpp"

namespace vigil::distance {

using geometry::Point;
using geometry::TriangleMesh;

// Holds the mesh and, per vertex, every incident domain triangle (all fans), so one walk costs
// O(triangles crossed) exact orientation tests and allocates nothing.
class SegmentWalker {
 public:
  explicit SegmentWalker(const TriangleMesh& mesh);

  // True iff the closed segment ab is contained in the closed domain of the mesh. Every decision
  // is an exact orientation test or an exact comparison of input doubles; nothing is rounded.
  bool contains(Point a, Point b) const;
  // Same, with a's location already known (saves the point location for repeated sources).
  bool contains(const TriangleMesh::Location& where_a, Point a, Point b) const;

  const TriangleMesh& mesh() const { return mesh_; }
  // Domain triangles incident to vertex v (any order).
  const int* incident_begin(int v) const { return incident_.data() + offsets_[v]; }
  const int* incident_end(int v) const { return incident_.data() + offsets_[v + 1]; }

 private:
  // Walks from vertex v (when t < 0) or into triangle t.
  bool walk(int v, int t, Point a, Point b) const;
  const TriangleMesh& mesh_;
  std::vector<int> offsets_;
  std::vector<int> incident_;
};

// Convenience form; builds the vertex incidence on each call (O(mesh size)), so loops should
// keep a SegmentWalker instead.
bool segment_in_workspace(const TriangleMesh& mesh, Point a, Point b);

}  // namespace vigil::distance
