#include "geometry/visibility/nearest_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vigil::geometry {

namespace {

struct Projection {
  Point q;
  Point a, b;  // the boundary edge q lies on; W is on its left (outer CCW, holes CW)
  double dist2 = std::numeric_limits<double>::infinity();
};

void project_on_ring(const Ring& ring, Point p, Projection& best) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point a = ring[i], b = ring[(i + 1) % ring.size()];
    const Point ab = b - a;
    const double len2 = dot(ab, ab);
    double t = len2 > 0 ? dot(p - a, ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Point q = t == 0.0 ? a : t == 1.0 ? b : a + t * ab;
    const Point pq = q - p;
    const double d2 = dot(pq, pq);
    if (d2 < best.dist2) best = {q, a, b, d2};
  }
}

}  // namespace

Point nearest_point_in(const Workspace& workspace, const VisibilityIndex& index, Point p) {
  if (index.contains(p)) return p;
  Projection best;
  for (const auto& polygon : workspace.polygons) {
    project_on_ring(polygon.outer, p, best);
    for (const auto& hole : polygon.holes) project_on_ring(hole, p, best);
  }
  if (!std::isfinite(best.dist2)) throw std::runtime_error("nearest point of W: the workspace is empty");
  // The projection is rounded to double and may sit a few ulps outside W (ALGORITHMS.md §1: W is
  // closed, so the exact projection itself would be fine).
  if (const auto q = index.nudge_into(best.q)) return *q;
  // At a sharp corner the ulp spiral can miss W entirely; step inwards off the edge instead.
  const Point ab = best.b - best.a;
  const double len = std::hypot(ab.x, ab.y);
  if (len > 0) {
    const Point inward{-ab.y / len, ab.x / len};
    for (double step = 1e-9; step <= 1e-4; step *= 10) {
      const Point q = best.q + step * inward;
      if (index.contains(q)) return q;
    }
  }
  throw std::runtime_error("cannot move the point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                           ") into the workspace");
}

}  // namespace vigil::geometry
