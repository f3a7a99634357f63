// Plain polygon value types shared by every stage: a ring is a closed vertex list without a
// repeated first vertex; a polygon with holes has a CCW outer ring and CW holes.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "geometry/kernel.hpp"

namespace vigil::geometry {

using Ring = std::vector<Point>;

struct PolygonWithHoles {
  Ring outer;               // counter-clockwise
  std::vector<Ring> holes;  // clockwise
};

struct BBox {
  double xmin = std::numeric_limits<double>::infinity();
  double ymin = std::numeric_limits<double>::infinity();
  double xmax = -std::numeric_limits<double>::infinity();
  double ymax = -std::numeric_limits<double>::infinity();
  void add(Point p) {
    xmin = std::min(xmin, p.x), ymin = std::min(ymin, p.y);
    xmax = std::max(xmax, p.x), ymax = std::max(ymax, p.y);
  }
  bool empty() const { return xmin > xmax; }
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
  bool overlaps(const BBox& o) const {
    return !(o.xmin > xmax || o.xmax < xmin || o.ymin > ymax || o.ymax < ymin);
  }
};

// Shoelace area, positive for counter-clockwise rings.
double signed_area(const Ring& ring);
double area(const PolygonWithHoles& polygon);  // outer minus holes, always >= 0
double perimeter(const Ring& ring);
BBox bbox(const Ring& ring);

// Exact point-in-ring test: +1 strictly inside, 0 on the boundary, -1 outside.
int locate_in_ring(const Ring& ring, Point p);
// +1 in the interior of the polygon with holes, 0 on any boundary ring, -1 outside.
int locate_in_polygon(const PolygonWithHoles& polygon, Point p);

}  // namespace vigil::geometry
