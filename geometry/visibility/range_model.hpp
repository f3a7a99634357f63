// The sensor's range model (ALGORITHMS.md §1): a regular k-gon inscribed in the circle of radius
// d around the guard, one vertex at angle 0, the same rotation for every guard. d = inf means
// unlimited range. Everything "within range" in vigil is tested against this polygon.
#pragma once

#include <cmath>
#include <limits>

#include "geometry/polygon.hpp"

namespace vigil::geometry {

struct RangeModel {
  double range = std::numeric_limits<double>::infinity();  // d, metres
  int disk_vertices = 24;                                  // k

  bool unlimited() const { return std::isinf(range); }
  // Vertex j of the k-gon around `centre`; vertex 0 lies at angle 0.
  Point vertex(Point centre, int j) const {
    const double angle = 2.0 * M_PI * j / disk_vertices;
    return {centre.x + range * std::cos(angle), centre.y + range * std::sin(angle)};
  }
  Ring polygon(Point centre) const {
    Ring ring;
    for (int j = 0; j < disk_vertices; ++j) ring.push_back(vertex(centre, j));
    return ring;
  }
  // (k/2) d^2 sin(2 pi / k): 12 d^2 sin 15 deg for k = 24.
  double area() const { return 0.5 * disk_vertices * range * range * std::sin(2.0 * M_PI / disk_vertices); }
  // Radius of the largest circle inside the k-gon, d cos(pi / k) (CPP's feasibility radius).
  double inradius() const { return range * std::cos(M_PI / disk_vertices); }
};

}  // namespace vigil::geometry
