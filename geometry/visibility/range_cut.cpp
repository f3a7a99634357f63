// The range cut of visible(W, d, p): star-shaped visibility polygon ∩ k-gon around p in one
// angular pass (ALGORITHMS.md §4). Each edge of the star polygon is split at the k-gon's vertex
// angles; inside one sector both boundaries are straight, so their minimum is found by clipping
// the piece against one k-gon edge. Constructions are in double (see kernel.hpp).
#include <cmath>

#include "geometry/visibility/visibility.hpp"

namespace vigil::geometry {

namespace {

constexpr int kNotOnGon = -1;

struct Tagged {
  Point point;
  int gon_edge;    // k-gon edge the point lies on, or kNotOnGon
  bool gon_vertex; // a k-gon vertex lies on edges gon_edge - 1 and gon_edge
};

struct RangeCut {
  Point p;
  const RangeModel& model;
  std::vector<Point> gon;
  std::vector<Tagged> out;

  int k() const { return model.disk_vertices; }

  int sector(Point x) const {
    double angle = std::atan2(x.y - p.y, x.x - p.x);
    if (angle < 0) angle += 2 * M_PI;
    const int j = static_cast<int>(angle / (2 * M_PI / k()));
    return std::clamp(j, 0, k() - 1);
  }

  bool inside(Point x, int j) const {
    const Point a = gon[j], b = gon[(j + 1) % k()];
    return cross(b - a, x - a) >= 0;
  }

  // Where the ray p->x meets k-gon edge j.
  Point on_gon(Point x, int j) const {
    const Point a = gon[j], b = gon[(j + 1) % k()];
    const Point d = x - p;
    const double denom = cross(d, b - a);
    if (denom == 0) return a;
    const double s = std::clamp(cross(a - p, d) / denom, 0.0, 1.0);
    if (s == 0) return a;
    if (s == 1) return b;
    return a + s * (b - a);
  }

  // Where segment pq crosses the line of k-gon edge j (the caller knows that it does).
  Point crossing(Point x, Point y, int j) const {
    const Point a = gon[j], b = gon[(j + 1) % k()];
    const double fx = cross(b - a, x - a), fy = cross(b - a, y - a);
    const double t = fx / (fx - fy);
    return x + std::clamp(t, 0.0, 1.0) * (y - x);
  }

  void emit(Point q, int gon_edge = kNotOnGon, bool is_vertex = false) {
    if (!out.empty() && out.back().point == q) return;
    out.push_back({q, gon_edge, is_vertex});
  }

  void emit_clipped(Point x, int j) {
    if (x == p || inside(x, j)) {
      emit(x);
    } else {
      const Point g = on_gon(x, j);
      const bool is_vertex = g == gon[j] || g == gon[(j + 1) % k()];
      emit(g, g == gon[(j + 1) % k()] ? (j + 1) % k() : j, is_vertex);
    }
  }

  // A piece of a star edge from x to y, both within sector j. An end that lies on the ray through
  // a k-gon vertex and is out of range is replaced by that vertex itself, not a rounded copy.
  void piece(Point x, Point y, int j, bool x_on_vertex_ray, bool y_on_vertex_ray) {
    const bool in_x = inside(x, j), in_y = inside(y, j);
    if (!in_x && x_on_vertex_ray)
      emit(gon[j], j, true);
    else
      emit_clipped(x, j);
    if (in_x != in_y) emit(crossing(x, y, j));
    if (!in_y && y_on_vertex_ray)
      emit(gon[(j + 1) % k()], (j + 1) % k(), true);
    else
      emit_clipped(y, j);
  }

  void edge(Point a, Point b) {
    if (a == p || b == p || orientation(p, a, b) <= 0) {
      // Radial (or numerically reversed) edge: the boundary runs along a ray from p.
      const Point ref = a == p ? b : a;
      const int j = sector(ref);
      emit_clipped(a, a == p ? j : sector(a));
      emit_clipped(b, b == p ? j : sector(b));
      return;
    }
    int j = sector(a);
    const int jb = sector(b);
    const int steps = (jb - j + k()) % k();
    if (steps > k() / 2 + 1) {  // rounding put b behind a: treat as radial
      emit_clipped(a, j);
      emit_clipped(b, jb);
      return;
    }
    Point current = a;
    bool current_on_ray = false;
    for (int s = 0; s < steps; ++s) {
      const int next = (j + 1) % k();
      // Split at the ray through k-gon vertex `next`.
      const Point d = gon[next] - p;
      const double denom = cross(d, b - a);
      Point x = current;
      if (denom != 0) x = a + std::clamp(cross(a - p, d) / denom, 0.0, 1.0) * (b - a);
      piece(current, x, j, current_on_ray, true);
      current = x;
      current_on_ray = true;
      j = next;
    }
    piece(current, b, j, current_on_ray, false);
  }

  static bool on_edge(const Tagged& t, int j, int k) {
    if (t.gon_edge == kNotOnGon) return false;
    return t.gon_edge == j || (t.gon_vertex && (t.gon_edge + k - 1) % k == j);
  }
};

}  // namespace

Ring clip_star_to_range(Point p, const std::vector<Point>& star, const RangeModel& range) {
  RangeCut cut{p, range, range.polygon(p), {}};
  const std::size_t n = star.size();
  if (n == 0) return {};
  for (std::size_t i = 0; i < n; ++i) cut.edge(star[i], star[(i + 1) % n]);
  // Drop duplicates and points interior to a k-gon edge between two other points of that edge.
  std::vector<Tagged> kept;
  const int k = range.disk_vertices;
  auto redundant = [&](const Tagged& before, const Tagged& mid, const Tagged& after) {
    return mid.gon_edge != kNotOnGon && !mid.gon_vertex && RangeCut::on_edge(before, mid.gon_edge, k) &&
           RangeCut::on_edge(after, mid.gon_edge, k);
  };
  for (const Tagged& t : cut.out) {
    if (!kept.empty() && kept.back().point == t.point) continue;
    while (kept.size() >= 2 && redundant(kept[kept.size() - 2], kept.back(), t)) kept.pop_back();
    kept.push_back(t);
  }
  while (kept.size() > 1 && kept.front().point == kept.back().point) kept.pop_back();
  while (kept.size() >= 3 && redundant(kept[kept.size() - 2], kept.back(), kept.front())) kept.pop_back();
  while (kept.size() >= 3 && redundant(kept.back(), kept.front(), kept[1])) kept.erase(kept.begin());
  Ring ring;
  ring.reserve(kept.size());
  for (const Tagged& t : kept) ring.push_back(t.point);
  return ring;
}

}  // namespace vigil::geometry
