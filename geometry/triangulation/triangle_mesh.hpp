// Constrained Delaunay triangulation of a polygonal domain (rings with nesting), flattened into
// index arrays for fast traversal. Used by the visibility query (triangular expansion) and for
// uniform sampling by area. CGAL stays behind the pimpl; predicates are exact.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "geometry/polygon.hpp"

namespace vigil::geometry {

class TriangleMesh {
 public:
  // The domain is the set of points at odd nesting depth of `rings` (orientation is ignored),
  // so a polygon with holes, or several, is given as all of its rings.
  explicit TriangleMesh(const std::vector<Ring>& rings);
  ~TriangleMesh();
  TriangleMesh(TriangleMesh&&) noexcept;
  TriangleMesh& operator=(TriangleMesh&&) noexcept;

  std::size_t triangle_count() const { return triangles_.size(); }
  // Vertex ids of triangle t in counter-clockwise order.
  const std::array<int, 3>& triangle(int t) const { return triangles_[t]; }
  // Triangle across edge i = (v[i], v[i+1]) of t, or -1 when that edge is a wall (domain border).
  int neighbor(int t, int i) const { return neighbors_[t][i]; }
  Point vertex(int v) const { return vertices_[v]; }
  double triangle_area(int t) const;

  struct Location {
    enum class Kind { outside, face, edge, vertex };
    Kind kind = Kind::outside;
    // face: the triangle; edge: a triangle whose edge `index` holds p; vertex: a triangle whose
    // vertex `index` is p.
    int triangle = -1;
    int index = -1;
  };
  Location locate(Point p) const;

  // Domain triangles incident to vertex v, grouped in maximal fans, each fan in CCW order
  // around v (a boundary vertex has one fan; a pinch vertex several).
  std::vector<std::vector<int>> fans_around_vertex(int v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Point> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::array<int, 3>> neighbors_;
};

}  // namespace vigil::geometry
