#include "distance/segment_walk.hpp"

#include <algorithm>

#include "geometry/kernel.hpp"

namespace vigil::distance {

using geometry::orientation;

namespace {

// For p collinear with a and b: true when p lies strictly on b's side of a. Exact: the sign of a
// rounded difference of doubles equals the sign of the exact difference.
bool ahead(Point a, Point b, Point p) {
  auto sign = [](double d) { return (d > 0) - (d < 0); };
  const int sx = sign(p.x - a.x), sy = sign(p.y - a.y);
  if (sx == 0 && sy == 0) return false;
  return sx == sign(b.x - a.x) && sy == sign(b.y - a.y);
}

// For p collinear with v and w: true when p lies on the closed segment vw (exact comparisons).
bool between(Point v, Point w, Point p) {
  return std::min(v.x, w.x) <= p.x && p.x <= std::max(v.x, w.x) && std::min(v.y, w.y) <= p.y &&
         p.y <= std::max(v.y, w.y);
}

}  // namespace

SegmentWalker::SegmentWalker(const TriangleMesh& mesh) : mesh_(mesh) {
  int vertex_count = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int v : mesh.triangle(static_cast<int>(t))) vertex_count = std::max(vertex_count, v + 1);
  offsets_.assign(static_cast<std::size_t>(vertex_count) + 1, 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int v : mesh.triangle(static_cast<int>(t))) ++offsets_[v + 1];
  for (int v = 0; v < vertex_count; ++v) offsets_[v + 1] += offsets_[v];
  incident_.resize(offsets_.back());
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int v : mesh.triangle(static_cast<int>(t))) incident_[fill[v]++] = static_cast<int>(t);
}

bool SegmentWalker::contains(Point a, Point b) const { return contains(mesh_.locate(a), a, b); }

bool SegmentWalker::contains(const TriangleMesh::Location& where, Point a, Point b) const {
  using Kind = TriangleMesh::Location::Kind;
  switch (where.kind) {
    case Kind::outside:
      return false;
    case Kind::vertex:
      return a == b || walk(mesh_.triangle(where.triangle)[where.index], -1, a, b);
    case Kind::face:
      return a == b || walk(-1, where.triangle, a, b);
    case Kind::edge: {
      if (a == b) return true;
      const auto& v = mesh_.triangle(where.triangle);
      const Point x = mesh_.vertex(v[where.index]), y = mesh_.vertex(v[(where.index + 1) % 3]);
      // b on t's side of the edge (or on its line): the walk starts into t; otherwise into the
      // triangle across, and across a wall the segment leaves W at once.
      if (orientation(x, y, b) >= 0) return walk(-1, where.triangle, a, b);
      const int n = mesh_.neighbor(where.triangle, where.index);
      return n >= 0 && walk(-1, n, a, b);
    }
  }
  return false;
}

// The walk alternates between two states: the current point of ab is a mesh vertex v (t < 0), or
// the rest of ab starts into the closed triangle t (from a, or through an edge interior).
// Each step moves strictly forward along ab, so it ends after at most one visit per triangle
// and vertex; the bound below is only a guard against a corrupt mesh.

