#include "geometry/region/region.hpp"
#include "geometry/region/strictly_simple.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "geometry/triangulation/triangle_mesh.hpp"

namespace vigil::geometry {

namespace cl = ClipperLib;

// A tile of a tiled region that grows past this many vertices is split again (apply_piecewise).
constexpr std::size_t kResplitVertices = 1024;

namespace {

cl::Path to_path(const Region::GridRing& ring) {
  cl::Path path;
  path.reserve(ring.size());
  for (const auto& g : ring) path.emplace_back(g.x, g.y);
  return path;
}

cl::Paths to_paths(const std::vector<Region::GridRing>& rings) {
  cl::Paths paths;
  paths.reserve(rings.size());
  for (const auto& r : rings) paths.push_back(to_path(r));
  return paths;
}

Region::GridRing from_path(const cl::Path& path) {
  Region::GridRing ring;
  ring.reserve(path.size());
  for (const auto& p : path) ring.push_back({p.X, p.Y});
  return ring;
}

// Twice the signed area, exactly, in grid units squared.
__int128 twice_area(const Region::GridRing& ring) {
  __int128 sum = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    sum += static_cast<__int128>(ring[j].x) * ring[i].y - static_cast<__int128>(ring[i].x) * ring[j].y;
  return sum;
}

cl::Path ring_to_path(const Ring& ring) {
  cl::Path path;
  path.reserve(ring.size());
  for (Point p : ring) {
    const auto g = Region::to_grid(p);
    if (path.empty() || path.back().X != g.x || path.back().Y != g.y) path.emplace_back(g.x, g.y);
  }
  while (path.size() > 1 && path.front() == path.back()) path.pop_back();
  return path;
}

std::vector<Region::GridRing> execute(cl::ClipType type, const cl::Paths& subject, const cl::Paths& clip) {
  if (subject.empty() && (clip.empty() || type != cl::ctUnion)) return {};
  cl::Clipper clipper;
  clipper.AddPaths(subject, cl::ptSubject, true);
  clipper.AddPaths(clip, cl::ptClip, true);
  cl::Paths solution;
  if (!clipper.Execute(type, solution, cl::pftNonZero, cl::pftNonZero))
    throw std::runtime_error("polygon clipping failed");
  std::vector<Region::GridRing> rings;
  rings.reserve(solution.size());
  for (const auto& path : solution)
    if (path.size() >= 3) rings.push_back(from_path(path));
  return rings;
}

std::size_t vertex_count_of(const std::vector<Region::GridRing>& rings) {
  std::size_t n = 0;
  for (const auto& r : rings) n += r.size();
  return n;
}

// Could Clipper's strictly-simple mode treat these output rings differently from the plain mode?
// It does where the boundary touches itself: at a vertex that two rings, or one ring twice, pass
// through (DoSimplePolygons splits rings there), and where a vertex lies on another edge at the
// scanline, up to the rounding of that edge's x (ProcessEdgesAtTopOfScanbeam adds a vertex and a
// join there). So: true when some vertex repeats, or lies within 2 grid units in x of an edge that
// is not one of its own two, at its own y. Conservative: a false alarm only costs the slow path.
bool may_touch_itself(const cl::Paths& paths) {
  struct E {
    cl::IntPoint a, b;
    std::size_t ring, index;
  };
  std::vector<E> edges;
  std::vector<std::tuple<cl::cInt, cl::cInt, std::size_t, std::size_t>> vertices;
  cl::cInt x0 = 0, y0 = 0;
  bool first = true;
  for (std::size_t r = 0; r < paths.size(); ++r) {
    const auto& path = paths[r];
    for (std::size_t i = 0; i < path.size(); ++i) {
      edges.push_back({path[i], path[(i + 1) % path.size()], r, i});
      vertices.emplace_back(path[i].X, path[i].Y, r, i);
      if (first) x0 = path[i].X, y0 = path[i].Y, first = false;
      x0 = std::min(x0, path[i].X), y0 = std::min(y0, path[i].Y);
    }
  }
  if (edges.empty()) return false;
  {
    std::vector<std::pair<cl::cInt, cl::cInt>> points;
    points.reserve(vertices.size());
    for (const auto& [x, y, r, i] : vertices) points.emplace_back(x, y);
    std::sort(points.begin(), points.end());
    if (std::adjacent_find(points.begin(), points.end()) != points.end()) return true;
  }
  // Edges into square cells as large as the mean edge's box, so that a typical edge meets a few
  // cells; an edge whose box spans more than 64 cells is checked against every vertex instead.
  double extent = 0;
  for (const auto& e : edges)
    extent += static_cast<double>(std::max(std::abs(e.b.X - e.a.X), std::abs(e.b.Y - e.a.Y)));
  const double side = std::max(4.0, extent / static_cast<double>(edges.size()));
  auto cell = [&](cl::cInt v, cl::cInt lo) { return static_cast<std::int64_t>(std::floor(static_cast<double>(v - lo) / side)); };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  std::vector<std::size_t> long_edges;
  auto key = [](std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) | static_cast<std::uint32_t>(cy);
  };
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto& e = edges[k];
    const std::int64_t cx0 = cell(std::min(e.a.X, e.b.X) - 2, x0), cx1 = cell(std::max(e.a.X, e.b.X) + 2, x0);
    const std::int64_t cy0 = cell(std::min(e.a.Y, e.b.Y), y0), cy1 = cell(std::max(e.a.Y, e.b.Y), y0);
    if ((cx1 - cx0 + 1) * (cy1 - cy0 + 1) > 64) {
      long_edges.push_back(k);
      continue;
    }
    for (std::int64_t cx = cx0; cx <= cx1; ++cx)
      for (std::int64_t cy = cy0; cy <= cy1; ++cy) grid[key(cx, cy)].push_back(k);
  }
  auto near = [&](const E& e, cl::cInt x, cl::cInt y, std::size_t r, std::size_t i) {
    if (e.ring == r) {
      const std::size_t m = paths[r].size();
      if (e.index == i || (e.index + 1) % m == i) return false;  // the vertex's own two edges
    }
    if (y < std::min(e.a.Y, e.b.Y) || y > std::max(e.a.Y, e.b.Y)) return false;
    if (e.a.Y == e.b.Y) return x >= std::min(e.a.X, e.b.X) - 2 && x <= std::max(e.a.X, e.b.X) + 2;
    const double t = static_cast<double>(y - e.a.Y) / static_cast<double>(e.b.Y - e.a.Y);
    const double ex = static_cast<double>(e.a.X) + t * static_cast<double>(e.b.X - e.a.X);
    return std::abs(ex - static_cast<double>(x)) <= 2.0 + 1e-6 * std::abs(ex);
  };
  for (const auto& [x, y, r, i] : vertices) {
    const auto it = grid.find(key(cell(x, x0), cell(y, y0)));
    if (it != grid.end())
      for (std::size_t k : it->second)
        if (near(edges[k], x, y, r, i)) return true;
    for (std::size_t k : long_edges)
      if (near(edges[k], x, y, r, i)) return true;
  }
  return false;
}

// The union of `rings` in Clipper's strictly-simple form. Clipper 6 makes a union strictly simple
// in two ways: it keeps collinear vertices that lie between their neighbours (FixupOutPolygon,
// "preserveCol = m_PreserveCollinear || m_StrictSimple") and then splits rings at repeated
// vertices (DoSimplePolygons), comparing every vertex of a ring with every other one: quadratic
// in a ring's size (issue 9 item 8: one 48k-vertex ring took 19 s to load); it also joins edges
// that touch at a scanline. So the union runs with the first behaviour only (collinear vertices preserved for the output, not for the input,
// as in strict mode), and the strict union runs only when the boundary may touch itself
// (may_touch_itself); otherwise strict mode changes nothing but the order of the output
// (RegionComponents.FastPathMatchesStrictlySimple).
//
// The two outputs are the same rings, but not always in the same order or from the same first
// vertex, and the planners' samplers walk rings in order: below kFastUnionVertices vertices the
// strict union runs as it always did, so that guard sets stay what they were for every seed.
constexpr std::size_t kFastUnionVertices = 20000;

