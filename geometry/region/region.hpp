// Region: a set of polygons with holes, used for uncovered space and coverage (the "U" of
// ALGORITHMS.md §5-6). Vertices live on the integer grid of kernel.hpp, where Clipper's Boolean
// operations use exact integer predicates; only new intersection points are rounded to the grid.
// Value type: copying is cheap relative to Boolean operations; all operations are deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "common/random.hpp"
#include "geometry/polygon.hpp"

namespace ClipperLib {
struct IntPoint;
}

namespace vigil::geometry {

class Region {
 public:
  struct GridPoint {
    std::int64_t x = 0, y = 0;
    friend bool operator==(const GridPoint&, const GridPoint&) = default;
  };
  using GridRing = std::vector<GridPoint>;

  Region() = default;  // empty
  static Region from_ring(const Ring& ring);  // either orientation
  static Region from_polygon(const PolygonWithHoles& polygon);
  static Region from_polygons(const std::vector<PolygonWithHoles>& polygons);
  // A union of rings: every ring counts as filled, whatever its orientation (nonzero rule).
  static Region union_of(const std::vector<Ring>& rings);

  Region& subtract(const Region& other);  // this = this \ other
  Region& intersect(const Region& other);
  Region& unite(const Region& other);
  friend Region operator-(Region a, const Region& b) { return a.subtract(b); }
  friend Region operator&(Region a, const Region& b) { return a.intersect(b); }
  friend Region operator|(Region a, const Region& b) { return a.unite(b); }

  bool empty() const { return rings_.empty(); }
  double area() const;  // exact area of the grid polygons, in m^2
  BBox bbox() const;
  std::size_t vertex_count() const;

  // Connected components, each with its outer ring (CCW) and holes (CW), in metres. Components
  // that touch at a single vertex are reported separately, as Clipper's strictly simple output does.
  std::vector<PolygonWithHoles> components() const;
  std::vector<Region> component_regions() const;

  // Drops components whose area is at most `min_area` (ALGORITHMS.md §1 sliver tolerance).
  Region& drop_slivers(double min_area);

  // Minkowski difference with a disk of `radius` (robot-radius shrink, ALGORITHMS.md §1); the disk
  // is approximated by arcs whose chords deviate at most `arc_tolerance` metres from the circle.
  Region eroded(double radius, double arc_tolerance = 1e-4) const;

  // +1 interior, 0 on the boundary, -1 outside (exact on the grid point nearest to p).
  int locate(Point p) const;

  // Total length of all boundary rings (m), and a point drawn uniformly by arc length on them.
  double border_length() const;
  Point random_border_point(Rng& rng) const;
  // Points drawn uniformly by area (the region is triangulated once per call).
  std::vector<Point> random_interior_points(Rng& rng, std::size_t count) const;

  // Boundary rings in metres: outers CCW, holes CW.
  std::vector<Ring> rings() const;
  const std::vector<GridRing>& grid_rings() const { return rings_; }

  static GridPoint to_grid(Point p);
  static Point from_grid(GridPoint g);

 private:
  std::vector<GridRing> rings_;  // oriented: outer rings positive area, holes negative
};

}  // namespace vigil::geometry
