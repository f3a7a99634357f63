// An independent coverage oracle for tests: does a guard set see every point of a polygonal
// workspace W (closed set) with range model D(g, d) = the regular k-gon inscribed in the circle
// of radius d, one vertex at angle 0 (ALGORITHMS.md §1)? Shares no code with vigil's geometry/,
// distance/ or planners/: its own rings, point location, segment-in-W test and map reader.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vigil::oracle {

// ---------------------------------------------------------------------------------------------
// Numbers. Every decision below is an exact predicate on input doubles: coordinate comparisons
// and the orientation sign, which is CGAL's filtered exact Epick predicate (used here as a
// predicate library only; no vigil code). The only constructed numbers are (1) the k-gon's
// vertices g + d (cos 2πj/k, sin 2πj/k), which ARE the range model's definition, and (2) the
// random sample points. The segment test constructs nothing: each contact of the segment with a
// ring (a vertex on it, a proper crossing, an endpoint on an edge) is classified by orientation
// signs of input points only (see contact_enters_side).
// ---------------------------------------------------------------------------------------------

struct P {
  double x = 0, y = 0;
  friend bool operator==(const P&, const P&) = default;
  friend bool operator<(const P& a, const P& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; }
};

inline int orient(P a, P b, P c) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  return static_cast<int>(CGAL::orientation(K::Point_2(a.x, a.y), K::Point_2(b.x, b.y), K::Point_2(c.x, c.y)));
}

// c on the closed segment [a, b], given orient(a, b, c) == 0 (exact: coordinate comparisons).
inline bool between(P a, P b, P c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y && c.y <= std::max(a.y, b.y);
}

// One connected part of W: an outer ring and hole rings, any orientation, no repeated first
// vertex, no spikes (a vertex whose two edges overlap); a ring may touch itself at a vertex. Holes may overlap each other or touch the outer ring: W = closed(outer) minus the open
// interiors of the holes, which is the set the raw map file describes.
struct Part {
  std::vector<P> outer;
  std::vector<std::vector<P>> holes;
};

struct Range {
  double d = std::numeric_limits<double>::infinity();
  int k = 24;
  bool unlimited() const { return std::isinf(d); }
};

// p in the closed k-gon around g (ALGORITHMS.md §1: "an inscribed regular 24-gon with one vertex
// at angle 0, the same rotation for every guard").
inline bool in_range(P g, P p, Range r) {
  if (r.unlimited()) return true;
  const long double dx = static_cast<long double>(p.x) - g.x, dy = static_cast<long double>(p.y) - g.y;
  const long double r2 = dx * dx + dy * dy, d = r.d;
  if (r2 > d * d * (1 + 1e-12L)) return false;  // outside the circle, hence outside the k-gon
  const long double inner = d * std::cos(M_PI / r.k);
  if (r2 < inner * inner * (1 - 1e-12L)) return true;  // inside the incircle
  // Between the two circles: exact orientation against the k-gon's edges (vertices as defined).
  for (int j = 0; j < r.k; ++j) {
    const double a0 = 2.0 * M_PI * j / r.k, a1 = 2.0 * M_PI * (j + 1) / r.k;
    const P v0{g.x + r.d * std::cos(a0), g.y + r.d * std::sin(a0)};
    const P v1{g.x + r.d * std::cos(a1), g.y + r.d * std::sin(a1)};
    if (orient(v0, v1, p) < 0) return false;
  }
  return true;
}

