#include "geometry/visibility/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/errors.hpp"

namespace vigil::geometry {

namespace {

std::vector<Ring> all_rings(const std::vector<PolygonWithHoles>& workspace) {
  std::vector<Ring> rings;
  for (const auto& polygon : workspace) {
    rings.push_back(polygon.outer);
    for (const Ring& h : polygon.holes) rings.push_back(h);
  }
  return rings;
}

double segment_distance(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * ab);
}

// Triangular expansion (as in TriVis and CGAL's Triangular_expansion_visibility_2): a window is
// the angular sector from ray p->right to ray p->left, both rays through mesh vertices, so every
// branching decision is an exact orientation test on input points.
struct Expansion {
  const TriangleMesh& mesh;
  Point p;
  double prune_distance;  // edges farther than this cannot matter: treat as walls
  std::vector<Point>& out;

  void emit(Point q) {
    if (out.empty() || !(out.back() == q)) out.push_back(q);
  }

  // The point of segment ab on the ray from p through q (q on or between rays p->a, p->b).
  Point ray_hit(Point q, Point a, Point b) const {
    if (q == a) return a;
    if (q == b) return b;
    const Point d = q - p;
    const double denom = cross(d, b - a);
    if (denom == 0) return distance(p, a) < distance(p, b) ? a : b;
    const double s = std::clamp(cross(a - p, d) / denom, 0.0, 1.0);
    return a + s * (b - a);
  }

  // Edge i of triangle t, seen through the window [right, left] (a sub-window of the edge).
  void through_edge(int t, int i, Point right, Point left) {
    const auto& v = mesh.triangle(t);
    const Point a = mesh.vertex(v[i]), b = mesh.vertex(v[(i + 1) % 3]);
    const int n = mesh.neighbor(t, i);
    if (n < 0 || segment_distance(p, a, b) > prune_distance) {
      emit(ray_hit(right, a, b));
      emit(ray_hit(left, a, b));
      return;
    }
    const auto& w = mesh.triangle(n);
    int j = 0;
    while (w[j] != v[(i + 1) % 3]) ++j;  // in n the shared edge is (b, a) = edge j
    const Point c = mesh.vertex(w[(j + 2) % 3]);
    const int right_of_c = orientation(p, right, c);  // > 0: c is counter-clockwise of the right ray
    const int left_of_c = orientation(p, left, c);    // < 0: c is clockwise of the left ray
    if (right_of_c > 0 && left_of_c < 0) {
      through_edge(n, (j + 1) % 3, right, c);
      through_edge(n, (j + 2) % 3, c, left);
    } else if (left_of_c >= 0) {
      through_edge(n, (j + 1) % 3, right, left);  // only edge (a, c) faces the window
    } else {
      through_edge(n, (j + 2) % 3, right, left);  // only edge (c, b)
    }
  }

  // Expands every edge of t except those that contain p, in counter-clockwise order around p:
  // `first` is the index of the first edge to expand, `count` how many follow it.
  void from_edges(int t, int first, int count) {
    const auto& v = mesh.triangle(t);
    for (int k = 0; k < count; ++k) {
      const int i = (first + k) % 3;
      through_edge(t, i, mesh.vertex(v[i]), mesh.vertex(v[(i + 1) % 3]));
    }
  }
};

}  // namespace

VisibilityIndex::VisibilityIndex(const std::vector<PolygonWithHoles>& workspace) : mesh_(all_rings(workspace)) {}

bool VisibilityIndex::contains(Point p) const {
  return mesh_.locate(p).kind != TriangleMesh::Location::Kind::outside;
}