cl::Paths strictly_simple_union(const std::vector<Region::GridRing>& rings, bool fast) {
  const cl::Paths input = to_paths(rings);
  if (fast) {
    cl::Clipper clipper;
    clipper.AddPaths(input, cl::ptSubject, true);  // input collinear vertices dropped, as in strict mode
    clipper.PreserveCollinear(true);               // then read only by the output fix-up
    cl::Paths solution;
    clipper.Execute(cl::ctUnion, solution, cl::pftNonZero, cl::pftNonZero);
    if (!may_touch_itself(solution)) return solution;
  }
  cl::Clipper clipper;
  clipper.AddPaths(input, cl::ptSubject, true);
  clipper.StrictlySimple(true);
  cl::Paths solution;
  clipper.Execute(cl::ctUnion, solution, cl::pftNonZero, cl::pftNonZero);
  return solution;
}

}  // namespace

namespace detail {

std::vector<Region::GridRing> strictly_simple_union(const std::vector<Region::GridRing>& rings) {
  std::vector<Region::GridRing> out;
  for (const auto& path : vigil::geometry::strictly_simple_union(rings, true)) out.push_back(from_path(path));
  return out;
}

std::vector<Region::GridRing> clipper_strictly_simple_union(const std::vector<Region::GridRing>& rings) {
  cl::Clipper clipper;
  clipper.AddPaths(to_paths(rings), cl::ptSubject, true);
  clipper.StrictlySimple(true);
  cl::Paths solution;
  clipper.Execute(cl::ctUnion, solution, cl::pftNonZero, cl::pftNonZero);
  std::vector<Region::GridRing> out;
  for (const auto& path : solution) out.push_back(from_path(path));
  return out;
}

}  // namespace detail

namespace {

// Connected components: outer rings (positive area) with the holes (negative area) they contain.
// Nesting is computed here rather than taken from Clipper's PolyTree, whose strictly-simple mode
// was seen to report a hole of W as a top-level outer (filling that hole in drop_slivers).
std::vector<std::vector<Region::GridRing>> grid_components(const std::vector<Region::GridRing>& rings) {
  const cl::Paths solution = strictly_simple_union(rings, vertex_count_of(rings) > kFastUnionVertices);
  struct Outer {
    const cl::Path* path;
    double area;
    cl::cInt xmin, ymin, xmax, ymax;
  };
  std::vector<Outer> outers;
  std::vector<const cl::Path*> holes;
  for (const auto& path : solution) {
    if (path.size() < 3) continue;
    const double a = cl::Area(path);
    if (a > 0) {
      Outer o{&path, a, path[0].X, path[0].Y, path[0].X, path[0].Y};
      for (const auto& q : path) {
        o.xmin = std::min(o.xmin, q.X), o.xmax = std::max(o.xmax, q.X);
        o.ymin = std::min(o.ymin, q.Y), o.ymax = std::max(o.ymax, q.Y);
      }
      outers.push_back(o);
    } else if (a < 0) {
      holes.push_back(&path);
    }
  }
  // Smallest outers first, so that the first outer containing a hole is its innermost one.
  std::stable_sort(outers.begin(), outers.end(), [](const Outer& x, const Outer& y) { return x.area < y.area; });
  std::vector<std::vector<Region::GridRing>> out(outers.size());
  for (std::size_t i = 0; i < outers.size(); ++i) out[i].push_back(from_path(*outers[i].path));
  for (const cl::Path* hole : holes) {
    for (std::size_t i = 0; i < outers.size(); ++i) {
      const Outer& o = outers[i];
      // A hole may touch its outer ring at vertices: decide with the first vertex that is not on
      // the ring, or, when all are, with the midpoint of the first edge.
      int inside = -1;
      for (const auto& q : *hole) {
        if (q.X < o.xmin || q.X > o.xmax || q.Y < o.ymin || q.Y > o.ymax) {
          inside = 0;
          break;
        }
        inside = cl::PointInPolygon(q, *o.path);
        if (inside != -1) break;
      }
      if (inside == -1) {
        const auto& a0 = (*hole)[0];
        const auto& a1 = (*hole)[1];
        inside = cl::PointInPolygon(cl::IntPoint(a0.X + (a1.X - a0.X) / 2, a0.Y + (a1.Y - a0.Y) / 2), *o.path) != 0;
      }
      if (inside == 1) {
        out[i].push_back(from_path(*hole));
        break;
      }
    }
  }
  return out;
}

Ring to_ring(const Region::GridRing& ring) {
  Ring out;
  out.reserve(ring.size());
  for (const auto& g : ring) out.push_back(Region::from_grid(g));
  return out;
}

}  // namespace

Region::GridPoint Region::to_grid(Point p) {
  if (!(std::abs(p.x) <= kMaxAbsCoordinate && std::abs(p.y) <= kMaxAbsCoordinate))
    throw std::out_of_range("coordinate outside the region grid");
  return {std::llround(p.x * kGridUnitsPerMetre), std::llround(p.y * kGridUnitsPerMetre)};
}

Point Region::from_grid(GridPoint g) {
  return {static_cast<double>(g.x) / kGridUnitsPerMetre, static_cast<double>(g.y) / kGridUnitsPerMetre};
}

Region::Piece Region::make_piece(std::vector<GridRing> rings) {
  Piece piece{std::move(rings), {}, {}, 0, {}, {}};
  for (const auto& r : piece.rings) {
    piece.twice_area += twice_area(r);
    for (const auto& g : r) {
      piece.box.xmin = std::min(piece.box.xmin, g.x), piece.box.xmax = std::max(piece.box.xmax, g.x);
      piece.box.ymin = std::min(piece.box.ymin, g.y), piece.box.ymax = std::max(piece.box.ymax, g.y);
    }
  }
  return piece;
}

void Region::set_untiled(std::vector<GridRing> rings) {
  for (const auto& piece : pieces_) note_changed(piece.box);
  pieces_.clear();
  cuts_x_.clear();
  cuts_y_.clear();
  if (!rings.empty()) pieces_.push_back(make_piece(std::move(rings)));
  if (!pieces_.empty()) note_changed(pieces_[0].box);
}

std::vector<Region::GridRing> Region::merged_rings() const {
  if (pieces_.size() <= 1) return pieces_.empty() ? std::vector<GridRing>{} : pieces_[0].rings;
  cl::Paths all;
  for (const auto& piece : pieces_)
    for (const auto& r : piece.rings) all.push_back(to_path(r));
  return execute(cl::ctUnion, all, {});
}

void Region::tile() {
  if (pieces_.size() != 1) return;
  std::vector<GridRing> rings = std::move(pieces_[0].rings);
  const GridBox box = pieces_[0].box;
  note_changed(box);
  pieces_.clear();
  // Cuts avoid every vertex coordinate, so no true boundary edge can run along a cut.
  std::vector<std::int64_t> xs, ys;
  for (const auto& r : rings)
    for (const auto& g : r) xs.push_back(g.x), ys.push_back(g.y);
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  auto free_coordinate = [](std::int64_t c, const std::vector<std::int64_t>& taken) {
    while (std::binary_search(taken.begin(), taken.end(), c)) ++c;
    return c;
  };
  // Recursive bisection across the longer side until a piece has about 64 vertices: every level
  // clips each vertex once, so tiling costs O(n log n) instead of one clip per tile.
  constexpr std::size_t kTarget = 64;
  struct Task {
    std::vector<GridRing> rings;
    GridBox box;
  };
  std::vector<Task> stack;
  stack.push_back({std::move(rings), box});
  while (!stack.empty()) {
    Task task = std::move(stack.back());
    stack.pop_back();
    const std::int64_t w = task.box.xmax - task.box.xmin, h = task.box.ymax - task.box.ymin;
    if (vertex_count_of(task.rings) <= kTarget || std::max(w, h) < 1000) {
      pieces_.push_back(make_piece(std::move(task.rings)));
      continue;
    }
    const bool vertical = w >= h;
    const std::int64_t cut = vertical ? free_coordinate(task.box.xmin + w / 2, xs)
                                      : free_coordinate(task.box.ymin + h / 2, ys);
    (vertical ? cuts_x_ : cuts_y_).push_back(cut);
    const std::int64_t x0 = task.box.xmin - 1, y0 = task.box.ymin - 1, x1 = task.box.xmax + 1, y1 = task.box.ymax + 1;
    const cl::Path low = vertical ? cl::Path{{x0, y0}, {cut, y0}, {cut, y1}, {x0, y1}}
                                  : cl::Path{{x0, y0}, {x1, y0}, {x1, cut}, {x0, cut}};
    const cl::Path high = vertical ? cl::Path{{cut, y0}, {x1, y0}, {x1, y1}, {cut, y1}}
                                   : cl::Path{{x0, cut}, {x1, cut}, {x1, y1}, {x0, y1}};
    const cl::Paths subject = to_paths(task.rings);
    for (const cl::Path* half : {&high, &low}) {
      auto part = execute(cl::ctIntersection, subject, {*half});
      if (part.empty()) continue;
      Piece piece = make_piece(std::move(part));
      stack.push_back({std::move(piece.rings), piece.box});
    }
  }
  std::sort(cuts_x_.begin(), cuts_x_.end());
  std::sort(cuts_y_.begin(), cuts_y_.end());
  cuts_x_.erase(std::unique(cuts_x_.begin(), cuts_x_.end()), cuts_x_.end());
  cuts_y_.erase(std::unique(cuts_y_.begin(), cuts_y_.end()), cuts_y_.end());
}

