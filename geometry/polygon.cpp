#include "geometry/polygon.hpp"

#include <cmath>

namespace vigil::geometry {

double signed_area(const Ring& ring) {
  // Shifting by the first vertex keeps the products small, which limits cancellation.
  if (ring.size() < 3) return 0.0;
  const Point o = ring[0];
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) twice += cross(ring[i] - o, ring[i + 1] - o);
  return 0.5 * twice;
}

double area(const PolygonWithHoles& polygon) {
  double a = std::abs(signed_area(polygon.outer));
  for (const Ring& h : polygon.holes) a -= std::abs(signed_area(h));
  return a;
}

double perimeter(const Ring& ring) {
  double length = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) length += distance(ring[i], ring[(i + 1) % ring.size()]);
  return length;
}

BBox bbox(const Ring& ring) {
  BBox box;
  for (Point p : ring) box.add(p);
  return box;
}

int locate_in_ring(const Ring& ring, Point p) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point a = ring[j], b = ring[i];
    const int o = orientation(a, b, p);
    if (o == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
        p.y <= std::max(a.y, b.y))
      return 0;
    // Half-open rule on y; the side test is the exact orientation, not an interpolated x.
    if ((a.y <= p.y) != (b.y <= p.y)) {
      const bool upward = b.y > a.y;
      if ((upward && o > 0) || (!upward && o < 0)) inside = !inside;
    }
  }
  return inside ? 1 : -1;
}

int locate_in_polygon(const PolygonWithHoles& polygon, Point p) {
  const int outer = locate_in_ring(polygon.outer, p);
  if (outer <= 0) return outer;
  for (const Ring& h : polygon.holes) {
    const int in_hole = locate_in_ring(h, p);
    if (in_hole == 0) return 0;
    if (in_hole > 0) return -1;
  }
  return 1;
}

}  // namespace vigil::geometry
