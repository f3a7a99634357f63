#include "geometry/map/filter.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "geometry/map/segments.hpp"

namespace vigil::geometry {
namespace {

// All rings in flat arrays; vertex ids of one ring are contiguous and in original order, so a
// ring's original cyclic order and "lowest index" are both plain id order.
struct Rings {
  std::vector<Point> pts;
  std::vector<int> ring_of, next, prev;
  std::vector<char> alive;
  std::vector<int> begin, count;  // per ring: first id and current vertex count

  explicit Rings(const Map& map) {
    const auto add = [&](const Ring& ring) {
      const int base = static_cast<int>(pts.size()), n = static_cast<int>(ring.size());
      begin.push_back(base);
      count.push_back(n);
      for (int i = 0; i < n; ++i) {
        pts.push_back(ring[i]);
        ring_of.push_back(static_cast<int>(begin.size()) - 1);
        next.push_back(base + (i + 1) % n);
        prev.push_back(base + (i + n - 1) % n);
        alive.push_back(1);
      }
    };
    add(map.border);
    for (const Ring& h : map.holes) add(h);
  }
  int size(int r) const { return r + 1 < static_cast<int>(begin.size()) ? begin[r + 1] - begin[r] : static_cast<int>(pts.size()) - begin[r]; }
};

// Uniform grid of edge ids (an edge is keyed by its start vertex) and vertex ids. Entries are
// never deleted: a query recomputes each edge from the current linked list, so a stale entry
// costs one extra test, and a new (longer) edge is inserted into the cells it now covers.
class Grid {
 public:
  Grid(const Rings& rings, BBox box) {
    const double n = std::max<double>(1, rings.pts.size());
    const double span = std::max(box.width(), box.height());
    cell_ = span > 0 ? span / std::sqrt(n) : 1.0;
    x0_ = box.xmin, y0_ = box.ymin;
    nx_ = std::clamp(static_cast<int>(box.width() / cell_) + 1, 1, 2048);
    ny_ = std::clamp(static_cast<int>(box.height() / cell_) + 1, 1, 2048);
    edges_.resize(static_cast<std::size_t>(nx_) * ny_);
    vertices_.resize(edges_.size());
  }
  void add_edge(int id, Point a, Point b) {
    for_cells(a, b, [&](std::vector<int>& e, std::vector<int>&) { e.push_back(id); });
  }
  void add_vertex(int id, Point p) {
    for_cells(p, p, [&](std::vector<int>&, std::vector<int>& v) { v.push_back(id); });
  }
  template <class F>
  void for_cells(Point a, Point b, F&& f) {
    // (std::minmax would return references to these temporaries.)
    const int ax = cx(a.x), bx = cx(b.x), ay = cy(a.y), by = cy(b.y);
    const int cx0 = std::min(ax, bx), cx1 = std::max(ax, bx), cy0 = std::min(ay, by), cy1 = std::max(ay, by);
    for (int j = cy0; j <= cy1; ++j)
      for (int i = cx0; i <= cx1; ++i) f(edges_[j * nx_ + i], vertices_[j * nx_ + i]);
  }

 private:
  int cx(double x) const { return std::clamp(static_cast<int>((x - x0_) / cell_), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>((y - y0_) / cell_), 0, ny_ - 1); }
  double cell_, x0_, y0_;
  int nx_, ny_;
  std::vector<std::vector<int>> edges_, vertices_;
};

double relevance(const Rings& g, int v) {
  const Point a = g.pts[g.prev[v]], b = g.pts[v], c = g.pts[g.next[v]];
  return distance(a, b) + distance(b, c) - distance(a, c);
}

class Filter {
 public:
  Filter(const Map& map, const FilterOptions& options)
      : g_(map), grid_(g_, bbox(map.border)), options_(options), stamp_(g_.pts.size(), 0) {
    for (int v = 0; v < static_cast<int>(g_.pts.size()); ++v) {
      grid_.add_edge(v, g_.pts[v], g_.pts[g_.next[v]]);
      grid_.add_vertex(v, g_.pts[v]);
    }
  }

  void run_ring(int r) {
    const int first = g_.begin[r], last = first + g_.size(r);
    std::vector<double> key(g_.pts.size());
    std::set<std::pair<double, int>> queue;  // (K, id): ties go to the lowest id
    std::vector<char> queued(g_.pts.size(), 0);
    std::vector<int> blocked;
    const auto enqueue = [&](int v) {
      key[v] = relevance(g_, v);
      queue.insert({key[v], v});
      queued[v] = 1;
    };
    for (int v = first; v < last; ++v) enqueue(v);
    int removed_since_retry = 0;
    while (g_.count[r] > 3) {
      if (queue.empty() || queue.begin()->first >= options_.threshold) {
        // Removals elsewhere may have cleared what blocked a vertex: retry the blocked ones
        // until a full round removes nothing.
        if (removed_since_retry == 0 || blocked.empty()) break;
        for (int v : blocked)
          if (g_.alive[v] && !queued[v]) enqueue(v);
        blocked.clear();
        removed_since_retry = 0;
        continue;
      }
      const int v = queue.begin()->second;
      queue.erase(queue.begin());
      queued[v] = 0;
      if (!removable(v)) {
        ++skipped_;
        blocked.push_back(v);
        continue;
      }
      const int p = g_.prev[v], n = g_.next[v];
      g_.alive[v] = 0;
      g_.next[p] = n;
      g_.prev[n] = p;
      --g_.count[r];
      grid_.add_edge(p, g_.pts[p], g_.pts[n]);
      ++removed_since_retry;
      for (int u : {p, n}) {
        if (queued[u]) queue.erase({key[u], u});
        enqueue(u);  // its K changed, and a blocked neighbour deserves a new try
      }
    }
  }