bool SegmentWalker::walk(int v, int t, Point a, Point b) const {
  std::size_t steps = 0;
  const std::size_t limit = 2 * (mesh_.triangle_count() + offsets_.size()) + 8;
  // In triangle mode: the edge of t through whose interior ab entered, or -1 at the start.
  int entry = -1;
  // Triangle n shares the edge (u, w) with its neighbour; as n is counter-clockwise that edge
  // is n's (w, u) and starts at w, the end vertex of the neighbour's edge.
  auto entry_index = [&](int n, int w) {
    const auto& nt = mesh_.triangle(n);
    return nt[0] == w ? 0 : nt[1] == w ? 1 : 2;
  };
  while (steps++ < limit) {
    if (t < 0) {
      const Point pv = mesh_.vertex(v);
      int next_vertex = -1, next_triangle = -1, entry_from_vertex = -1;
      bool found = false;
      for (const int* it = incident_begin(v); it != incident_end(v) && !found; ++it) {
        const auto& tri = mesh_.triangle(*it);
        const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
        const Point w1 = mesh_.vertex(tri[(k + 1) % 3]), w2 = mesh_.vertex(tri[(k + 2) % 3]);
        // Triangle *it covers the closed wedge from ray v->w1 counter-clockwise to v->w2 (< pi).
        const int o1 = orientation(pv, w1, b), o2 = orientation(pv, w2, b);
        if (o1 < 0 || o2 > 0) continue;
        if (o1 == 0 || o2 == 0) {
          // Along an edge of W's triangulation (possibly a wall: W is closed, §1).
          const int wid = o1 == 0 ? tri[(k + 1) % 3] : tri[(k + 2) % 3];
          const Point w = mesh_.vertex(wid);
          if (!ahead(pv, b, w)) continue;  // the edge points away from b
          if (between(pv, w, b)) return true;
          next_vertex = wid;
          found = true;
        } else {
          if (orientation(w1, w2, b) >= 0) return true;  // b in this triangle
          next_triangle = mesh_.neighbor(*it, (k + 1) % 3);
          if (next_triangle < 0) return false;  // crosses a wall at an interior point
          entry_from_vertex = entry_index(next_triangle, tri[(k + 2) % 3]);
          found = true;
        }
      }
      if (!found) return false;  // no domain triangle at v contains the direction to b
      if (next_vertex >= 0) {
        v = next_vertex;
      } else {
        t = next_triangle;
        entry = entry_from_vertex;
      }
      continue;
    }
    // Triangle mode: the rest of ab enters closed triangle t.
    const auto& tri = mesh_.triangle(t);
    const Point p[3] = {mesh_.vertex(tri[0]), mesh_.vertex(tri[1]), mesh_.vertex(tri[2])};
    int exit_vertex = -1, exit_edge = -1;
    if (entry >= 0) {
      // Entered through the interior of edge `entry` (its start left of ab, its end right): the
      // third vertex r alone decides the exit, so a step costs two orientation tests.
      const int r = (entry + 2) % 3;
      const int o_r = orientation(a, b, p[r]);
      if (o_r == 0) {
        // b lies on the chord from the entry point to r: inside iff not beyond r.
        if (orientation(p[(entry + 1) % 3], p[r], b) >= 0 && orientation(p[r], p[entry], b) >= 0) return true;
        exit_vertex = r;
      } else {
        exit_edge = o_r < 0 ? r : (entry + 1) % 3;  // r right of ab: edge (r, p[entry]); else (p[entry+1], r)
        if (orientation(p[exit_edge], p[(exit_edge + 1) % 3], b) >= 0) return true;  // b before the exit
      }
    } else {
      // General start (a inside t or on one of its edges).
      if (orientation(p[0], p[1], b) >= 0 && orientation(p[1], p[2], b) >= 0 && orientation(p[2], p[0], b) >= 0)
        return true;
      const int o[3] = {orientation(a, b, p[0]), orientation(a, b, p[1]), orientation(a, b, p[2])};
      for (int i = 0; i < 3; ++i) {
        // A vertex on the line ahead of a can only be where ab leaves t (t is convex and the
        // entry point is behind or at a).
        if (o[i] == 0 && ahead(a, b, p[i])) exit_vertex = i;
        // Leaving through the interior of edge (p[i], p[i+1]) of a CCW triangle: p[i] right of
        // ab, p[i+1] left (an entry edge has the opposite pattern).
        if (o[i] < 0 && o[(i + 1) % 3] > 0) exit_edge = i;
      }
    }
    if (exit_vertex >= 0) {
      v = tri[exit_vertex];
      t = -1;
      entry = -1;
    } else if (exit_edge >= 0) {
      const int n = mesh_.neighbor(t, exit_edge);
      if (n < 0) return false;  // crosses a wall at an interior point
      entry = entry_index(n, tri[(exit_edge + 1) % 3]);
      t = n;
    } else {
      return false;  // cannot happen for a valid start; be conservative
    }
  }
  return false;
}



bool segment_in_workspace(const TriangleMesh& mesh, Point a, Point b) { return SegmentWalker(mesh).contains(a, b); }

}  // namespace vigil::distance