bool Region::on_cut(const GridPoint& a, const GridPoint& b) const {
  return (a.x == b.x && std::binary_search(cuts_x_.begin(), cuts_x_.end(), a.x)) ||
         (a.y == b.y && std::binary_search(cuts_y_.begin(), cuts_y_.end(), a.y));
}

namespace {

__int128 cross(const Region::GridPoint& o, const Region::GridPoint& a, const Region::GridPoint& b) {
  return static_cast<__int128>(a.x - o.x) * (b.y - o.y) - static_cast<__int128>(a.y - o.y) * (b.x - o.x);
}
int sign(__int128 v) { return (v > 0) - (v < 0); }
bool on_segment(const Region::GridPoint& a, const Region::GridPoint& b, const Region::GridPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
// Segment ab's bounding box misses the closed box (any struct with xmin, ymin, xmax, ymax): then
// the segment misses it too. window_ring and interiors_disjoint both filter edges by it.
template <class Box>
bool edge_off_box(const Box& box, const Region::GridPoint& a, const Region::GridPoint& b) {
  return std::max(a.x, b.x) < box.xmin || std::min(a.x, b.x) > box.xmax || std::max(a.y, b.y) < box.ymin ||
         std::min(a.y, b.y) > box.ymax;
}
// Closed segments ab and cd share a point (touching and collinear overlap included), exactly.
bool segments_meet(const Region::GridPoint& a, const Region::GridPoint& b, const Region::GridPoint& c,
                   const Region::GridPoint& d) {
  if (std::max(a.x, b.x) < std::min(c.x, d.x) || std::max(c.x, d.x) < std::min(a.x, b.x) ||
      std::max(a.y, b.y) < std::min(c.y, d.y) || std::max(c.y, d.y) < std::min(a.y, b.y))
    return false;
  const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
  const int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}
// Winding number of the oriented rings around p, a point on none of them (crossing rule with
// half-open edges, exact).
int winding_at(const std::vector<Region::GridRing>& rings, const Region::GridPoint& p) {
  int winding = 0;
  for (const auto& ring : rings) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const auto& a = ring[j];
      const auto& b = ring[i];
      if (a.y <= p.y) {
        if (b.y > p.y && cross(a, b, p) > 0) ++winding;
      } else if (b.y <= p.y && cross(a, b, p) < 0) {
        --winding;
      }
    }
  }
  return winding;
}

// What edge ab adds to the winding number around p (crossing rule with half-open edges).
int winding_step(const Region::GridPoint& a, const Region::GridPoint& b, const Region::GridPoint& p) {
  if (a.y <= p.y) return b.y > p.y && cross(a, b, p) > 0 ? 1 : 0;
  return b.y <= p.y && cross(a, b, p) < 0 ? -1 : 0;
}

// `ring` as seen from inside `box`: its edges whose boxes meet the box are kept as they are, and
// each run of edges that stays off it is replaced by the chord between the run's ends when the
// chord stays off the box too and the run and the chord wind 0 times around it (else the run is
// halved and each half tried). The winding number at every point of the box is then the same, so
// under the nonzero rule the ring's set within the box is the same, with the same vertices there
// (up to Clipper's rounding where a chord crosses a long edge outside the box). A ring wholly off
// the box becomes nothing (winding 0) or a rectangle around the box.
struct Window {
  std::int64_t xmin, ymin, xmax, ymax;
};
void window_ring(const Region::GridRing& ring, const Window& box, std::vector<Region::GridRing>& out) {
  const std::size_t n = ring.size();
  if (n < 3) return;
  auto off = [&](const Region::GridPoint& a, const Region::GridPoint& b) { return edge_off_box(box, a, b); };
  const Region::GridPoint corner{box.xmin, box.ymin};
  std::size_t start = n;
  for (std::size_t i = 0; i < n && start == n; ++i)
    if (!off(ring[i], ring[(i + 1) % n])) start = i;
  if (start == n) {
    int winding = 0;
    for (std::size_t i = 0; i < n; ++i) winding += winding_step(ring[i], ring[(i + 1) % n], corner);
    const Window g{box.xmin - 1, box.ymin - 1, box.xmax + 1, box.ymax + 1};
    Region::GridRing around{{g.xmin, g.ymin}, {g.xmax, g.ymin}, {g.xmax, g.ymax}, {g.xmin, g.ymax}};
    if (winding < 0) std::reverse(around.begin(), around.end());
    for (int k = 0; k < std::abs(winding); ++k) out.push_back(around);
    return;
  }
  auto at = [&](std::size_t k) -> const Region::GridPoint& { return ring[(start + k) % n]; };
  Region::GridRing kept;
  // Emits the vertices after at(a) up to at(b) for a run of off-box edges from at(a) to at(b).
  auto emit_run = [&](auto& self, std::size_t a, std::size_t b) -> void {
    if (b - a > 1 && off(at(a), at(b))) {
      int winding = winding_step(at(b), at(a), corner);
      for (std::size_t k = a; k < b; ++k) winding += winding_step(at(k), at(k + 1), corner);
      if (winding == 0) {
        kept.push_back(at(b));
        return;
      }
    }
    if (b - a == 1) {
      kept.push_back(at(b));
      return;
    }
    const std::size_t mid = a + (b - a) / 2;
    self(self, a, mid);
    self(self, mid, b);
  };
  kept.push_back(at(0));
  for (std::size_t k = 0; k < n;) {
    if (!off(at(k), at(k + 1))) {
      if (k + 1 < n) kept.push_back(at(k + 1));
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < n && off(at(end), at(end + 1))) ++end;
    emit_run(emit_run, k, end);  // ends at at(end), which is at(0) again when end == n
    if (end == n) kept.pop_back();
    k = end;
  }
  if (kept.size() >= 3) out.push_back(std::move(kept));
}

}  // namespace

template <class Op>
Region& Region::apply_piecewise(const std::vector<const Region*>& others, Op op, bool keep_disjoint, bool window) {
  std::size_t other_vertices = 0;
  for (const Region* other : others) other_vertices += other->vertex_count();
  if (vertex_count() > kTilingThreshold && other_vertices * 4 < vertex_count()) tile();
  std::vector<Piece> result;
  result.reserve(pieces_.size());
  std::vector<std::int64_t> new_cuts_x, new_cuts_y;
  for (auto& piece : pieces_) {
    cl::Paths clip;
    std::vector<GridRing> windowed;
    const Window grown{piece.box.xmin - 1, piece.box.ymin - 1, piece.box.xmax + 1, piece.box.ymax + 1};
    for (const Region* other : others)
      for (const auto& o : other->pieces_)
        if (o.box.overlaps(piece.box))
          for (const auto& r : o.rings) {
            if (!window) {
              clip.push_back(to_path(r));
              continue;
            }
            windowed.clear();
            window_ring(r, grown, windowed);
            for (const auto& w : windowed) clip.push_back(to_path(w));
          }
    if (clip.empty()) {
      if (keep_disjoint) result.push_back(std::move(piece));
      else note_changed(piece.box);
      continue;
    }
    note_changed(piece.box);
    auto rings = execute(op, to_paths(piece.rings), clip);
    if (rings.empty()) continue;
    // A tile grows with every subtraction that cuts into it (the boundary of each view a guard
    // adds); split again past kResplitVertices, a tile of U at d = 1 m gathered thousands of
    // vertices and every operation on it cost as much (87 % of RDS at 40,000 guards on 2p04).
    // The new cuts avoid the piece's vertex coordinates, as tile()'s avoid the region's.
    if (!(cuts_x_.empty() && cuts_y_.empty()) && vertex_count_of(rings) > kResplitVertices) {
      Region part;
      part.set_untiled(std::move(rings));
      part.tile();
      for (auto& p : part.pieces_) result.push_back(std::move(p));
      new_cuts_x.insert(new_cuts_x.end(), part.cuts_x_.begin(), part.cuts_x_.end());
      new_cuts_y.insert(new_cuts_y.end(), part.cuts_y_.begin(), part.cuts_y_.end());
      continue;
    }
    result.push_back(make_piece(std::move(rings)));
  }
  pieces_ = std::move(result);
  if (!new_cuts_x.empty() || !new_cuts_y.empty()) {
    // New cuts can make an edge of another piece a cut edge: its border edges are measured again.
    // Only a piece whose box spans a new cut can have an edge along it (all of them were reset
    // before: per resplit, every tile's border was rebuilt, which BP's per-tile frontier felt).
    auto spans = [](const std::vector<std::int64_t>& cuts, std::int64_t lo, std::int64_t hi) {
      for (const std::int64_t c : cuts)
        if (lo <= c && c <= hi) return true;
      return false;
    };
    for (auto& piece : pieces_)
      if (spans(new_cuts_x, piece.box.xmin, piece.box.xmax) || spans(new_cuts_y, piece.box.ymin, piece.box.ymax))
        piece.border.reset();
    cuts_x_.insert(cuts_x_.end(), new_cuts_x.begin(), new_cuts_x.end());
    cuts_y_.insert(cuts_y_.end(), new_cuts_y.begin(), new_cuts_y.end());
    std::sort(cuts_x_.begin(), cuts_x_.end());
    std::sort(cuts_y_.begin(), cuts_y_.end());
    cuts_x_.erase(std::unique(cuts_x_.begin(), cuts_x_.end()), cuts_x_.end());
    cuts_y_.erase(std::unique(cuts_y_.begin(), cuts_y_.end()), cuts_y_.end());
  }
  if (pieces_.empty()) cuts_x_.clear(), cuts_y_.clear();
  return *this;
}