// A tiny reader of the TřiVis map format (../shared/maps/README.md): tokens; [SCALE] s, then
// [BORDER] and [OBSTACLE] sections of "x y" pairs, each coordinate multiplied by s as read.
inline Part read_trivis_map(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open");
  Part part;
  std::vector<P>* ring = nullptr;
  double scale = 1, pending = 0;
  bool have_pending = false, expect_scale = false;
  std::string token;
  while (in >> token) {
    if (token == "[SCALE]") {
      expect_scale = true;
    } else if (token == "[BORDER]") {
      ring = &part.outer;
    } else if (token == "[OBSTACLE]") {
      part.holes.emplace_back();
      ring = &part.holes.back();
    } else {
      const double value = std::stod(token);
      if (expect_scale) {
        scale = value, expect_scale = false;
      } else if (ring == nullptr) {
        throw std::runtime_error(file + ": coordinate before [BORDER]");
      } else if (have_pending) {
        ring->push_back({pending * scale, value * scale}), have_pending = false;
      } else {
        pending = value, have_pending = true;
      }
    }
  }
  std::erase_if(part.holes, [](const auto& h) { return h.empty(); });
  return part;
}

inline double signed_area(const std::vector<P>& ring) {
  long double a = 0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const P p = ring[i], q = ring[(i + 1) % n];
    a += static_cast<long double>(p.x) * q.y - static_cast<long double>(q.x) * p.y;
  }
  return static_cast<double>(a / 2);
}

struct Report {
  std::size_t samples = 0;
  std::vector<P> unseen;          // sample points no guard sees
  std::vector<P> guards_outside;  // guards not in closed W
};

class CoverageOracle {
 public:
  explicit CoverageOracle(std::vector<Part> parts) {
    for (Part& part : parts) {
      PartRings pr;
      pr.rings.push_back(make_ring(std::move(part.outer)));
      for (auto& h : part.holes) pr.rings.push_back(make_ring(std::move(h)));
      parts_.push_back(std::move(pr));
    }
    build_grid();
  }

  // Area of W as the rings describe it (outer minus holes; exact only for disjoint holes).
  double area() const {
    double a = 0;
    for (const auto& part : parts_) {
      a += std::abs(signed_area(part.rings[0].v));
      for (std::size_t h = 1; h < part.rings.size(); ++h) a -= std::abs(signed_area(part.rings[h].v));
    }
    return a;
  }
  double xmin() const { return x0_; }
  double ymin() const { return y0_; }
  double xmax() const { return x1_; }
  double ymax() const { return y1_; }

