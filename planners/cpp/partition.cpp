#include "planners/cpp/partition.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "geometry/triangulation/triangle_mesh.hpp"

namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Ring;

std::uint64_t pair_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// Convex (every turn left or straight) with no vertex twice, after dropping consecutive
// repeats of a coordinate (the trapezoids' corners can coincide with a vertex of W in the limit
// of the shear; the triangulation's vertices never do, so there this is the plain test).
bool convex_without_repeats(const std::vector<int>& ids, const std::vector<Point>& points) {
  Ring ring;
  for (int id : ids)
    if (ring.empty() || !(points[id] == ring.back())) ring.push_back(points[id]);
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  Ring sorted = ring;
  std::sort(sorted.begin(), sorted.end(), [](Point a, Point b) { return std::tie(a.x, a.y) < std::tie(b.x, b.y); });
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    if (geometry::orientation(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]) < 0) return false;
  return true;
}

// Rotates `ids` so that it starts at `first`.
std::vector<int> starting_at(const std::vector<int>& ids, int first) {
  const auto it = std::find(ids.begin(), ids.end(), first);
  std::vector<int> out(it, ids.end());
  out.insert(out.end(), ids.begin(), it);
  return out;
}

// The ring's coordinates without repeated or collinear vertices (exact orientation), so a
// trapezoid comes out as a strictly convex polygon; fewer than three vertices = zero area.
Ring cleaned(const std::vector<int>& ids, const std::vector<Point>& points) {
  Ring ring;
  for (int id : ids)
    if (ring.empty() || !(points[id] == ring.back())) ring.push_back(points[id]);
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  for (std::size_t i = 0; ring.size() >= 3 && i < ring.size();) {
    const std::size_t n = ring.size();
    if (geometry::orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) == 0) {
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      i = 0;  // a removal can make the neighbours collinear; pieces are small
    } else {
      ++i;
    }
  }
  if (ring.size() < 3) ring.clear();
  return ring;
}

bool lex_less(Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

}  // namespace

std::optional<Partition> partition_from_name(const std::string& name) {
  for (const Partition p : {Partition::triangles, Partition::hertel_mehlhorn, Partition::trapezoids, Partition::trapezoids_merged})
    if (name == partition_name(p)) return p;
  return std::nullopt;
}

const char* partition_name(Partition partition) {
  switch (partition) {
    case Partition::triangles: return "triangles";
    case Partition::hertel_mehlhorn: return "hertel_mehlhorn";
    case Partition::trapezoids: return "trapezoids";
    case Partition::trapezoids_merged: return "trapezoids_merged";
  }
  return "?";
}