namespace {

// Above this many rings, union_of works by divide and conquer (below, one Clipper union as ever).
constexpr std::size_t kUnionLeaf = 512;

// The union of paths[order[lo..hi)], split at the median of the rings' box centres across the
// wider extent, so that each half is a compact patch whose union has few vertices. One Clipper
// union of n overlapping rings keeps every edge that crosses a scanline in its active list (all
// of them when the rings overlap, as 20,000 guards of a 10 m room do: 52 s, issue 9 item 8);
// merging patches keeps that list to the patches' boundaries.
std::vector<Region::GridRing> union_by_patches(const cl::Paths& paths, std::vector<std::size_t>& order,
                                               std::size_t lo, std::size_t hi,
                                               const std::vector<std::pair<double, double>>& centre) {
  if (hi - lo <= kUnionLeaf) {
    cl::Paths leaf;
    leaf.reserve(hi - lo);
    for (std::size_t i = lo; i < hi; ++i) leaf.push_back(paths[order[i]]);
    return execute(cl::ctUnion, leaf, {});
  }
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (std::size_t i = lo; i < hi; ++i) {
    const auto [x, y] = centre[order[i]];
    xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  const bool by_x = xmax - xmin >= ymax - ymin;
  const std::size_t mid = lo + (hi - lo) / 2;
  // Ties broken by input index: the split, and so the result, depends on the input alone.
  std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(lo), order.begin() + static_cast<std::ptrdiff_t>(mid),
                   order.begin() + static_cast<std::ptrdiff_t>(hi), [&](std::size_t a, std::size_t b) {
                     const double ca = by_x ? centre[a].first : centre[a].second;
                     const double cb = by_x ? centre[b].first : centre[b].second;
                     return ca != cb ? ca < cb : a < b;
                   });
  auto left = union_by_patches(paths, order, lo, mid, centre);
  const auto right = union_by_patches(paths, order, mid, hi, centre);
  cl::Paths both = to_paths(left);
  for (const auto& r : right) both.push_back(to_path(r));
  return execute(cl::ctUnion, both, {});
}

}  // namespace

Region Region::union_of(const std::vector<Ring>& rings) {
  cl::Paths paths;
  for (const Ring& r : rings) {
    auto path = ring_to_path(r);
    if (path.size() < 3) continue;
    if (!cl::Orientation(path)) std::reverse(path.begin(), path.end());
    paths.push_back(std::move(path));
  }
  Region region;
  if (paths.size() <= kUnionLeaf) {
    region.set_untiled(execute(cl::ctUnion, paths, {}));
    return region;
  }
  std::vector<std::pair<double, double>> centre;
  centre.reserve(paths.size());
  for (const auto& path : paths) {
    cl::cInt x0 = path[0].X, x1 = x0, y0 = path[0].Y, y1 = y0;
    for (const auto& q : path) x0 = std::min(x0, q.X), x1 = std::max(x1, q.X), y0 = std::min(y0, q.Y), y1 = std::max(y1, q.Y);
    centre.emplace_back(0.5 * (static_cast<double>(x0) + static_cast<double>(x1)),
                        0.5 * (static_cast<double>(y0) + static_cast<double>(y1)));
  }
  std::vector<std::size_t> order(paths.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  region.set_untiled(union_by_patches(paths, order, 0, paths.size(), centre));
  return region;
}

Region Region::from_ring(const Ring& ring) { return union_of({ring}); }

Region Region::disjoint_union(const std::vector<PolygonWithHoles>& polygons) {
  // No cuts: every piece is a whole polygon, so no edge is a tiling artefact, and merged_rings()
  // (components, rings, unite) unites the pieces as for a tiled region.
  Region region;
  for (const auto& polygon : polygons) {
    Region one = from_polygon(polygon);
    for (auto& piece : one.pieces_) region.pieces_.push_back(std::move(piece));
  }
  return region;
}

Region Region::from_polygon(const PolygonWithHoles& polygon) { return from_polygons({polygon}); }

Region Region::from_polygons(const std::vector<PolygonWithHoles>& polygons) {
  // Outer rings count +1 and holes -1 under the nonzero rule, whatever orientation they came in.
  cl::Paths paths;
  for (const auto& polygon : polygons) {
    auto outer = ring_to_path(polygon.outer);
    if (outer.size() < 3) continue;
    if (!cl::Orientation(outer)) std::reverse(outer.begin(), outer.end());
    paths.push_back(std::move(outer));
    for (const Ring& h : polygon.holes) {
      auto hole = ring_to_path(h);
      if (hole.size() < 3) continue;
      if (cl::Orientation(hole)) std::reverse(hole.begin(), hole.end());
      paths.push_back(std::move(hole));
    }
  }
  Region region;
  region.set_untiled(execute(cl::ctUnion, paths, {}));
  return region;
}

bool Region::interiors_disjoint(const Region& other) const {
  struct Edge {
    GridPoint a, b;
  };
  auto meets = [](const GridBox& box, const GridPoint& a, const GridPoint& b) { return !edge_off_box(box, a, b); };
  std::vector<Edge> near_p;  // the edges of a piece of this region in the common box
  // With the boundaries apart, each ring of one piece lies wholly inside or wholly outside the
  // other, and the interiors meet iff some ring lies inside (a point common to both interiors
  // has a boundary point of their intersection nearby, on one boundary and inside the other).
  auto some_ring_inside = [](const Piece& piece, const Piece& of) {
    for (const auto& ring : piece.rings) {
      if (ring.empty()) continue;
      const GridPoint& v = ring.front();
      if (v.x < of.box.xmin || v.x > of.box.xmax || v.y < of.box.ymin || v.y > of.box.ymax) continue;
      if (winding_at(of.rings, v) != 0) return true;
    }
    return false;
  };
  for (const auto& p : pieces_)
    for (const auto& q : other.pieces_) {
      if (!p.box.overlaps(q.box)) continue;
      const GridBox common{std::max(p.box.xmin, q.box.xmin), std::max(p.box.ymin, q.box.ymin),
                           std::min(p.box.xmax, q.box.xmax), std::min(p.box.ymax, q.box.ymax)};
      near_p.clear();
      for (const auto& ring : p.rings)
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
          if (meets(common, ring[j], ring[i])) near_p.push_back({ring[j], ring[i]});
      if (!near_p.empty())
        for (const auto& ring : q.rings)
          for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
            if (!meets(common, ring[j], ring[i])) continue;
            for (const Edge& e : near_p)
              if (segments_meet(e.a, e.b, ring[j], ring[i])) return false;
          }
      if (some_ring_inside(p, q) || some_ring_inside(q, p)) return false;
    }
  return true;
}