  // Parts whose closed set contains p.
  std::vector<int> parts_containing(P p) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (in_part(parts_[i], p)) out.push_back(static_cast<int>(i));
    return out;
  }
  bool in_w(P p) const { return !parts_containing(p).empty(); }

  // The closed segment [a, b] lies in closed W: inside one part's closed outer ring, meeting no
  // hole's open interior. Grazing a vertex or running along a wall is inside. A segment that
  // would pass from one part into another through a point where they touch counts as outside
  // (stricter than W's union: such a case would show up as an unseen point, to be looked at).
  bool segment_in_w(P a, P b) const {
    for (int part : parts_containing(a))
      if (in_part(parts_[part], b) && segment_in_part(part, a, b)) return true;
    return false;
  }

  bool sees(P g, P p, Range r) const { return in_range(g, p, r) && segment_in_w(g, p); }

  // n points uniform in W: rejection sampling in the bounding box, own generator (splitmix64,
  // 53-bit mantissas) so that the points depend on the seed only.
  std::vector<P> sample(std::size_t n, std::uint64_t seed) const {
    std::vector<P> out;
    std::uint64_t state = seed;
    auto next = [&state] {
      std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    for (std::size_t tries = 0; out.size() < n; ++tries) {
      if (tries > 1000 * (n + 100)) throw std::runtime_error("oracle: W is (nearly) empty, rejection sampling failed");
      const P p{x0_ + (x1_ - x0_) * next(), y0_ + (y1_ - y0_) * next()};
      if (in_w(p)) out.push_back(p);
    }
    return out;
  }

  // Samples n points of W and reports every one no guard sees (and every guard outside W).
  Report check(const std::vector<P>& guards, Range r, std::size_t n, std::uint64_t seed) const {
    Report report;
    std::vector<std::vector<int>> guard_parts;
    for (const P& g : guards) {
      guard_parts.push_back(parts_containing(g));
      if (guard_parts.back().empty()) report.guards_outside.push_back(g);
    }
    const auto points = sample(n, seed);
    report.samples = points.size();
    // Guards bucketed by a grid of cell d (or one bucket for d = inf); candidates nearest first.
    const double cell = r.unlimited() ? std::max(x1_ - x0_, y1_ - y0_) + 1 : r.d;
    std::map<std::pair<long long, long long>, std::vector<std::size_t>> buckets;
    auto key = [&](P p) {
      return std::make_pair(static_cast<long long>(std::floor((p.x - x0_) / cell)),
                            static_cast<long long>(std::floor((p.y - y0_) / cell)));
    };
    for (std::size_t i = 0; i < guards.size(); ++i) buckets[key(guards[i])].push_back(i);
    std::vector<std::pair<double, std::size_t>> candidates;
    for (const P& p : points) {
      candidates.clear();
      const auto [cx, cy] = key(p);
      for (long long i = cx - 1; i <= cx + 1; ++i)
        for (long long j = cy - 1; j <= cy + 1; ++j) {
          const auto it = buckets.find({i, j});
          if (it == buckets.end()) continue;
          for (std::size_t gi : it->second)
            if (in_range(guards[gi], p, r)) candidates.push_back({std::hypot(guards[gi].x - p.x, guards[gi].y - p.y), gi});
        }
      std::sort(candidates.begin(), candidates.end());
      const auto point_parts = parts_containing(p);
      const bool seen = std::any_of(candidates.begin(), candidates.end(), [&](const auto& c) {
        for (int part : guard_parts[c.second])
          if (std::find(point_parts.begin(), point_parts.end(), part) != point_parts.end() &&
              segment_in_part(part, guards[c.second], p))
            return true;
        return false;
      });
      if (!seen) report.unseen.push_back(p);
    }
    return report;
  }

 private:
  struct Ring {
    std::vector<P> v;  // counter-clockwise: the ring's bounded interior is on the left of every edge
    std::vector<std::vector<int>> same;  // for a vertex the ring visits more than once, all its visits
    double xmin, ymin, xmax, ymax;
  };
  struct PartRings {
    std::vector<Ring> rings;  // [0] outer, then holes
  };
  struct EdgeRef {
    int part, ring, index;  // edge (v[index], v[index + 1]) of parts_[part].rings[ring]
  };

  static Ring make_ring(std::vector<P> v) {
    if (v.size() < 3) throw std::runtime_error("oracle: a ring needs at least 3 vertices");
    if (signed_area(v) < 0) std::reverse(v.begin(), v.end());
    Ring r{std::move(v), {}, INFINITY, INFINITY, -INFINITY, -INFINITY};
    std::map<P, std::vector<int>> at;
    for (int i = 0; i < static_cast<int>(r.v.size()); ++i) {
      at[r.v[i]].push_back(i);
      r.xmin = std::min(r.xmin, r.v[i].x), r.ymin = std::min(r.ymin, r.v[i].y);
      r.xmax = std::max(r.xmax, r.v[i].x), r.ymax = std::max(r.ymax, r.v[i].y);
    }
    r.same.resize(r.v.size());
    for (const auto& [point, visits] : at)
      if (visits.size() > 1)
        for (int i : visits) r.same[i] = visits;
    return r;
  }

  // +1 strictly inside the ring, 0 on it, -1 strictly outside (winding number, exact).
  static int locate(const Ring& r, P p) {
    if (p.x < r.xmin || p.x > r.xmax || p.y < r.ymin || p.y > r.ymax) return -1;
    int winding = 0;
    const std::size_t n = r.v.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P a = r.v[i], b = r.v[(i + 1) % n];
      const int o = orient(a, b, p);
      if (o == 0 && between(a, b, p)) return 0;
      if (a.y <= p.y) {
        if (b.y > p.y && o > 0) ++winding;
      } else if (b.y <= p.y && o < 0) {
        --winding;
      }
    }
    return winding != 0 ? 1 : -1;
  }

  static bool in_part(const PartRings& part, P p) {
    if (locate(part.rings[0], p) < 0) return false;
    for (std::size_t h = 1; h < part.rings.size(); ++h)
      if (locate(part.rings[h], p) > 0) return false;
    return true;
  }

  // Direction from ring vertex i towards t (t != v[i]) points into the OPEN interior wedge of that
  // visit (closed = false) or into the closed wedge (closed = true). The interior is on the left of
  // prev -> v and of v -> next; at a convex vertex the wedge is the intersection of the two left
  // half-planes, at a reflex vertex their union, at a straight vertex the left half-plane.
  static bool into_wedge(const Ring& r, int i, P t, bool closed) {
    const std::size_t n = r.v.size();
    const P prev = r.v[(i + n - 1) % n], v = r.v[i], next = r.v[(i + 1) % n];
    const int turn = orient(prev, v, next);
    const int l1 = orient(prev, v, t), l2 = orient(v, next, t);
    const int need = closed ? 0 : 1;
    if (turn > 0) return l1 >= need && l2 >= need;
    if (turn < 0) return l1 >= need || l2 >= need;
    return l1 >= need && l2 >= need;  // straight: l1 == l2 unless t lies on the line
  }

  // Does the closed segment [a, b] meet the open interior (holes) or the open exterior (the outer
  // ring) of a ring near edge e? Both endpoints are known not to lie in that open side. The
  // segment minus its contacts with the ring is a set of open pieces, each wholly on one side;
  // every piece ends at an endpoint (not in the side) or at a contact, so the segment meets the
  // side iff, at some contact, a direction along the segment points into it locally. Contacts
  // are found per edge: a proper crossing, an endpoint in the edge's open interior, or the edge's
  // first vertex on the segment (each vertex is the first vertex of exactly one edge).
  bool contact_enters_side(const EdgeRef& e, P a, P b) const {
    const Ring& r = parts_[e.part].rings[e.ring];
    const bool interior = e.ring > 0;  // holes: their interior is outside W; outer: its exterior
    const std::size_t n = r.v.size();
    const P u = r.v[e.index], w = r.v[(e.index + 1) % n];
    const int o1 = orient(a, b, u), o2 = orient(a, b, w);
    const int o3 = orient(u, w, a), o4 = orient(u, w, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing of the edge's interior: both sides met
    // An endpoint of [a, b] in the edge's open interior, the other end off the edge's line.
    if (o1 * o2 < 0 && o3 == 0 && o4 != 0 && (o4 > 0) == interior) return true;
    if (o1 * o2 < 0 && o4 == 0 && o3 != 0 && (o3 > 0) == interior) return true;
    // Vertex u on the closed segment: the directions towards a and towards b from u. Where the
    // ring touches itself at u, each visit pairs an edge of one loop with an edge of the other,
    // so each visit's wedge spans more than the interior and the interior is their intersection.
    if (o1 == 0 && between(a, b, u)) {
      auto in_interior = [&](P t, bool closed) {
        if (r.same[e.index].empty()) return into_wedge(r, e.index, t, closed);
        for (int visit : r.same[e.index])
          if (!into_wedge(r, visit, t, closed)) return false;
        return true;
      };
      for (const P t : {a, b}) {
        if (t == u) continue;
        if (interior ? in_interior(t, false) : !in_interior(t, true)) return true;
      }
    }
    return false;
  }

  // [a, b] in closed part `part`, given both endpoints are in it (one walk over the edge grid).
  bool segment_in_part(int part, P a, P b) const {
    if (a == b) return true;
    bool inside = true;
    for_each_edge_near(a, b, [&](const EdgeRef& e) {
      if (inside && e.part == part && contact_enters_side(e, a, b)) inside = false;
    });
    return inside;
  }

  // Bucket grid over all edges: each edge is listed in every cell its bounding box meets.
  void build_grid() {
    x0_ = y0_ = INFINITY, x1_ = y1_ = -INFINITY;
    std::size_t edges = 0;
    for (const auto& part : parts_)
      for (const auto& r : part.rings) {
        x0_ = std::min(x0_, r.xmin), y0_ = std::min(y0_, r.ymin), x1_ = std::max(x1_, r.xmax), y1_ = std::max(y1_, r.ymax);
        edges += r.v.size();
      }
    const double w = std::max(x1_ - x0_, 1e-9), h = std::max(y1_ - y0_, 1e-9);
    const double side = std::sqrt(w * h / std::max<std::size_t>(edges, 1));
    nx_ = std::max(1, static_cast<int>(std::ceil(w / side))), ny_ = std::max(1, static_cast<int>(std::ceil(h / side)));
    nx_ = std::min(nx_, 4096), ny_ = std::min(ny_, 4096);
    cw_ = w / nx_, ch_ = h / ny_;
    cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
    for (int pi = 0; pi < static_cast<int>(parts_.size()); ++pi)
      for (int ri = 0; ri < static_cast<int>(parts_[pi].rings.size()); ++ri) {
        const auto& v = parts_[pi].rings[ri].v;
        for (int i = 0; i < static_cast<int>(v.size()); ++i) {
          const P a = v[i], b = v[(i + 1) % v.size()];
          const int cx0 = cx(std::min(a.x, b.x)), cx1 = cx(std::max(a.x, b.x));
          const int cy0 = cy(std::min(a.y, b.y)), cy1 = cy(std::max(a.y, b.y));
          for (int x = cx0; x <= cx1; ++x)
            for (int y = cy0; y <= cy1; ++y) cells_[static_cast<std::size_t>(y) * nx_ + x].push_back({pi, ri, i});
        }
      }
    stamp_.clear();
    for (const auto& part : parts_) {
      stamp_.emplace_back();
      for (const auto& r : part.rings) stamp_.back().emplace_back(r.v.size(), 0);
    }
  }
  // Cell indices, widened by one cell on each side by the callers' margins.
  int cx(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / cw_)), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / ch_)), 0, ny_ - 1); }

  // Calls f once for every edge listed in a cell the segment [a, b] may meet: column by column,
  // the rows between the segment's heights at the column's sides, one cell of margin each way
  // (so rounding in this enumeration can only add cells, never miss one).
  template <class F>
  void for_each_edge_near(P a, P b, F&& f) const {
    ++epoch_;
    if (a.x > b.x) std::swap(a, b);
    const int c0 = cx(a.x), c1 = cx(b.x);
    for (int c = c0; c <= c1; ++c) {
      const double xl = std::max(a.x, x0_ + c * cw_), xr = std::min(b.x, x0_ + (c + 1) * cw_);
      double yl = a.y, yr = b.y;
      if (b.x > a.x) {
        yl = a.y + (b.y - a.y) * ((xl - a.x) / (b.x - a.x));
        yr = a.y + (b.y - a.y) * ((xr - a.x) / (b.x - a.x));
      }
      const int r0 = std::max(0, cy(std::min(yl, yr)) - 1), r1 = std::min(ny_ - 1, cy(std::max(yl, yr)) + 1);
      for (int x = std::max(0, c - 1); x <= std::min(nx_ - 1, c + 1); ++x)
        for (int y = r0; y <= r1; ++y)
          for (const EdgeRef& e : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
            auto& s = stamp_[e.part][e.ring][e.index];
            if (s == epoch_) continue;
            s = epoch_;
            f(e);
          }
    }
  }

  std::vector<PartRings> parts_;
  double x0_, y0_, x1_, y1_, cw_, ch_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<EdgeRef>> cells_;
  mutable std::vector<std::vector<std::vector<std::uint64_t>>> stamp_;
  mutable std::uint64_t epoch_ = 0;
};

}  // namespace vigil::oracle
