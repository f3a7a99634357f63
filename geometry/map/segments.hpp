// Exact segment contact tests shared by map validation and the polygon filter (internal to
// geometry/map). Every decision goes through the exact orientation() of kernel.hpp; the only
// floating-point work is bounding-box comparison of the input doubles, which is exact too.
#pragma once

#include <algorithm>

#include "geometry/kernel.hpp"

namespace vigil::geometry::detail {

// p is known to be collinear with a and b: is it on the closed segment ab?
inline bool within_box(Point a, Point b, Point p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

enum class Contact { none, touch, cross };

// How closed segments ab and cd meet: a proper crossing of their interiors, any other common
// point (an endpoint on the other segment, collinear overlap), or nothing.
inline Contact segment_contact(Point a, Point b, Point c, Point d) {
  if (std::max(a.x, b.x) < std::min(c.x, d.x) || std::max(c.x, d.x) < std::min(a.x, b.x) ||
      std::max(a.y, b.y) < std::min(c.y, d.y) || std::max(c.y, d.y) < std::min(a.y, b.y))
    return Contact::none;
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  if (o1 * o2 > 0) return Contact::none;
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o3 * o4 > 0) return Contact::none;
  if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return Contact::cross;
  if ((o1 == 0 && within_box(a, b, c)) || (o2 == 0 && within_box(a, b, d)) ||
      (o3 == 0 && within_box(c, d, a)) || (o4 == 0 && within_box(c, d, b)))
    return Contact::touch;
  return Contact::none;
}

// Consecutive edges ab and bc always share b; they overlap in more than b exactly when the ring
// doubles back on itself there (a zero-width spike).
inline bool adjacent_overlap(Point a, Point b, Point c) {
  if (orientation(a, b, c) != 0) return false;
  return within_box(a, b, c) || within_box(b, c, a);
}

// Exact closed-triangle membership for a counter-clockwise or clockwise triangle abc.
inline bool in_closed_triangle(Point a, Point b, Point c, Point p) {
  const int o1 = orientation(a, b, p), o2 = orientation(b, c, p), o3 = orientation(c, a, p);
  const bool has_neg = o1 < 0 || o2 < 0 || o3 < 0;
  const bool has_pos = o1 > 0 || o2 > 0 || o3 > 0;
  return !(has_neg && has_pos);
}

// Distance from p to the closed segment ab (a floating-point measurement, not a predicate).
inline double segment_distance(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 == 0.0) return distance(p, a);
  const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return distance(p, a + t * ab);
}

}  // namespace vigil::geometry::detail