Region& Region::subtract(const Region& other) {
  if (empty() || other.empty()) return *this;
  return apply_piecewise({&other}, cl::ctDifference, true);
}

Region& Region::subtract_near(const Region& other) {
  if (empty() || other.empty()) return *this;
  return apply_piecewise({&other}, cl::ctDifference, true, true);
}

Region& Region::intersect_near(const Region& other) {
  if (empty()) return *this;
  if (other.empty()) {
    set_untiled({});
    return *this;
  }
  return apply_piecewise({&other}, cl::ctIntersection, false, true);
}

Region& Region::subtract_all(const std::vector<const Region*>& others) {
  std::vector<const Region*> nonempty;
  for (const Region* other : others)
    if (!other->empty()) nonempty.push_back(other);
  if (empty() || nonempty.empty()) return *this;
  return apply_piecewise(nonempty, cl::ctDifference, true);
}

Region& Region::intersect(const Region& other) {
  if (empty()) return *this;
  if (other.empty()) {
    set_untiled({});
    return *this;
  }
  return apply_piecewise({&other}, cl::ctIntersection, false);
}

Region& Region::unite(const Region& other) {
  if (other.empty()) return *this;
  if (empty()) return *this = other;
  cl::Paths a = to_paths(merged_rings());
  for (const auto& r : other.merged_rings()) a.push_back(to_path(r));
  set_untiled(execute(cl::ctUnion, a, {}));
  return *this;
}

double Region::area() const {
  __int128 sum = 0;  // integer sums: the same value in any order
  for (const auto& piece : pieces_) sum += piece.twice_area;
  return static_cast<double>(sum) / (2.0 * kGridUnitsPerMetre * kGridUnitsPerMetre);
}

namespace {

// Twice the signed area of `ring` clipped to the convex polygon `clip` (counter-clockwise, both in
// grid units relative to a common origin), by Sutherland-Hodgman against each edge of `clip` in
// turn. For a closed ring and a convex clip the output's signed area is the integral of the ring's
// winding number over the clip, so the outer rings and holes of a region add up to its area there.
double twice_area_clipped(const std::vector<std::pair<double, double>>& clip, std::vector<std::pair<double, double>>& a,
                          std::vector<std::pair<double, double>>& b) {
  for (std::size_t e = 0; e < clip.size() && !a.empty(); ++e) {
    const auto p = clip[e], q = clip[(e + 1) % clip.size()];
    const auto side = [&](const std::pair<double, double>& v) {
      return (q.first - p.first) * (v.second - p.second) - (q.second - p.second) * (v.first - p.first);
    };
    b.clear();
    double su = side(a.back());
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto& u = a[i == 0 ? a.size() - 1 : i - 1];
      const auto& v = a[i];
      const double sv = side(v);
      if ((su >= 0) != (sv >= 0)) {
        const double t = su / (su - sv);
        b.emplace_back(u.first + t * (v.first - u.first), u.second + t * (v.second - u.second));
      }
      if (sv >= 0) b.push_back(v);
      su = sv;
    }
    std::swap(a, b);
  }
  double sum = 0;
  for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++)
    sum += a[j].first * a[i].second - a[i].first * a[j].second;
  return sum;
}

}  // namespace

double Region::area_in_convex(const Ring& convex, double* border) const {
  if (border) *border = 0;
  if (convex.size() < 3 || pieces_.empty()) return 0;
  BBox box;
  for (const Point p : convex) box.add(p);
  const GridBox q{static_cast<std::int64_t>(std::floor(box.xmin * kGridUnitsPerMetre)) - 2,
                  static_cast<std::int64_t>(std::floor(box.ymin * kGridUnitsPerMetre)) - 2,
                  static_cast<std::int64_t>(std::ceil(box.xmax * kGridUnitsPerMetre)) + 2,
                  static_cast<std::int64_t>(std::ceil(box.ymax * kGridUnitsPerMetre)) + 2};
  // Grid units relative to the box's corner, so that the products stay far inside a double's
  // 53 bits for any polygon smaller than a few km.
  std::vector<std::pair<double, double>> clip;
  for (const Point p : convex)
    clip.emplace_back(p.x * kGridUnitsPerMetre - static_cast<double>(q.xmin), p.y * kGridUnitsPerMetre - static_cast<double>(q.ymin));
  const auto inside_clip = [&](double x, double y) {
    for (std::size_t e = 0; e < clip.size(); ++e) {
      const auto p = clip[e], r = clip[(e + 1) % clip.size()];
      if ((r.first - p.first) * (y - p.second) - (r.second - p.second) * (x - p.first) < 0) return false;
    }
    return true;
  };
  __int128 exact = 0;
  double clipped = 0, length = 0;
  std::vector<std::pair<double, double>> a, b;
  for (const auto& piece : pieces_) {
    if (!piece.box.overlaps(q)) continue;
    if (border)
      for (const auto& r : piece.rings)
        for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
          length += std::hypot(static_cast<double>(r[i].x - r[j].x), static_cast<double>(r[i].y - r[j].y));
    const double x0 = static_cast<double>(piece.box.xmin - q.xmin), y0 = static_cast<double>(piece.box.ymin - q.ymin);
    const double x1 = static_cast<double>(piece.box.xmax - q.xmin), y1 = static_cast<double>(piece.box.ymax - q.ymin);
    if (inside_clip(x0, y0) && inside_clip(x1, y0) && inside_clip(x1, y1) && inside_clip(x0, y1)) {
      exact += piece.twice_area;
      continue;
    }
    for (const auto& r : piece.rings) {
      a.clear();
      for (const auto& g : r) a.emplace_back(static_cast<double>(g.x - q.xmin), static_cast<double>(g.y - q.ymin));
      clipped += twice_area_clipped(clip, a, b);
    }
  }
  if (border) *border = length / kGridUnitsPerMetre;
  return (static_cast<double>(exact) + clipped) / (2.0 * kGridUnitsPerMetre * kGridUnitsPerMetre);
}

BBox Region::bbox() const {
  BBox box;
  for (const auto& piece : pieces_) {
    box.add(from_grid({piece.box.xmin, piece.box.ymin}));
    box.add(from_grid({piece.box.xmax, piece.box.ymax}));
  }
  return box;
}

std::size_t Region::vertex_count() const {
  std::size_t n = 0;
  for (const auto& piece : pieces_) n += vertex_count_of(piece.rings);
  return n;
}

std::vector<PolygonWithHoles> Region::components() const {
  std::vector<PolygonWithHoles> out;
  for (const auto& component : grid_components(merged_rings())) {
    PolygonWithHoles polygon;
    polygon.outer = to_ring(component[0]);
    for (std::size_t i = 1; i < component.size(); ++i) polygon.holes.push_back(to_ring(component[i]));
    out.push_back(std::move(polygon));
  }
  return out;
}

std::vector<Region> Region::component_regions() const {
  std::vector<Region> out;
  for (auto& component : grid_components(merged_rings())) {
    Region r;
    r.set_untiled(std::move(component));
    out.push_back(std::move(r));
  }
  return out;
}

// An axis-parallel edge of a piece: the line it runs along (x of a vertical edge, y of a
// horizontal one), its extent along that line, the side of the line the region lies on (the left
// of the edge's direction: outer rings are counterclockwise, holes clockwise), and its part.
struct Region::AxisEdge {
  bool vertical = false;
  bool low_side = false;  // the region lies at smaller x (vertical) or smaller y (horizontal)
  std::uint32_t part = 0;
  std::int64_t line = 0, lo = 0, hi = 0;
};

const std::vector<Region::AxisEdge>& Region::axis_edges_of(const Piece& piece) {
  if (!piece.axis_edges) {
    auto edges = std::make_shared<std::vector<AxisEdge>>();
    const auto& parts = parts_of(piece);
    constexpr std::uint32_t kNone = UINT32_MAX;
    std::vector<std::uint32_t> part_of_ring(piece.rings.size(), kNone);
    for (std::size_t k = 0; k < parts.size(); ++k)
      for (std::size_t r : parts[k].rings) part_of_ring[r] = static_cast<std::uint32_t>(k);
    for (std::size_t r = 0; r < piece.rings.size(); ++r) {
      if (part_of_ring[r] == kNone) continue;  // a ring of zero area belongs to no part
      const auto& ring = piece.rings[r];
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const GridPoint a = ring[i], b = ring[(i + 1) % ring.size()];
        if (a.x == b.x && a.y != b.y)
          edges->push_back({true, b.y > a.y, part_of_ring[r], a.x, std::min(a.y, b.y), std::max(a.y, b.y)});
        else if (a.y == b.y && a.x != b.x)
          edges->push_back({false, b.x < a.x, part_of_ring[r], a.y, std::min(a.x, b.x), std::max(a.x, b.x)});
      }
    }
    piece.axis_edges = std::move(edges);
  }
  return *piece.axis_edges;
}

