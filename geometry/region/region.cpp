#include "geometry/region/region.hpp"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/triangulation/triangle_mesh.hpp"

namespace vigil::geometry {

namespace cl = ClipperLib;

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

void collect_components(const cl::PolyNode& node, std::vector<std::vector<Region::GridRing>>& out) {
  // `node` is an outer ring: its children are its holes, their children nested outer rings.
  std::vector<Region::GridRing> component{from_path(node.Contour)};
  for (const cl::PolyNode* hole : node.Childs) {
    component.push_back(from_path(hole->Contour));
    for (const cl::PolyNode* inner : hole->Childs) collect_components(*inner, out);
  }
  out.push_back(std::move(component));
}

std::vector<std::vector<Region::GridRing>> grid_components(const std::vector<Region::GridRing>& rings) {
  cl::Clipper clipper;
  clipper.AddPaths(to_paths(rings), cl::ptSubject, true);
  cl::PolyTree tree;
  clipper.StrictlySimple(true);
  clipper.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
  std::vector<std::vector<Region::GridRing>> out;
  for (const cl::PolyNode* outer : tree.Childs) collect_components(*outer, out);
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

Region Region::union_of(const std::vector<Ring>& rings) {
  cl::Paths paths;
  for (const Ring& r : rings) {
    auto path = ring_to_path(r);
    if (path.size() < 3) continue;
    if (!cl::Orientation(path)) std::reverse(path.begin(), path.end());
    paths.push_back(std::move(path));
  }
  Region region;
  region.rings_ = execute(cl::ctUnion, paths, {});
  return region;
}

Region Region::from_ring(const Ring& ring) { return union_of({ring}); }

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
  region.rings_ = execute(cl::ctUnion, paths, {});
  return region;
}

Region& Region::subtract(const Region& other) {
  if (!empty() && !other.empty() && bbox().overlaps(other.bbox()))
    rings_ = execute(cl::ctDifference, to_paths(rings_), to_paths(other.rings_));
  return *this;
}

Region& Region::intersect(const Region& other) {
  if (empty() || other.empty() || !bbox().overlaps(other.bbox()))
    rings_.clear();
  else
    rings_ = execute(cl::ctIntersection, to_paths(rings_), to_paths(other.rings_));
  return *this;
}

Region& Region::unite(const Region& other) {
  if (other.empty()) return *this;
  if (empty()) return *this = other;
  rings_ = execute(cl::ctUnion, to_paths(rings_), to_paths(other.rings_));
  return *this;
}

double Region::area() const {
  __int128 sum = 0;
  for (const auto& r : rings_) sum += twice_area(r);
  return static_cast<double>(sum) / (2.0 * kGridUnitsPerMetre * kGridUnitsPerMetre);
}

BBox Region::bbox() const {
  BBox box;
  for (const auto& r : rings_)
    for (const auto& g : r) box.add(from_grid(g));
  return box;
}

std::size_t Region::vertex_count() const {
  std::size_t n = 0;
  for (const auto& r : rings_) n += r.size();
  return n;
}

std::vector<PolygonWithHoles> Region::components() const {
  std::vector<PolygonWithHoles> out;
  for (const auto& component : grid_components(rings_)) {
    PolygonWithHoles polygon;
    polygon.outer = to_ring(component[0]);
    for (std::size_t i = 1; i < component.size(); ++i) polygon.holes.push_back(to_ring(component[i]));
    out.push_back(std::move(polygon));
  }
  return out;
}

std::vector<Region> Region::component_regions() const {
  std::vector<Region> out;
  for (auto& component : grid_components(rings_)) {
    Region r;
    r.rings_ = std::move(component);
    out.push_back(std::move(r));
  }
  return out;
}

Region& Region::drop_slivers(double min_area) {
  std::vector<GridRing> kept;
  const double limit = 2.0 * min_area * kGridUnitsPerMetre * kGridUnitsPerMetre;
  for (auto& component : grid_components(rings_)) {
    __int128 a = 0;
    for (const auto& r : component) a += twice_area(r);
    if (static_cast<double>(a) > limit)
      for (auto& r : component) kept.push_back(std::move(r));
  }
  rings_ = std::move(kept);
  return *this;
}

Region Region::eroded(double radius, double arc_tolerance) const {
  if (radius <= 0 || empty()) return *this;
  cl::ClipperOffset offset;
  offset.ArcTolerance = arc_tolerance * kGridUnitsPerMetre;
  offset.AddPaths(to_paths(rings_), cl::jtRound, cl::etClosedPolygon);
  cl::Paths solution;
  offset.Execute(solution, -radius * kGridUnitsPerMetre);
  Region out;
  out.rings_ = execute(cl::ctUnion, solution, {});
  return out;
}

int Region::locate(Point p) const {
  const GridPoint g = to_grid(p);
  const cl::IntPoint q(g.x, g.y);
  int winding = 0;
  for (const auto& r : rings_) {
    const int in = cl::PointInPolygon(q, to_path(r));
    if (in < 0) return 0;  // on this ring
    if (in > 0) winding += twice_area(r) > 0 ? 1 : -1;
  }
  return winding != 0 ? 1 : -1;
}

double Region::border_length() const {
  double length = 0;
  for (const auto& r : rings_) length += perimeter(to_ring(r));
  return length;
}

Point Region::random_border_point(Rng& rng) const {
  if (rings_.empty()) throw std::logic_error("random_border_point on an empty region");
  std::vector<std::pair<Point, Point>> edges;
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& r : rings_)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point a = from_grid(r[i]), b = from_grid(r[(i + 1) % r.size()]);
      total += distance(a, b);
      edges.emplace_back(a, b);
      cumulative.push_back(total);
    }
  const double s = rng.uniform01() * total;
  const std::size_t e = std::min<std::size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin(), edges.size() - 1);
  const double start = e == 0 ? 0.0 : cumulative[e - 1];
  const double length = cumulative[e] - start;
  const double t = length > 0 ? std::clamp((s - start) / length, 0.0, 1.0) : 0.0;
  return edges[e].first + t * (edges[e].second - edges[e].first);
}

std::vector<Point> Region::random_interior_points(Rng& rng, std::size_t count) const {
  if (rings_.empty()) throw std::logic_error("random_interior_points on an empty region");
  std::vector<Ring> rings;
  for (const auto& r : rings_) rings.push_back(to_ring(r));
  const TriangleMesh mesh(rings);
  if (mesh.triangle_count() == 0) throw std::logic_error("random_interior_points on a degenerate region");
  std::vector<double> cumulative;
  double total = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    total += mesh.triangle_area(static_cast<int>(t));
    cumulative.push_back(total);
  }
  std::vector<Point> points;
  points.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double s = rng.uniform01() * total;
    const int t = static_cast<int>(std::min<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin(), cumulative.size() - 1));
    const auto& v = mesh.triangle(t);
    double u = rng.uniform01(), w = rng.uniform01();
    if (u + w > 1) u = 1 - u, w = 1 - w;  // reflect into the triangle: uniform by area
    const Point a = mesh.vertex(v[0]);
    points.push_back(a + u * (mesh.vertex(v[1]) - a) + w * (mesh.vertex(v[2]) - a));
  }
  return points;
}

std::vector<Ring> Region::rings() const {
  std::vector<Ring> out;
  out.reserve(rings_.size());
  for (const auto& r : rings_) out.push_back(to_ring(r));
  return out;
}

}  // namespace vigil::geometry