std::optional<Point> VisibilityIndex::nudge_into(Point p, int max_ulps, double axis_step) const {
  if (contains(p)) return p;
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= max_ulps; ++k) {
    // Candidates k ulps away along each axis direction and diagonal, in a fixed order.
    double xs[3] = {p.x, p.x, p.x}, ys[3] = {p.y, p.y, p.y};
    for (int i = 0; i < k; ++i) {
      xs[1] = std::nextafter(xs[1], inf), xs[2] = std::nextafter(xs[2], -inf);
      ys[1] = std::nextafter(ys[1], inf), ys[2] = std::nextafter(ys[2], -inf);
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        if (a == 0 && b == 0) continue;
        const Point q{xs[a], ys[b]};
        if (contains(q)) return q;
      }
  }
  if (axis_step > 0)
    for (const Point step : {Point{axis_step, 0}, Point{-axis_step, 0}, Point{0, axis_step}, Point{0, -axis_step}})
      if (contains(p + step)) return p + step;
  return std::nullopt;
}

std::optional<Point> VisibilityIndex::snap_into(Point p, double tolerance) const {
  if (contains(p)) return p;
  if (!(std::isfinite(p.x) && std::isfinite(p.y))) return std::nullopt;
  double best_vertex = tolerance, best_edge = tolerance;
  std::optional<Point> vertex, on_edge;
  for (std::size_t t = 0; t < mesh_.triangle_count(); ++t) {
    const auto& tri = mesh_.triangle(static_cast<int>(t));
    for (int i = 0; i < 3; ++i) {
      if (mesh_.neighbor(static_cast<int>(t), i) != -1) continue;  // only walls bound W
      const Point a = mesh_.vertex(tri[i]), b = mesh_.vertex(tri[(i + 1) % 3]);
      const double da = std::hypot(p.x - a.x, p.y - a.y);
      if (da <= best_vertex) best_vertex = da, vertex = a;
      const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
      if (!(len2 > 0)) continue;
      const double s = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0);
      const Point q{a.x + s * ex, a.y + s * ey};
      const double dq = std::hypot(p.x - q.x, p.y - q.y);
      if (dq <= best_edge) best_edge = dq, on_edge = q;
    }
  }
  if (vertex) return vertex;  // a mesh vertex lies in W exactly
  if (on_edge) return nudge_into(*on_edge);
  return std::nullopt;
}

Ring VisibilityIndex::visible(Point p, const RangeModel& range) const {
  if (!(std::isfinite(p.x) && std::isfinite(p.y))) throw std::invalid_argument("point is not finite");
  if (!(range.range > 0)) throw std::invalid_argument("visibility range must be positive");
  const auto location = mesh_.locate(p);
  std::vector<Point> star;
  Expansion expansion{mesh_, p, range.unlimited() ? range.range : range.range * (1 + 1e-9), star};
  using Kind = TriangleMesh::Location::Kind;
  switch (location.kind) {
    case Kind::outside:
      throw OutsideWorkspace("point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                              ") lies outside the workspace");
    case Kind::face:
      expansion.from_edges(location.triangle, 0, 3);
      break;
    case Kind::edge: {
      const int t = location.triangle, i = location.index;
      const int n = mesh_.neighbor(t, i);
      if (n < 0) star.push_back(p);  // on a wall: the region is a wedge with apex p
      expansion.from_edges(t, i + 1, 2);  // the two edges not holding p
      if (n >= 0) {
        const auto& v = mesh_.triangle(t);
        const auto& w = mesh_.triangle(n);
        int j = 0;
        while (w[j] != v[(i + 1) % 3]) ++j;
        expansion.from_edges(n, j + 1, 2);
      }
      break;
    }
    case Kind::vertex: {
      const int vid = mesh_.triangle(location.triangle)[location.index];
      for (const auto& fan : mesh_.fans_around_vertex(vid)) {
        star.push_back(p);
        for (int t : fan) {
          const auto& v = mesh_.triangle(t);
          int k = 0;
          while (v[k] != vid) ++k;
          expansion.from_edges(t, k + 1, 1);  // the edge opposite p
        }
      }
      break;
    }
  }
  while (star.size() > 1 && star.front() == star.back()) star.pop_back();
  if (range.unlimited()) return star;
  return clip_star_to_range(p, star, range);
}

}  // namespace vigil::geometry