std::vector<Region> Region::components_keeping_tiles() && {
  std::vector<Region> out;
  if (pieces_.empty()) return out;
  std::vector<std::size_t> first(pieces_.size() + 1, 0);  // global id of a piece's first part
  for (std::size_t i = 0; i < pieces_.size(); ++i) first[i + 1] = first[i] + parts_of(pieces_[i]).size();
  std::vector<std::size_t> parent(first.back());
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
  auto find = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  auto join = [&](std::size_t a, std::size_t b) {  // the smaller id becomes the root
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  struct Edge {
    AxisEdge e;
    std::size_t id;
  };
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    for (const AxisEdge& e : axis_edges_of(pieces_[i])) edges.push_back({e, first[i] + e.part});
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return std::tie(x.e.vertical, x.e.line, x.e.lo, x.e.hi, x.id) < std::tie(y.e.vertical, y.e.line, y.e.lo, y.e.hi, y.id);
  });
  // On one line, sorted by where they start: an edge overlaps the later ones that start before it
  // ends. Edges on the same side of a line never overlap (their parts would overlap), so the scan
  // meets only the few of the other side.
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const AxisEdge& e = edges[i].e;
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const AxisEdge& f = edges[j].e;
      if (f.vertical != e.vertical || f.line != e.line || f.lo >= e.hi) break;
      if (f.low_side != e.low_side) join(edges[i].id, edges[j].id);
    }
  }
  // Components in the order of their first part; a piece goes whole to its component, or is
  // split into one piece per component it holds parts of (rings in their order).
  std::vector<std::size_t> index(parent.size(), SIZE_MAX);  // root -> component
  std::size_t count = 0;
  for (std::size_t k = 0; k < parent.size(); ++k)
    if (find(k) == k) index[k] = count++;
  if (count == 0) {  // only rings of zero area
    *this = Region();
    return out;
  }
  if (count == 1) {
    out.push_back(std::move(*this));
    *this = Region();
    return out;
  }
  std::vector<std::vector<Piece>> pieces(count);
  std::vector<GridBox> boxes(count);
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    Piece& piece = pieces_[i];
    const auto& parts = parts_of(piece);
    if (parts.empty()) continue;
    const std::size_t c0 = index[find(first[i])];
    bool whole = true;
    for (std::size_t k = 1; k < parts.size() && whole; ++k) whole = index[find(first[i] + k)] == c0;
    auto grow = [&](std::size_t c, const GridBox& b) {
      GridBox& box = boxes[c];
      box.xmin = std::min(box.xmin, b.xmin), box.xmax = std::max(box.xmax, b.xmax);
      box.ymin = std::min(box.ymin, b.ymin), box.ymax = std::max(box.ymax, b.ymax);
    };
    if (whole) {
      grow(c0, piece.box);
      pieces[c0].push_back(std::move(piece));
      continue;
    }
    std::vector<std::pair<std::size_t, std::size_t>> ring_component;  // (component, ring)
    for (std::size_t k = 0; k < parts.size(); ++k)
      for (std::size_t r : parts[k].rings) ring_component.emplace_back(index[find(first[i] + k)], r);
    std::sort(ring_component.begin(), ring_component.end());
    for (std::size_t a = 0; a < ring_component.size();) {
      const std::size_t c = ring_component[a].first;
      std::vector<GridRing> rings;
      for (; a < ring_component.size() && ring_component[a].first == c; ++a)
        rings.push_back(std::move(piece.rings[ring_component[a].second]));
      Piece split = make_piece(std::move(rings));
      grow(c, split.box);
      pieces[c].push_back(std::move(split));
    }
  }
  // Each component keeps the cuts that cross its box: only those can hold an edge of its pieces.
  auto cuts_within = [](const std::vector<std::int64_t>& cuts, std::int64_t lo, std::int64_t hi) {
    return std::vector<std::int64_t>(std::lower_bound(cuts.begin(), cuts.end(), lo), std::upper_bound(cuts.begin(), cuts.end(), hi));
  };
  for (std::size_t c = 0; c < count; ++c) {
    Region r;
    r.pieces_ = std::move(pieces[c]);
    r.cuts_x_ = cuts_within(cuts_x_, boxes[c].xmin, boxes[c].xmax);
    r.cuts_y_ = cuts_within(cuts_y_, boxes[c].ymin, boxes[c].ymax);
    out.push_back(std::move(r));
  }
  *this = Region();
  return out;
}

std::vector<std::shared_ptr<const Region::BorderEdges>> Region::border_by_tile() const {
  std::vector<std::shared_ptr<const BorderEdges>> out;
  out.reserve(pieces_.size());
  for (const auto& piece : pieces_) {
    border_of(piece);
    out.push_back(piece.border);
  }
  return out;
}

double Region::farthest_vertex_distance(Point p) const {
  double farthest = 0;
  for (const auto& piece : pieces_)
    for (const auto& r : piece.rings)
      for (const auto& g : r) farthest = std::max(farthest, distance(p, from_grid(g)));
  return farthest;
}

void Region::track_changes() {
  track_changes_ = true;
  changed_.clear();
  for (const auto& piece : pieces_) changed_.push_back(piece.box);
}

const std::vector<Region::Part>& Region::parts_of(const Piece& piece) {
  if (!piece.parts) {
    // Outer rings (positive area) with the holes they hold, each hole in the smallest outer that
    // contains it (as grid_components decides it: the first vertex off the outer ring, else the
    // midpoint of the first edge). The piece's rings are Clipper's output, so they do not cross.
    auto parts = std::make_shared<std::vector<Part>>();
    std::vector<std::size_t> holes;
    for (std::size_t r = 0; r < piece.rings.size(); ++r) {
      const __int128 a = twice_area(piece.rings[r]);
      if (a > 0) {
        Part part{{r}, a, {}};
        for (const auto& g : piece.rings[r]) {
          part.box.xmin = std::min(part.box.xmin, g.x), part.box.xmax = std::max(part.box.xmax, g.x);
          part.box.ymin = std::min(part.box.ymin, g.y), part.box.ymax = std::max(part.box.ymax, g.y);
        }
        parts->push_back(std::move(part));
      } else if (a < 0) {
        holes.push_back(r);
      }
    }
    std::vector<std::size_t> order(parts->size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return (*parts)[x].twice_area < (*parts)[y].twice_area; });
    std::vector<cl::Path> outers(parts->size());  // converted once, on first use
    for (std::size_t h : holes) {
      const auto& hole = piece.rings[h];
      for (std::size_t k : order) {
        Part& part = (*parts)[k];
        if (outers[k].empty()) outers[k] = to_path(piece.rings[part.rings[0]]);
        const cl::Path& outer = outers[k];
        int inside = -1;
        for (const auto& g : hole) {
          if (g.x < part.box.xmin || g.x > part.box.xmax || g.y < part.box.ymin || g.y > part.box.ymax) {
            inside = 0;
            break;
          }
          inside = cl::PointInPolygon(cl::IntPoint(g.x, g.y), outer);
          if (inside != -1) break;
        }
        if (inside == -1)
          inside = cl::PointInPolygon(cl::IntPoint(hole[0].x + (hole[1].x - hole[0].x) / 2, hole[0].y + (hole[1].y - hole[0].y) / 2),
                                      outer) != 0;
        if (inside == 1) {
          part.rings.push_back(h);
          part.twice_area += twice_area(hole);
          break;
        }
      }
    }
    piece.parts = std::move(parts);
  }
  return *piece.parts;
}