// The paper, §4.1: "The primal convex partition is found by Seidel's algorithm [23]" (Seidel
// 1991, randomized incremental trapezoidal decomposition). We compute the same decomposition
// (it is unique given the vertical direction) by a plane sweep instead of Seidel's randomized
// incremental construction: the output does not depend on the insertion order, a sweep is
// deterministic without a seed, simpler to get right on degenerate input, and O(n log n) in
// predicates (O(n^2) memory moves in the status array, harmless at W's few thousand vertices).
//
// Symbolic tie-break: events are taken in lexicographic (x, y) order, which is a sweep in the
// direction (1, ε) for an infinitesimal ε, i.e. a tiny shear x' = x + εy. Under it no two
// vertices share an x', a vertical edge of W leans slightly to the right going up, and
// "vertical" extensions are the lines x' = const, which become exactly vertical as ε -> 0.
// Orientation is invariant under the shear, so every decision uses only exact orientation
// predicates on input coordinates (geometry::orientation, CGAL Epick) and lexicographic
// comparisons. In the limit, a trapezoid between two vertices with the same x, or beside a
// vertical edge, has zero area: those pieces are dropped (ConvexPartition::degenerate_dropped).
//
// The only constructions are the corners where the vertical line through a vertex v meets an
// edge e: (v.x, y_e(v.x)), with x = v.x exact and y rounded to double. Rounding can matter only
// there: a corner may sit a few ulps of y off its edge, so a piece may stick out of W, or leave a
// sliver of W uncovered, by about that much times the edge's length (the tests bound the sum of
// areas at 1e-12 |W|; exact where every corner is representable); and on a nearly vertical edge
// rounding could put a corner past v, so y is clamped to v.y and to the edge's y-range to keep
// each wall's vertices in order. Walls are exactly vertical and the two pieces beside one share
// its corners, so they never overlap across it.
PieceSet trapezoidal_decomposition(const std::vector<geometry::PolygonWithHoles>& workspace) {
  PieceSet out;
  auto& P = out.points;
  std::map<std::pair<double, double>, int> id_of;  // rings of W may share a vertex (a pinch)
  auto point_id = [&](Point p) {
    const auto [it, inserted] = id_of.emplace(std::pair{p.x, p.y}, static_cast<int>(P.size()));
    if (inserted) P.push_back(p);
    return it->second;
  };
  struct Edge {
    int left, right;  // left <lex right
  };
  std::vector<Edge> edges;
  auto add_ring = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      int a = point_id(ring[i]), b = point_id(ring[(i + 1) % ring.size()]);
      if (a == b) continue;
      if (lex_less(P[b], P[a])) std::swap(a, b);
      edges.push_back({a, b});
    }
  };
  for (const auto& polygon : workspace) {
    add_ring(polygon.outer);
    for (const Ring& h : polygon.holes) add_ring(h);
  }
  // An edge listed twice (two rings along one segment) separates nothing: interior is decided by
  // the parity of the edges below a point, which two copies do not change.
  {
    std::sort(edges.begin(), edges.end(), [](Edge a, Edge b) { return std::tie(a.left, a.right) < std::tie(b.left, b.right); });
    std::vector<Edge> kept;
    for (std::size_t i = 0; i < edges.size();) {
      std::size_t j = i;
      while (j < edges.size() && edges[j].left == edges[i].left && edges[j].right == edges[i].right) ++j;
      if ((j - i) % 2 == 1) kept.push_back(edges[i]);
      i = j;
    }
    edges = std::move(kept);
  }
  std::vector<std::vector<int>> outgoing(P.size());
  for (std::size_t e = 0; e < edges.size(); ++e) outgoing[edges[e].left].push_back(static_cast<int>(e));
  std::vector<int> events(P.size());
  std::iota(events.begin(), events.end(), 0);
  std::sort(events.begin(), events.end(), [&](int a, int b) { return lex_less(P[a], P[b]); });

  std::unordered_map<std::uint64_t, int> corner_id;
  // Where the vertical line through v meets edge e (e spans v in the sweep order, or ends at v).
  auto corner = [&](int v, int e) {
    if (edges[e].left == v || edges[e].right == v) return v;
    const auto [it, inserted] = corner_id.emplace(pair_key(v, e), static_cast<int>(P.size()));
    if (!inserted) return it->second;
    const Point l = P[edges[e].left], r = P[edges[e].right], p = P[v];
    // e spans v strictly and v is not on e, so l.x < r.x (a vertical e would contain v).
    double y = p.x == l.x ? l.y : p.x == r.x ? r.y : l.y + (r.y - l.y) * ((p.x - l.x) / (r.x - l.x));
    y = std::clamp(y, std::min(l.y, r.y), std::max(l.y, r.y));
    y = geometry::orientation(l, r, p) > 0 ? std::min(y, p.y) : std::max(y, p.y);
    P.push_back({p.x, y});
    return it->second;
  };
  auto below = [&](int e, Point p) { return geometry::orientation(P[edges[e].left], P[edges[e].right], p) > 0; };
  auto wall = [](int bottom, int v, int top) {  // bottom -> top, without repeats
    std::vector<int> w{bottom};
    if (v != w.back()) w.push_back(v);
    if (top != w.back()) w.push_back(top);
    return w;
  };

  // The sweep status: edges crossing the sweep line, bottom to top. The gap between status[g-1]
  // and status[g] is interior to W exactly when g is odd. An open trapezoid is kept on the edge
  // below its gap, with its left wall (bottom -> top).
  std::vector<int> status;
  std::unordered_map<int, std::vector<int>> open;
  auto fail = [&](const std::string& what, int v) {
    throw std::runtime_error("trapezoidal decomposition: " + what + " at (" + std::to_string(P[v].x) + ", " +
                             std::to_string(P[v].y) + "); W is not a set of simple, non-crossing rings");
  };
  for (const int v : events) {
    const Point p = P[v];
    const auto lo = static_cast<std::size_t>(
        std::partition_point(status.begin(), status.end(), [&](int e) { return below(e, p); }) - status.begin());
    std::size_t hi = lo;
    std::vector<int> starting = outgoing[v];
    while (hi < status.size() && geometry::orientation(P[edges[status[hi]].left], P[edges[status[hi]].right], p) == 0) {
      const int e = status[hi];
      if (edges[e].right != v) {  // v lies inside e (a ring touching another's edge): split e at v
        const Edge rest{v, edges[e].right};
        edges[e].right = v;
        edges.push_back(rest);
        starting.push_back(static_cast<int>(edges.size()) - 1);
      }
      ++hi;
    }
    if (hi == lo && starting.empty()) continue;  // a vertex whose edges cancelled
    // Close the open trapezoids of the gaps that v bounds, with their right wall through v.
    for (std::size_t g = std::max<std::size_t>(lo, 1); g <= hi && g < status.size(); ++g) {
      if (g % 2 == 0) continue;
      const int bottom = status[g - 1], top = status[g];
      const auto it = open.find(bottom);
      if (it == open.end()) fail("an interior gap without an open trapezoid", v);
      const std::vector<int> left = std::move(it->second);
      open.erase(it);
      const std::vector<int> right = wall(corner(v, bottom), v, corner(v, top));
      std::vector<int> ring{left.front()};
      ring.insert(ring.end(), right.begin(), right.end());
      for (std::size_t i = left.size() - 1; i >= 1; --i) ring.push_back(left[i]);
      std::vector<int> piece;
      for (int id : ring)
        if (piece.empty() || piece.back() != id) piece.push_back(id);
      while (piece.size() > 1 && piece.front() == piece.back()) piece.pop_back();
      out.pieces.push_back(std::move(piece));
    }
    // Replace the edges through v by those leaving it, ordered bottom to top around v.
    std::sort(starting.begin(), starting.end(), [&](int a, int b) {
      return geometry::orientation(p, P[edges[a].right], P[edges[b].right]) > 0;
    });
    for (std::size_t i = 1; i < starting.size(); ++i)
      if (geometry::orientation(p, P[edges[starting[i - 1]].right], P[edges[starting[i]].right]) == 0)
        fail("two overlapping edges", v);
    status.erase(status.begin() + static_cast<std::ptrdiff_t>(lo), status.begin() + static_cast<std::ptrdiff_t>(hi));
    status.insert(status.begin() + static_cast<std::ptrdiff_t>(lo), starting.begin(), starting.end());
    // Open a trapezoid in every interior gap that v now bounds, with its left wall through v.
    for (std::size_t g = std::max<std::size_t>(lo, 1); g <= lo + starting.size() && g < status.size(); ++g) {
      if (g % 2 == 0) continue;
      if (!open.emplace(status[g - 1], wall(corner(v, status[g - 1]), v, corner(v, status[g]))).second)
        fail("an edge below two open trapezoids", v);
    }
  }
  if (!status.empty() || !open.empty()) throw std::runtime_error("trapezoidal decomposition: the sweep did not close (internal error)");
  return out;
}

