#include "geometry/triangulation/triangle_mesh.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <deque>
#include <stdexcept>

namespace vigil::geometry {

namespace {

struct FaceInfo {
  int nesting = -1;
  int index = -1;  // index into triangles_ when in the domain
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

struct TriangleMesh::Impl {
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> vertex_handles;
  std::vector<Cdt::Face_handle> face_handles;
  // Point-location hints on a coarse grid: one vertex per cell, so each walk is short.
  BBox box;
  int cells_x = 1, cells_y = 1;
  double cell = 1.0;
  std::vector<Cdt::Face_handle> hints;

  Cdt::Face_handle hint(Point p) const {
    const int cx = std::clamp(static_cast<int>((p.x - box.xmin) / cell), 0, cells_x - 1);
    const int cy = std::clamp(static_cast<int>((p.y - box.ymin) / cell), 0, cells_y - 1);
    return hints[static_cast<std::size_t>(cy) * cells_x + cx];
  }
};

TriangleMesh::TriangleMesh(const std::vector<Ring>& rings) : impl_(std::make_unique<Impl>()) {
  Cdt& cdt = impl_->cdt;
  for (const Ring& ring : rings) {
    if (ring.size() < 3) continue;
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(ring.size());
    for (Point p : ring) {
      handles.push_back(cdt.insert(to_cgal(p)));
      impl_->box.add(p);
    }
    for (std::size_t i = 0; i < handles.size(); ++i) {
      const auto a = handles[i], b = handles[(i + 1) % handles.size()];
      if (a != b) cdt.insert_constraint(a, b);
    }
  }
  // Nesting depth by breadth-first search from the infinite face, crossing a constraint adds one
  // (the standard CGAL domain-marking scheme).
  for (auto f : cdt.all_face_handles()) f->info().nesting = -1;
  std::deque<std::pair<Cdt::Face_handle, int>> seeds{{cdt.infinite_face(), 0}};
  while (!seeds.empty()) {
    auto [start, level] = seeds.front();
    seeds.pop_front();
    if (start->info().nesting != -1) continue;
    std::deque<Cdt::Face_handle> queue{start};
    start->info().nesting = level;
    while (!queue.empty()) {
      auto f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        auto n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained({f, i})) {
          seeds.emplace_back(n, level + 1);
        } else {
          n->info().nesting = level;
          queue.push_back(n);
        }
      }
    }
  }
  int vid = 0;
  for (auto v : cdt.finite_vertex_handles()) {
    v->info() = vid++;
    vertices_.push_back(from_cgal(v->point()));
    impl_->vertex_handles.push_back(v);
  }
  for (auto f : cdt.finite_face_handles()) {
    if (f->info().nesting % 2 == 1) {
      f->info().index = static_cast<int>(triangles_.size());
      triangles_.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
      impl_->face_handles.push_back(f);
    } else {
      f->info().index = -1;
    }
  }
  cdt.infinite_face()->info().index = -1;
  neighbors_.resize(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    auto f = impl_->face_handles[t];
    for (int i = 0; i < 3; ++i) {
      // Edge (v[i], v[i+1]) is opposite CGAL's vertex i+2.
      const int opposite = (i + 2) % 3;
      auto n = f->neighbor(opposite);
      const bool wall = cdt.is_constrained({f, opposite}) || cdt.is_infinite(n) || n->info().index < 0;
      neighbors_[t][i] = wall ? -1 : n->info().index;
    }
  }
  // Hint grid of about one cell per four vertices.
  if (!vertices_.empty()) {
    const BBox& b = impl_->box;
    const double span = std::max({b.width(), b.height(), 1e-9});
    const int target = std::max(1, static_cast<int>(std::sqrt(vertices_.size() / 4.0)));
    impl_->cell = span / target;
    impl_->cells_x = std::max(1, static_cast<int>(std::ceil(b.width() / impl_->cell)));
    impl_->cells_y = std::max(1, static_cast<int>(std::ceil(b.height() / impl_->cell)));
    impl_->hints.resize(static_cast<std::size_t>(impl_->cells_x) * impl_->cells_y);
    Cdt::Face_handle previous = cdt.finite_faces_begin();
    for (int cy = 0; cy < impl_->cells_y; ++cy)
      for (int cx = 0; cx < impl_->cells_x; ++cx) {
        // Walking from the previous cell's face keeps each of these walks short.
        const CgalPoint centre(b.xmin + (cx + 0.5) * impl_->cell, b.ymin + (cy + 0.5) * impl_->cell);
        previous = cdt.locate(centre, previous);
        impl_->hints[static_cast<std::size_t>(cy) * impl_->cells_x + cx] = previous;
      }
  }
}

TriangleMesh::~TriangleMesh() = default;
TriangleMesh::TriangleMesh(TriangleMesh&&) noexcept = default;
TriangleMesh& TriangleMesh::operator=(TriangleMesh&&) noexcept = default;

double TriangleMesh::triangle_area(int t) const {
  const auto& v = triangles_[t];
  return 0.5 * cross(vertices_[v[1]] - vertices_[v[0]], vertices_[v[2]] - vertices_[v[0]]);
}

TriangleMesh::Location TriangleMesh::locate(Point p) const {
  Location location;
  if (triangles_.empty()) return location;
  Cdt::Locate_type lt;
  int li = -1;
  const Cdt& cdt = impl_->cdt;
  auto f = cdt.locate(to_cgal(p), lt, li, impl_->hint(p));
  auto domain_index = [&](Cdt::Face_handle h) { return cdt.is_infinite(h) ? -1 : h->info().index; };
  switch (lt) {
    case Cdt::FACE:
      if (domain_index(f) >= 0) location = {Location::Kind::face, domain_index(f), -1};
      break;
    case Cdt::EDGE: {
      // CGAL's edge li is opposite vertex li; ours is (v[i], v[i+1]) with i = li + 1.
      for (auto [h, opp] : {std::pair{f, li}, std::pair{f->neighbor(li), cdt.mirror_index(f, li)}}) {
        if (domain_index(h) >= 0) {
          location = {Location::Kind::edge, domain_index(h), (opp + 1) % 3};
          break;
        }
      }
      break;
    }
    case Cdt::VERTEX: {
      auto v = f->vertex(li);
      auto c = cdt.incident_faces(v), done = c;
      do {
        if (domain_index(c) >= 0) {
          location = {Location::Kind::vertex, domain_index(c), c->index(v)};
          break;
        }
      } while (++c != done);
      break;
    }
    default:
      break;
  }
  return location;
}

std::vector<std::vector<int>> TriangleMesh::fans_around_vertex(int v) const {
  const Cdt& cdt = impl_->cdt;
  auto vh = impl_->vertex_handles[v];
  std::vector<Cdt::Face_handle> ring;
  auto c = cdt.incident_faces(vh), done = c;
  do ring.push_back(c); while (++c != done);  // CCW around v
  auto index = [&](Cdt::Face_handle h) { return cdt.is_infinite(h) ? -1 : h->info().index; };
  // A fan boundary is a face whose clockwise predecessor is outside the domain or separated by a wall.
  const std::size_t n = ring.size();
  auto separated = [&](std::size_t prev, std::size_t cur) {
    if (index(ring[prev]) < 0 || index(ring[cur]) < 0) return true;
    // cur spans the sector from its ccw vertex a to its cw vertex b around v, so it shares the
    // edge (v, a), which is opposite b, with its clockwise predecessor.
    const int i = ring[cur]->index(vh);
    return cdt.is_constrained({ring[cur], Cdt::cw(i)});
  };
  std::size_t start = n;
  for (std::size_t i = 0; i < n; ++i)
    if (index(ring[i]) >= 0 && separated((i + n - 1) % n, i)) {
      start = i;
      break;
    }
  std::vector<std::vector<int>> fans;
  if (start == n) {  // v is surrounded by domain triangles: one closed fan
    std::vector<int> all;
    for (auto h : ring)
      if (index(h) >= 0) all.push_back(index(h));
    if (!all.empty()) fans.push_back(all);
    return fans;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    if (index(ring[i]) < 0) continue;
    if (fans.empty() || separated((i + n - 1) % n, i)) fans.emplace_back();
    fans.back().push_back(index(ring[i]));
  }
  return fans;
}

}  // namespace vigil::geometry