std::size_t Region::drop_small_parts_near_changes(double max_area, Region* dropped_parts) {
  if (!track_changes_) throw std::logic_error("drop_small_parts_near_changes without track_changes");
  if (dropped_parts) *dropped_parts = Region();
  const __int128 limit = static_cast<__int128>(std::floor(2.0 * max_area * kGridUnitsPerMetre * kGridUnitsPerMetre));
  auto meets_changed = [&](const GridBox& box) {
    for (const auto& b : changed_)
      if (b.overlaps(box)) return true;
    return false;
  };
  // A part touches another tile only at points on a cut line, where both boxes meet.
  auto on_a_cut = [&](const Piece& piece, const Part& part) {
    for (std::size_t r : part.rings)
      for (const auto& g : piece.rings[r])
        if (std::binary_search(cuts_x_.begin(), cuts_x_.end(), g.x) || std::binary_search(cuts_y_.begin(), cuts_y_.end(), g.y))
          return true;
    return false;
  };
  using Key = std::pair<std::size_t, std::size_t>;  // (piece, part)
  std::vector<Key> dropped;
  std::vector<Key> seen;
  auto was_seen = [&](const Key& k) { return std::find(seen.begin(), seen.end(), k) != seen.end(); };
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (!meets_changed(pieces_[i].box)) continue;
    const auto& parts = parts_of(pieces_[i]);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (parts[k].twice_area > limit || was_seen({i, k})) continue;
      // The group of small parts that may be one component with this one: closed under "touches
      // a cut and the boxes overlap". It is dropped when no large part meets it and its area is
      // at most max_area: then every component in it is a sliver. Otherwise it stays (a sliver
      // may be left for a later drop or for the only-slivers check, never a larger piece dropped).
      std::vector<Key> group{{i, k}};
      seen.push_back({i, k});
      __int128 total = parts[k].twice_area;
      bool keep = false;
      for (std::size_t g = 0; g < group.size() && !keep; ++g) {
        const Piece& piece = pieces_[group[g].first];
        const Part& part = parts_of(piece)[group[g].second];
        if (!on_a_cut(piece, part)) continue;
        for (std::size_t j = 0; j < pieces_.size() && !keep; ++j) {
          if (j == group[g].first || !pieces_[j].box.overlaps(part.box)) continue;
          const auto& others = parts_of(pieces_[j]);
          for (std::size_t q = 0; q < others.size(); ++q) {
            if (!others[q].box.overlaps(part.box)) continue;
            if (others[q].twice_area > limit) {
              keep = true;
              break;
            }
            if (std::find(group.begin(), group.end(), Key{j, q}) != group.end()) continue;
            group.push_back({j, q});
            seen.push_back({j, q});
            total += others[q].twice_area;
          }
        }
        if (total > limit) keep = true;
      }
      if (!keep) dropped.insert(dropped.end(), group.begin(), group.end());
    }
  }
  changed_.clear();
  if (dropped.empty()) return 0;
  // Dropping is erasing the parts' rings from their pieces: exact, with no Clipper operation, so
  // that a needle thinner than the grid cannot survive it as it can survive a subtraction.
  std::sort(dropped.begin(), dropped.end());
  std::vector<Piece> result;
  result.reserve(pieces_.size());
  std::size_t d = 0;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (d == dropped.size() || dropped[d].first != i) {
      result.push_back(std::move(pieces_[i]));
      continue;
    }
    std::vector<char> erase(pieces_[i].rings.size(), 0);
    const auto& parts = parts_of(pieces_[i]);
    for (; d < dropped.size() && dropped[d].first == i; ++d)
      for (std::size_t r : parts[dropped[d].second].rings) erase[r] = 1;
    std::vector<GridRing> rings, erased;
    for (std::size_t r = 0; r < pieces_[i].rings.size(); ++r)
      (erase[r] ? erased : rings).push_back(std::move(pieces_[i].rings[r]));
    if (!rings.empty()) result.push_back(make_piece(std::move(rings)));
    if (dropped_parts) dropped_parts->pieces_.push_back(make_piece(std::move(erased)));
  }
  if (dropped_parts) dropped_parts->cuts_x_ = cuts_x_, dropped_parts->cuts_y_ = cuts_y_;
  pieces_ = std::move(result);
  if (pieces_.empty()) cuts_x_.clear(), cuts_y_.clear();
  return dropped.size();
}

bool Region::components_at_most(double max_area) const {
  const double limit = 2.0 * max_area * kGridUnitsPerMetre * kGridUnitsPerMetre;  // as drop_slivers compares
  struct Item {
    GridBox box;
    __int128 twice_area = 0;
  };
  std::vector<Item> items;
  __int128 total = 0;
  for (const auto& piece : pieces_)
    for (const auto& ring : piece.rings) {
      Item item;
      for (const auto& v : ring) {
        item.box.xmin = std::min(item.box.xmin, v.x), item.box.xmax = std::max(item.box.xmax, v.x);
        item.box.ymin = std::min(item.box.ymin, v.y), item.box.ymax = std::max(item.box.ymax, v.y);
      }
      item.twice_area = twice_area(ring);
      total += item.twice_area;
      items.push_back(item);
    }
  if (static_cast<double>(total) <= limit) return true;  // every component is part of the total
  // Union-find over rings whose boxes meet (closed boxes: rings that touch at a point or along a
  // cut are grouped), by a sweep in x over the boxes sorted by their left side.
  std::vector<std::size_t> order(items.size()), parent(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) order[i] = parent[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return items[a].box.xmin != items[b].box.xmin ? items[a].box.xmin < items[b].box.xmin : a < b;
  });
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<std::size_t> active;
  for (const std::size_t i : order) {
    const GridBox& b = items[i].box;
    std::size_t kept = 0;
    for (const std::size_t j : active) {
      if (items[j].box.xmax < b.xmin) continue;  // ends left of every box still to come
      active[kept++] = j;
      if (items[j].box.overlaps(b)) parent[root(i)] = root(j);
    }
    active.resize(kept);
    active.push_back(i);
  }
  std::vector<__int128> group(items.size(), 0);
  for (std::size_t i = 0; i < items.size(); ++i) group[root(i)] += items[i].twice_area;
  for (const __int128 a : group)
    if (static_cast<double>(a) > limit) return false;
  return true;
}

Region& Region::drop_slivers(double min_area) {
  std::vector<GridRing> kept;
  const double limit = 2.0 * min_area * kGridUnitsPerMetre * kGridUnitsPerMetre;
  for (auto& component : grid_components(merged_rings())) {
    __int128 a = 0;
    for (const auto& r : component) a += twice_area(r);
    if (static_cast<double>(a) > limit)
      for (auto& r : component) kept.push_back(std::move(r));
  }
  set_untiled(std::move(kept));
  return *this;
}

Region Region::eroded(double radius, double arc_tolerance) const {
  if (radius <= 0 || empty()) return *this;
  cl::ClipperOffset offset;
  offset.ArcTolerance = arc_tolerance * kGridUnitsPerMetre;
  offset.AddPaths(to_paths(merged_rings()), cl::jtRound, cl::etClosedPolygon);
  cl::Paths solution;
  offset.Execute(solution, -radius * kGridUnitsPerMetre);
  Region out;
  out.set_untiled(execute(cl::ctUnion, solution, {}));
  return out;
}

int Region::locate(Point p) const {
  const GridPoint g = to_grid(p);
  const cl::IntPoint q(g.x, g.y);
  auto locate_in = [&](const std::vector<GridRing>& rings) {
    int winding = 0;
    for (const auto& r : rings) {
      const int in = cl::PointInPolygon(q, to_path(r));
      if (in < 0) return 0;  // on this ring
      if (in > 0) winding += twice_area(r) > 0 ? 1 : -1;
    }
    return winding != 0 ? 1 : -1;
  };
  // A point on a tile cut is on the boundary of two pieces: decide on their union.
  std::vector<GridRing> near;
  bool boundary = false;
  for (const auto& piece : pieces_) {
    if (g.x < piece.box.xmin || g.x > piece.box.xmax || g.y < piece.box.ymin || g.y > piece.box.ymax) continue;
    const int where = locate_in(piece.rings);
    if (where > 0) return 1;
    if (where == 0) {
      boundary = true;
      near.insert(near.end(), piece.rings.begin(), piece.rings.end());
    }
  }
  if (!boundary) return -1;
  if (cuts_x_.empty() && cuts_y_.empty()) return 0;
  return locate_in(execute(cl::ctUnion, to_paths(near), {}));
}