std::vector<std::vector<int>> merge_while_convex(const std::vector<Point>& points, std::vector<std::vector<int>> piece) {
  const int np = static_cast<int>(piece.size());
  std::vector<int> owner(np);
  std::iota(owner.begin(), owner.end(), 0);
  auto find = [&](int t) {
    while (owner[t] != t) t = owner[t] = owner[owner[t]];
    return t;
  };
  std::unordered_map<std::uint64_t, int> edge_piece;  // directed edge a -> b: its piece
  for (int t = 0; t < np; ++t)
    for (std::size_t i = 0; i < piece[t].size(); ++i)
      edge_piece.emplace(pair_key(piece[t][i], piece[t][(i + 1) % piece[t].size()]), t);
  // Hertel-Mehlhorn: remove every shared edge whose removal keeps both sides' union convex.
  // Longest first (a deterministic order that tends to leave fewer pieces).
  struct Diagonal {
    int t, u, a, b;
    double length;
  };
  std::vector<Diagonal> diagonals;
  for (int t = 0; t < np; ++t)
    for (std::size_t i = 0; i < piece[t].size(); ++i) {
      const int a = piece[t][i], b = piece[t][(i + 1) % piece[t].size()];
      const auto it = edge_piece.find(pair_key(b, a));
      if (it == edge_piece.end() || it->second <= t) continue;
      diagonals.push_back({t, it->second, a, b, geometry::distance(points[a], points[b])});
    }
  std::stable_sort(diagonals.begin(), diagonals.end(), [](const Diagonal& x, const Diagonal& y) { return x.length > y.length; });
  for (const Diagonal& d : diagonals) {
    const int pa = find(d.t), pb = find(d.u);
    if (pa == pb) continue;
    // In pa's CCW ring the edge runs a -> b, in pb's b -> a.
    const std::vector<int> ra = starting_at(piece[pa], d.b);  // b ... a
    const std::vector<int> rb = starting_at(piece[pb], d.a);  // a ... b
    if (ra.empty() || ra.back() != d.a || rb.empty() || rb.back() != d.b) continue;
    std::vector<int> merged = ra;
    merged.insert(merged.end(), rb.begin() + 1, rb.end() - 1);
    if (!convex_without_repeats(merged, points)) continue;
    piece[pa] = std::move(merged);
    piece[pb].clear();
    owner[pb] = pa;
  }
  std::vector<std::vector<int>> out;
  for (int t = 0; t < np; ++t)
    if (find(t) == t) out.push_back(std::move(piece[t]));
  return out;
}

