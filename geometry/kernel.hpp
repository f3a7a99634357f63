// The one place where vigil chooses its geometry kernel and number types.
// Input coordinates are doubles (metres). Every predicate (orientation, in-triangle, segment
// crossing) is evaluated exactly on those doubles by CGAL's filtered exact predicates; the only
// floating-point constructions are new points (ray/edge intersections, 24-gon vertices), which
// are rounded to double. Regions (uncovered space, coverage) are integer polygons on a fixed grid
// of kGridUnitsPerMetre, where Clipper's Boolean operations are exact (see region/region.hpp).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <cstdint>

namespace vigil::geometry {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;

struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
  friend Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
  friend Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
  friend Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
};

inline CgalPoint to_cgal(Point p) { return {p.x, p.y}; }
inline Point from_cgal(const CgalPoint& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Exact sign of the turn a -> b -> c: +1 left (counter-clockwise), -1 right, 0 collinear.
inline int orientation(Point a, Point b, Point c) {
  return static_cast<int>(CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c)));
}

// Region grid: 1 unit = 1 nanometre. Clipper's integer predicates are exact for coordinates up
// to 4.6e18 units, so maps up to about 4.6e9 m fit; intersection points are rounded to the grid,
// which moves a region boundary by at most 0.5 nm (areas by ~1e-9 m per metre of boundary).
inline constexpr double kGridUnitsPerMetre = 1e9;
inline constexpr double kMaxAbsCoordinate = 1e9;  // metres; larger maps are rejected on load

// Sliver tolerance (ALGORITHMS.md §1 "Termination tolerance"): uncovered components below this
// area are treated as covered, because region vertices are rounded to the grid.
inline constexpr double kDefaultAreaTolerance = 1e-6;  // m^2

}  // namespace vigil::geometry