  Map result(const Map& input) const {
    Map out;
    out.name = input.name;
    for (int r = 0; r < static_cast<int>(g_.begin.size()); ++r) {
      Ring ring;
      for (int v = g_.begin[r]; v < g_.begin[r] + g_.size(r); ++v)
        if (g_.alive[v]) ring.push_back(g_.pts[v]);
      (r == 0 ? out.border : out.holes.emplace_back()) = std::move(ring);
    }
    return out;
  }

  // Max distance of each removed vertex from the chord between its kept neighbours.
  double displacement() const {
    double worst = 0;
    for (int r = 0; r < static_cast<int>(g_.begin.size()); ++r) {
      const int first = g_.begin[r], n = g_.size(r);
      int start = first;
      while (!g_.alive[start]) ++start;  // rings keep at least 3 vertices
      for (int k = 0; k < n; ++k) {
        const int v = first + (start - first + k) % n;
        if (g_.alive[v]) continue;
        // Both neighbours are alive at the end only if the chain has one removed vertex; walk
        // back and forth over the original order to the kept ones.
        int a = v, b = v;
        while (!g_.alive[a]) a = first + (a - first + n - 1) % n;
        while (!g_.alive[b]) b = first + (b - first + 1) % n;
        worst = std::max(worst, detail::segment_distance(g_.pts[v], g_.pts[a], g_.pts[b]));
      }
    }
    return worst;
  }

  int skipped() const { return skipped_; }

 private:
  bool removable(int v) {
    const int p = g_.prev[v], n = g_.next[v], pp = g_.prev[p], nn = g_.next[n];
    const Point a = g_.pts[p], b = g_.pts[v], c = g_.pts[n];
    // Free space lies left of every ring (border counter-clockwise, holes clockwise): a right turn
    // at b means the chord a-c would add the triangle abc, which is obstacle, to the free space.
    if (options_.inside && orientation(a, b, c) < 0) return false;
    if (std::isfinite(options_.max_displacement)) {
      const int r = g_.ring_of[v], first = g_.begin[r], size = g_.size(r);
      for (int u = v; u != n; u = first + (u - first + 1) % size)
        if (detail::segment_distance(g_.pts[u], a, c) > options_.max_displacement) return false;
      for (int u = v; u != p; u = first + (u - first + size - 1) % size)
        if (detail::segment_distance(g_.pts[u], a, c) > options_.max_displacement) return false;
    }
    // The chord's neighbours share an endpoint with it and may only fail by folding back.
    if (detail::adjacent_overlap(g_.pts[pp], a, c) || detail::adjacent_overlap(a, c, g_.pts[nn])) return false;
    ++epoch_;
    bool ok = true;
    BBox box;
    for (Point q : {a, b, c}) box.add(q);
    grid_.for_cells({box.xmin, box.ymin}, {box.xmax, box.ymax},
                    [&](std::vector<int>& edges, std::vector<int>& vertices) {
                      if (!ok) return;
                      for (int e : edges) {
                        if (!g_.alive[e] || stamp_[e] == epoch_) continue;
                        stamp_[e] = epoch_;
                        if (e == p || e == v || e == pp || e == n) continue;
                        if (detail::segment_contact(a, c, g_.pts[e], g_.pts[g_.next[e]]) != detail::Contact::none) {
                          ok = false;
                          return;
                        }
                      }
                      // A vertex in the cut-off triangle means a ring (or part of one) would
                      // change sides of the new edge without crossing it.
                      for (int u : vertices) {
                        if (!g_.alive[u] || u == p || u == v || u == n) continue;
                        if (detail::in_closed_triangle(a, b, c, g_.pts[u])) {
                          ok = false;
                          return;
                        }
                      }
                    });
    return ok;
  }

  Rings g_;
  Grid grid_;
  FilterOptions options_;
  std::vector<unsigned> stamp_;
  unsigned epoch_ = 0;
  int skipped_ = 0;
};

}  // namespace

Map filter_map(const Map& map, const FilterOptions& options, FilterReport* report) {
  Filter filter(map, options);
  for (int r = 0; r <= static_cast<int>(map.holes.size()); ++r) filter.run_ring(r);
  Map out = filter.result(map);
  // Each removal was checked, so this only guards against a bug reaching the planners.
  validate_map(out, map.name + " (filtered)");
  if (report) {
    const MapInfo before = map_info(map), after = map_info(out);
    report->vertices_before = before.vertices;
    report->vertices_after = after.vertices;
    report->area_before = before.free_area;
    report->area_after = after.free_area;
    report->max_displacement = filter.displacement();
    report->skipped = filter.skipped();
  }
  return out;
}

}  // namespace vigil::geometry