ConvexPartition convex_partition(const std::vector<geometry::PolygonWithHoles>& workspace, Partition partition) {
  ConvexPartition out;
  if (partition == Partition::triangles || partition == Partition::hertel_mehlhorn) {
    std::vector<Ring> rings;
    for (const auto& polygon : workspace) {
      rings.push_back(polygon.outer);
      for (const Ring& h : polygon.holes) rings.push_back(h);
    }
    const geometry::TriangleMesh mesh(rings);
    std::vector<Point> points;
    // Mesh vertex ids are dense from 0; the triangles name every vertex the mesh has.
    std::vector<std::vector<int>> pieces;
    int max_id = -1;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const auto& tri = mesh.triangle(static_cast<int>(t));
      pieces.push_back({tri[0], tri[1], tri[2]});
      max_id = std::max({max_id, tri[0], tri[1], tri[2]});
    }
    for (int v = 0; v <= max_id; ++v) points.push_back(mesh.vertex(v));
    if (partition == Partition::hertel_mehlhorn) pieces = merge_while_convex(points, std::move(pieces));
    for (const auto& ids : pieces) {  // as the triangulation gives them (no cleaning: no repeats)
      Ring ring;
      for (int v : ids) ring.push_back(points[v]);
      out.pieces.push_back(std::move(ring));
    }
    return out;
  }
  PieceSet set = trapezoidal_decomposition(workspace);
  if (partition == Partition::trapezoids_merged) set.pieces = merge_while_convex(set.points, std::move(set.pieces));
  for (const auto& ids : set.pieces) {
    Ring ring = cleaned(ids, set.points);
    if (ring.empty()) ++out.degenerate_dropped;
    else out.pieces.push_back(std::move(ring));
  }
  return out;
}

std::vector<Ring> primal_convex_partition(const std::vector<geometry::PolygonWithHoles>& workspace, bool merge) {
  return convex_partition(workspace, merge ? Partition::hertel_mehlhorn : Partition::triangles).pieces;
}

}  // namespace vigil::planners