namespace {

// A point uniform by arc length over groups of edges (a region's pieces, a polyline set's lines),
// given each group's edge lengths in order: s = u · (total length), the first edge whose running
// length exceeds s (else the last), and the fraction t of the way along it. The running sum adds
// the lengths in order, so the point is bit for bit the one of measuring every edge anew.
struct LengthPick {
  std::size_t group = 0, edge = 0;
  double t = 0;
};

template <class LengthsOf>  // LengthsOf(i) -> const std::vector<double>&, the lengths of group i
LengthPick pick_by_length(std::size_t groups, const LengthsOf& lengths_of, Rng& rng) {
  double total = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < groups; ++i) {
    for (const double l : lengths_of(i)) total += l;
    count += lengths_of(i).size();
  }
  if (count == 0) throw std::logic_error("no border to sample");
  const double s = rng.uniform01() * total;
  double start = 0, running = 0;
  LengthPick pick;
  for (std::size_t i = 0; i < groups && !(running > s); ++i) {
    const auto& lengths = lengths_of(i);
    for (std::size_t e = 0; e < lengths.size(); ++e) {
      start = running;
      running += lengths[e];
      pick.group = i, pick.edge = e;
      if (running > s) break;
    }
  }
  const double length = running - start;
  pick.t = length > 0 ? std::clamp((s - start) / length, 0.0, 1.0) : 0.0;
  return pick;
}

}  // namespace

double Region::border_length() const {
  double length = 0;
  for (const auto& piece : pieces_)
    for (const auto& r : piece.rings)
      for (std::size_t i = 0; i < r.size(); ++i) {
        const auto& a = r[i];
        const auto& b = r[(i + 1) % r.size()];
        if (!on_cut(a, b)) length += distance(from_grid(a), from_grid(b));
      }
  return length;
}

const Region::BorderEdges& Region::border_of(const Piece& piece) const {
  if (!piece.border) {
    auto border = std::make_shared<BorderEdges>();
    for (const auto& r : piece.rings)
      for (std::size_t i = 0; i < r.size(); ++i) {
        const auto& ga = r[i];
        const auto& gb = r[(i + 1) % r.size()];
        if (on_cut(ga, gb)) continue;  // a tiling artefact, not border
        const Point a = from_grid(ga), b = from_grid(gb);
        border->edges.push_back({a, b});
        border->lengths.push_back(distance(a, b));
      }
    piece.border = std::move(border);
  }
  return *piece.border;
}

Point Region::random_border_point(Rng& rng) const {
  if (empty()) throw std::logic_error("random_border_point on an empty region");
  const auto pick = pick_by_length(
      pieces_.size(), [&](std::size_t i) -> const std::vector<double>& { return border_of(pieces_[i]).lengths; }, rng);
  const auto& edge = border_of(pieces_[pick.group]).edges[pick.edge];
  return edge.a + pick.t * (edge.b - edge.a);
}

std::vector<Point> Region::random_interior_points(Rng& rng, std::size_t count) const {
  if (empty()) throw std::logic_error("random_interior_points on an empty region");
  // Each piece is triangulated on its own: rings of neighbouring tiles share edges, which a
  // single nesting-parity triangulation would misread.
  std::vector<std::array<Point, 3>> triangles;
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& piece : pieces_) {
    std::vector<Ring> rings;
    for (const auto& r : piece.rings) rings.push_back(to_ring(r));
    const TriangleMesh mesh(rings);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const auto& v = mesh.triangle(static_cast<int>(t));
      triangles.push_back({mesh.vertex(v[0]), mesh.vertex(v[1]), mesh.vertex(v[2])});
      total += mesh.triangle_area(static_cast<int>(t));
      cumulative.push_back(total);
    }
  }
  if (triangles.empty()) throw std::logic_error("random_interior_points on a degenerate region");
  std::vector<Point> points;
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double s = rng.uniform01() * total;
    const std::size_t t = std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin(), cumulative.size() - 1);
    double u = rng.uniform01(), w = rng.uniform01();
    if (u + w > 1) u = 1 - u, w = 1 - w;  // reflect into the triangle: uniform by area
    const auto& [a, b, c] = triangles[t];
    points.push_back(a + u * (b - a) + w * (c - a));
  }
  return points;
}

std::vector<Ring> Region::rings() const {
  std::vector<Ring> out;
  for (const auto& r : merged_rings()) out.push_back(to_ring(r));
  return out;
}

PolylineSet PolylineSet::from_rings(const std::vector<Ring>& rings) {
  PolylineSet set;
  for (const Ring& ring : rings) {
    const cl::Path path = ring_to_path(ring);
    if (path.size() < 2) continue;
    Region::GridRing line = from_path(path);
    line.push_back(line.front());
    set.add_line(std::move(line));
  }
  return set;
}

PolylineSet PolylineSet::from_polylines(const std::vector<std::vector<Point>>& polylines) {
  PolylineSet set;
  for (const auto& polyline : polylines) {
    cl::Path path;  // not ring_to_path: an open line may end where it began
    for (Point p : polyline) {
      const auto g = Region::to_grid(p);
      if (path.empty() || path.back().X != g.x || path.back().Y != g.y) path.emplace_back(g.x, g.y);
    }
    if (path.size() >= 2) set.add_line(from_path(path));
  }
  return set;
}

PolylineSet& PolylineSet::subtract(const Region& region) {
  if (lines_.empty() || region.empty()) return *this;
  // Only the lines whose box meets the region's go through Clipper: one guard's region touches a
  // few of the hundreds of δB loops on a large map, and clipping all of them per guard made BP's
  // Part I quadratic (rus06: 14 ms per guard).
  Region::GridBox box;
  for (const auto& piece : region.pieces_) {
    box.xmin = std::min(box.xmin, piece.box.xmin), box.xmax = std::max(box.xmax, piece.box.xmax);
    box.ymin = std::min(box.ymin, piece.box.ymin), box.ymax = std::max(box.ymax, piece.box.ymax);
  }
  std::vector<Region::GridRing> kept;
  std::vector<std::vector<double>> kept_lengths;
  cl::Clipper clipper;
  bool any = false;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    auto& line = lines_[i];
    Region::GridBox lb;
    for (const auto& g : line) {
      lb.xmin = std::min(lb.xmin, g.x), lb.xmax = std::max(lb.xmax, g.x);
      lb.ymin = std::min(lb.ymin, g.y), lb.ymax = std::max(lb.ymax, g.y);
    }
    if (lb.overlaps(box)) {
      clipper.AddPath(to_path(line), cl::ptSubject, false);
      any = true;
    } else {
      kept.push_back(std::move(line));
      kept_lengths.push_back(std::move(lengths_[i]));
    }
  }
  lines_ = std::move(kept);
  lengths_ = std::move(kept_lengths);
  if (!any) return *this;
  for (const auto& ring : region.merged_rings()) clipper.AddPath(to_path(ring), cl::ptClip, true);
  cl::PolyTree tree;
  if (!clipper.Execute(cl::ctDifference, tree, cl::pftNonZero, cl::pftNonZero))
    throw std::runtime_error("polyline clipping failed");
  cl::Paths open;
  cl::OpenPathsFromPolyTree(tree, open);
  for (const auto& path : open)
    if (path.size() >= 2) add_line(from_path(path));
  return *this;
}

void PolylineSet::add_line(Region::GridRing line) {
  std::vector<double> lengths;
  lengths.reserve(line.size());
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    lengths.push_back(distance(Region::from_grid(line[i]), Region::from_grid(line[i + 1])));
  lines_.push_back(std::move(line));
  lengths_.push_back(std::move(lengths));
}

PolylineSet& PolylineSet::drop_shorter_than(double min_length) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    double length = 0;
    for (const double l : lengths_[i]) length += l;
    if (length < min_length) continue;
    if (out != i) lines_[out] = std::move(lines_[i]), lengths_[out] = std::move(lengths_[i]);
    ++out;
  }
  lines_.resize(out);
  lengths_.resize(out);
  return *this;
}

double PolylineSet::length() const {
  double length = 0;
  for (const auto& lengths : lengths_)
    for (const double l : lengths) length += l;
  return length;
}

Point PolylineSet::random_point(Rng& rng) const {
  if (lines_.empty()) throw std::logic_error("random_point on an empty polyline set");
  const auto pick = pick_by_length(
      lines_.size(), [&](std::size_t i) -> const std::vector<double>& { return lengths_[i]; }, rng);
  const Point a = Region::from_grid(lines_[pick.group][pick.edge]), b = Region::from_grid(lines_[pick.group][pick.edge + 1]);
  return a + pick.t * (b - a);
}

std::vector<std::vector<Point>> PolylineSet::polylines() const {
  std::vector<std::vector<Point>> out;
  for (const auto& line : lines_) out.push_back(to_ring(line));
  return out;
}

}  // namespace vigil::geometry
