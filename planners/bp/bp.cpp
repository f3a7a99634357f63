#include "planners/bp/bp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "common/clock.hpp"
#include "common/random.hpp"
#include "geometry/region/region.hpp"
#include "geometry/visibility/coverage.hpp"

namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Region;
using geometry::Ring;

// Which edges of an uncovered region run along ∂W (ALGORITHMS.md §6.2, §6.4): a bucket grid of
// W's edges. Region vertices on walls are rounded to the 1 nm grid, so "on the wall" allows a
// distance of kWallTolerance, far below any edge of a real map.
class WallIndex {
 public:
  static constexpr double kWallTolerance = 1e-6;

  explicit WallIndex(const geometry::Workspace& w) {
    for (const auto& polygon : w.polygons) {
      add_ring(polygon.outer);
      for (const Ring& h : polygon.holes) add_ring(h);
    }
    for (const auto& [a, b] : edges_) box_.add(a), box_.add(b);
    const double span = std::max({box_.width(), box_.height(), 1e-3});
    cells_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(edges_.size()))), 1, 512);
    cell_ = span / cells_ * (1 + 1e-9);
    buckets_.assign(static_cast<std::size_t>(cells_) * cells_, {});
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const auto [a, b] = edges_[e];
      const int x0 = cell_x(std::min(a.x, b.x) - kWallTolerance), x1 = cell_x(std::max(a.x, b.x) + kWallTolerance);
      const int y0 = cell_y(std::min(a.y, b.y) - kWallTolerance), y1 = cell_y(std::max(a.y, b.y) + kWallTolerance);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) buckets_[static_cast<std::size_t>(y) * cells_ + x].push_back(e);
    }
  }

  // True when the segment ab lies along a wall: both ends and the midpoint within tolerance.
  bool on_wall(Point a, Point b) const {
    const Point m = 0.5 * (a + b);
    for (std::size_t e : buckets_[static_cast<std::size_t>(cell_y(m.y)) * cells_ + cell_x(m.x)]) {
      const auto [p, q] = edges_[e];
      if (near(m, p, q) && near(a, p, q) && near(b, p, q)) return true;
    }
    return false;
  }

 private:
  void add_ring(const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) edges_.emplace_back(r[i], r[(i + 1) % r.size()]);
  }
  static bool near(Point x, Point p, Point q) {
    const Point pq = q - p;
    const double len2 = geometry::dot(pq, pq);
    const double t = len2 > 0 ? std::clamp(geometry::dot(x - p, pq) / len2, 0.0, 1.0) : 0.0;
    return geometry::distance(x, p + t * pq) <= kWallTolerance;
  }
  int cell_x(double x) const { return std::clamp(static_cast<int>((x - box_.xmin) / cell_), 0, cells_ - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>((y - box_.ymin) / cell_), 0, cells_ - 1); }

  std::vector<std::pair<Point, Point>> edges_;
  geometry::BBox box_;
  int cells_ = 1;
  double cell_ = 1;
  std::vector<std::vector<std::size_t>> buckets_;
};

// The guards placed so far in a bucket grid, for §6.7's "the nearest guard that sees p": cells
// are scanned in rings outwards from p, within the box of p's view only (a guard outside it cannot
// see p), until no cell left can hold a nearer guard. The guard found is the one a scan of every
// guard finds: the least distance among those accepted, then the least index (the scan of all
// guards per small-region call was 53 % of BP at d = 1 m, issue 11 §1).
class GuardGrid {
 public:
  GuardGrid(const geometry::BBox& box, double range) : box_(box) {
    if (box_.empty()) box_ = {0, 0, 0, 0};
    const double span = std::max({box_.width(), box_.height(), 1e-3});
    cell_ = std::max(std::isfinite(range) ? range : span / 64, span / 1024);
    nx_ = std::max(1, static_cast<int>(std::ceil(box_.width() / cell_)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil(box_.height() / cell_)) + 1);
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
  }
  void add(Point g, std::size_t index) { cells_[key(cell_x(g.x), cell_y(g.y))].push_back(index); }

  // The least (|g p|, index) over the guards g in `window` that `accept` takes, or -1.
  template <class Accept>
  int nearest(Point p, const geometry::BBox& window, const std::vector<Point>& guards, Accept accept) const {
    const int cx = cell_x(p.x), cy = cell_y(p.y);
    const int wx0 = cell_x(window.xmin), wx1 = cell_x(window.xmax), wy0 = cell_y(window.ymin), wy1 = cell_y(window.ymax);
    int best_index = -1;
    double best = std::numeric_limits<double>::infinity();
    auto scan = [&](int x, int y) {
      if (x < wx0 || x > wx1 || y < wy0 || y > wy1) return;
      for (const std::size_t i : cells_[key(x, y)]) {
        const double dist = geometry::distance(guards[i], p);
        if ((dist < best || (dist == best && static_cast<int>(i) < best_index)) && accept(i))
          best = dist, best_index = static_cast<int>(i);
      }
    };
    for (int r = 0;; ++r) {
      if (cx - r < wx0 && cx + r > wx1 && cy - r < wy0 && cy + r > wy1) break;  // the window is done
      if (r == 0) {
        scan(cx, cy);
      } else {
        for (int x = cx - r; x <= cx + r; ++x) scan(x, cy - r), scan(x, cy + r);
        for (int y = cy - r + 1; y <= cy + r - 1; ++y) scan(cx - r, y), scan(cx + r, y);
      }
      // Every cell beyond ring r is more than r cells' widths from p.
      if (best_index >= 0 && best < r * cell_) break;
    }
    return best_index;
  }

 private:
  int cell_x(double x) const { return std::clamp(static_cast<int>(std::floor((x - box_.xmin) / cell_)), 0, nx_ - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>(std::floor((y - box_.ymin) / cell_)), 0, ny_ - 1); }
  std::size_t key(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }
  geometry::BBox box_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

// The border edges of an uncovered component, or of one tile of it, with the frontier among them.
struct TileEdges {
  std::shared_ptr<const Region::BorderEdges> key;  // the tile's border (tiled components only)
  std::vector<std::pair<Point, Point>> frontier;  // border edges not on ∂W
  std::vector<std::pair<Point, Point>> border;    // all border edges
  double frontier_length = 0, border_length = 0;
};

// For each piece, the least index of its group: pieces are joined when their bounding boxes meet
// (up to 10 grid units of rounding), transitively (union-find over a sweep in x). Part III's
// sliver pass uses it to find slivers that the verifier may join into one piece.
std::vector<std::size_t> groups_of_touching_boxes(const std::vector<geometry::PolygonWithHoles>& pieces) {
  std::vector<geometry::BBox> boxes;
  std::vector<std::size_t> order(pieces.size()), parent(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) boxes.push_back(geometry::bbox(pieces[i].outer)), order[i] = parent[i] = i;
  auto find = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return boxes[x].xmin != boxes[y].xmin ? boxes[x].xmin < boxes[y].xmin : x < y;
  });
  constexpr double kTouch = 1e-8;  // 10 grid units: boxes that meet, up to rounding
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t c = a + 1; c < order.size() && boxes[order[c]].xmin <= boxes[order[a]].xmax + kTouch; ++c) {
      const auto& p = boxes[order[a]];
      const auto& q = boxes[order[c]];
      if (q.ymin <= p.ymax + kTouch && p.ymin <= q.ymax + kTouch) {
        const std::size_t x = find(order[a]), y = find(order[c]);
        if (x != y) parent[std::max(x, y)] = std::min(x, y);
      }
    }
  std::vector<std::size_t> group(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) group[i] = find(i);
  return group;
}

// One uncovered component with the parts of its border a point may be drawn from. A component
// is untiled (one entry in `tiles`, its edges in the ring order of components()) until a
// subtraction tiles its region (above Region::kTilingThreshold vertices); from then on it, and
// every component split from it, keeps the region's tiles and one entry per tile, so that a guard
// costs the tiles near its view, not the whole component (issue 11 §1: BP at d = 1 m).
struct Component {
  Region region;
  bool tiled = false;
  geometry::BBox box;  // region.bbox(), kept with the region
  std::vector<TileEdges> tiles;
  double frontier_length = 0, border_length = 0;
};

TileEdges edges_of(const std::vector<std::pair<Point, Point>>& edges, const WallIndex& walls) {
  TileEdges t;
  for (const auto& [a, b] : edges) {
    const double length = geometry::distance(a, b);
    if (length == 0) continue;
    t.border.emplace_back(a, b);
    t.border_length += length;
    if (!walls.on_wall(a, b)) {
      t.frontier.emplace_back(a, b);
      t.frontier_length += length;
    }
  }
  return t;
}

void sum_tiles(Component& c) {
  c.border_length = c.frontier_length = 0;
  for (const TileEdges& t : c.tiles) c.border_length += t.border_length, c.frontier_length += t.frontier_length;
}

std::vector<Component> split_components(const Region& uncovered, const WallIndex& walls) {
  std::vector<Component> out;
  for (Region& r : uncovered.component_regions()) {
    Component c;
    std::vector<std::pair<Point, Point>> edges;
    for (const Ring& ring : r.rings())
      for (std::size_t i = 0; i < ring.size(); ++i) edges.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
    c.tiles.push_back(edges_of(edges, walls));
    c.border_length = c.tiles[0].border_length;
    c.frontier_length = c.tiles[0].frontier_length;
    c.box = r.bbox();
    c.region = std::move(r);
    out.push_back(std::move(c));
  }
  return out;
}

// The per-tile edges of a tiled component: the entries of tiles whose border is unchanged are
// taken from `known` (keyed by the tile's border, which Region keeps while the tile is unchanged),
// the others computed.
using KnownTiles = std::unordered_map<const Region::BorderEdges*, TileEdges*>;

Component tiled_component(Region region, const KnownTiles& known, const WallIndex& walls) {
  Component c;
  c.tiled = true;
  for (auto& key : region.border_by_tile()) {
    if (const auto it = known.find(key.get()); it != known.end() && it->second->key) {
      c.tiles.push_back(std::move(*it->second));
      continue;
    }
    std::vector<std::pair<Point, Point>> edges;
    edges.reserve(key->edges.size());
    for (const auto& e : key->edges) edges.emplace_back(e.a, e.b);
    TileEdges t = edges_of(edges, walls);
    t.key = std::move(key);
    c.tiles.push_back(std::move(t));
  }
  sum_tiles(c);
  c.box = region.bbox();
  c.region = std::move(region);
  return c;
}

// The uncovered components of one part of BP, kept up to date locally: a new guard's region is
// subtracted only from the components its bounding box overlaps, and only those are split again.
// Components are disjoint, so a subtraction can split one but never merge two; recomputing the
// components of the whole uncovered region per guard made Parts II-III quadratic on large maps.
// A tiled component is split by Region::components_keeping_tiles, which joins its tiles' parts
// instead of merging its rings (the strictly simple union of a large component per guard, and
// the re-tiling of the untiled piece it returned, were 98 % of BP at d = 1 m on 2p04).
// Components no larger than ε_A are dropped (§1 sliver tolerance), as the verifier ignores them.
class ComponentSet {
 public:
  ComponentSet(const Region& region, const WallIndex& walls, double tolerance) : walls_(walls), tolerance_(tolerance) {
    add(region);
  }
  ComponentSet(std::vector<Component> parts, const WallIndex& walls, double tolerance)
      : walls_(walls), tolerance_(tolerance) {
    for (auto& c : parts)
      if (c.region.area() > tolerance_) parts_.push_back(std::move(c));
  }
  bool empty() const { return parts_.empty(); }
  const std::vector<Component>& parts() const { return parts_; }
  double border_length() const { return sum(&Component::border_length); }
  double frontier_length() const { return sum(&Component::frontier_length); }
  double area() const {
    double a = 0;
    for (const auto& c : parts_) a += c.region.area();
    return a;
  }
  // Area of the components that `seen` covers (the RDS score of a candidate guard, §4.2).
  double covered_area(const Region& seen) const {
    const geometry::BBox box = seen.bbox();
    double a = 0;
    for (const auto& c : parts_)
      if (c.box.overlaps(box)) a += (c.tiled ? seen & c.region : c.region & seen).area();
    return a;
  }
  void subtract(const Region& seen) {
    const geometry::BBox box = seen.bbox();
    std::vector<Component> changed;
    std::vector<char> gone(parts_.size(), 0);
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      Component& c = parts_[i];
      if (!c.box.overlaps(box)) continue;
      const double before = c.region.area();
      c.region.subtract(seen);
      gone[i] = 1;
      if (!c.tiled && c.region.tile_count() <= 1) {
        add(c.region, changed);  // untiled: split and traced as ever
        continue;
      }
      KnownTiles known;
      for (TileEdges& t : c.tiles)
        if (t.key) known.emplace(t.key.get(), &t);
      if (c.tiled && c.region.area() == before) {
        // Nothing of the component's interior was seen (the view only touched its border): it
        // stays one component where it is, with its tiles' edges brought up to date.
        c = tiled_component(std::move(c.region), known, walls_);
        gone[i] = 0;
        continue;
      }
      for (Region& r : std::move(c.region).components_keeping_tiles())
        if (r.area() > tolerance_) changed.push_back(tiled_component(std::move(r), known, walls_));
    }
    // The components left as they were keep their order, the new ones follow (moving only the
    // components after the first one replaced, not all of them per guard).
    std::size_t out = 0;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (gone[i]) continue;
      if (out != i) parts_[out] = std::move(parts_[i]);
      ++out;
    }
    parts_.resize(out);
    for (auto& c : changed) parts_.push_back(std::move(c));
  }

 private:
  void add(const Region& region) { add(region, parts_); }
  void add(const Region& region, std::vector<Component>& to) {
    for (auto& c : split_components(region, walls_))
      if (c.region.area() > tolerance_) to.push_back(std::move(c));
  }
  double sum(double Component::*field) const {
    double total = 0;
    for (const auto& c : parts_) total += c.*field;
    return total;
  }
  const WallIndex& walls_;
  double tolerance_;
  std::vector<Component> parts_;
};

// A point uniform by arc length over `edges` of total `length`.
Point point_on(const std::vector<std::pair<Point, Point>>& edges, double length, Rng& rng) {
  double s = rng.uniform01() * length;
  for (const auto& [a, b] : edges) {
    const double l = geometry::distance(a, b);
    if (s <= l) return a + (l > 0 ? s / l : 0.0) * (b - a);
    s -= l;
  }
  return edges.back().second;
}

// A point uniform by arc length over a component's border (`frontier`: its frontier only): one
// draw, the tile found by its length, then the edge in it.
Point point_on(const Component& c, bool frontier, Rng& rng) {
  auto edges = [&](const TileEdges& t) -> const std::vector<std::pair<Point, Point>>& { return frontier ? t.frontier : t.border; };
  auto length = [&](const TileEdges& t) { return frontier ? t.frontier_length : t.border_length; };
  const double total = frontier ? c.frontier_length : c.border_length;
  if (c.tiles.size() == 1) return point_on(edges(c.tiles[0]), total, rng);
  double s = rng.uniform01() * total;
  const TileEdges* last = nullptr;
  for (const TileEdges& t : c.tiles) {
    if (edges(t).empty()) continue;
    last = &t;
    if (s <= length(t)) break;
    s -= length(t);
  }
  if (!last) throw std::logic_error("bp: a border point drawn from a component without border");
  for (const auto& [a, b] : edges(*last)) {
    const double l = geometry::distance(a, b);
    if (s <= l) return a + (l > 0 ? s / l : 0.0) * (b - a);
    s -= l;
  }
  return edges(*last).back().second;
}

class BpRun {
 public:
  BpRun(const PlannerInput& input)
      : in_(input),
        walls_(input.workspace),
        rng_(input.seed),
        tolerance_(input.params["area_tolerance"].get<double>()),
        uncovered_(input.workspace.region),
        guard_grid_(input.workspace.region.bbox(), input.range.unlimited() ? INFINITY : input.range.range) {}

  Placement run() {
    const double d = in_.range.range;
    double b = in_.params["boundary"].get<double>();
    if (b > 0 && in_.workspace.diagonal > 0)
      geometry::check_length("--boundary", b, 0.0, in_.workspace.diagonal / 2, "(0, D/2]", in_.workspace.diagonal);
    if (!(b > 0)) b = std::min(d, 1.0);  // §6.0 default for maps without a table; d = inf -> 1 m
    const double mu_i = in_.params["mu_interior"].get<double>();
    const double mu_e = in_.params["mu_exterior"].get<double>();
    const double length_tolerance = in_.params["length_tolerance"].get<double>();
    max_failures_ = in_.params["max_failures"].get<int>();
    trace_ = in_.params["trace"].get<bool>();
    samples_ = in_.params["samples"].get<int>();
    const std::string circle = in_.params["large_region_circle"].get<std::string>();
    const std::string target = in_.params["small_region_target"].get<std::string>();
    exact_arc_ = circle == "arc";
    target_part_ = target == "part";

    // Part I (§6.1): cover δB = ∂(W ⊖ disk(b)), cutting away what each new guard sees.
    auto start = Clock::now();
    const Region shrunk = in_.workspace.region.eroded(b);  // W ⊖ disk(b), whose border is δB
    geometry::PolylineSet boundary = geometry::PolylineSet::from_rings(shrunk.rings());
    boundary.drop_shorter_than(length_tolerance);
    const double boundary_length = boundary.length();
    while (!boundary.empty() && boundary.length() > length_tolerance) {
      const auto g = in_.index.nudge_into(boundary.random_point(rng_));
      if (!g) {
        fail("a point of the boundary δB outside W");
        continue;
      }
      const Region seen = visible(*g);
      boundary.subtract(seen).drop_shorter_than(length_tolerance);
      add_guard(*g, seen);
      ++part_guards_[0];
    }
    timing_["part1"] = seconds_since(start);
    uncovered_.drop_slivers(tolerance_);
    // Where Part I leaves space uncovered (for the README's account of Parts II-III): the part
    // within b of the walls (outside W ⊖ disk(b): wall strips, corners, passages narrower than 2b
    // where δB vanishes) and the rest (shadows far from the walls).
    const double left_after_part1 = uncovered_.area();
    const double left_away_from_walls = (uncovered_ & shrunk).area();

    // Part II (§6.3): the interior components, those with no stretch of wall on their border.
    start = Clock::now();
    std::vector<Component> interior_parts;
    std::vector<Component> after_part1 = split_components(uncovered_, walls_);
    const std::size_t pieces_after_part1 = after_part1.size();
    for (Component& c : after_part1)
      if (c.border_length > 0 && c.frontier_length >= c.border_length * (1 - 1e-12)) interior_parts.push_back(std::move(c));
    ComponentSet interior(std::move(interior_parts), walls_, tolerance_);
    while (!interior.empty()) {
      auto chosen = best_of_samples(interior, mu_i, [&](const ComponentSet& set) {
        const Component& c = pick(set.parts(), set.border_length(), [](const Component& x) { return x.border_length; });
        return std::make_pair(&c, point_on(c, false, rng_));
      });
      if (!chosen) continue;
      interior.subtract(chosen->second);  // from every interior component, not only I_p (§6.3)
      add_guard(chosen->first, chosen->second);
      ++part_guards_[1];
    }
    timing_["part2"] = seconds_since(start);

    // Part III (§6.4): what is left, sampled on its frontier (∂E \ ∂W).
    start = Clock::now();
    ComponentSet exterior(uncovered_, walls_, tolerance_);  // E, recomputed after Part II (§6.4)
    auto exterior_guard = [&](ComponentSet& set) {
      auto chosen = best_of_samples(set, mu_e, [&](const ComponentSet& s) {
        const auto& parts = s.parts();
        const double frontier = s.frontier_length(), border = s.border_length();
        if (frontier > 0) {
          const Component& c = pick(parts, frontier, [](const Component& x) { return x.frontier_length; });
          return std::make_pair(&c, point_on(c, true, rng_));
        }
        ++no_frontier_;  // no frontier at all: a part of W that Part I never touched (§6.4)
        const Component& c = pick(parts, border, [](const Component& x) { return x.border_length; });
        return std::make_pair(&c, point_on(c, false, rng_));
      });
      if (!chosen) return;
      set.subtract(chosen->second);
      add_guard(chosen->first, chosen->second);
      ++part_guards_[2];
    };
    // Part III may stall on a component above ε_A from whose border points p every view holds
    // at most ε_A of it (2p04 at d = 1 m, seed 14: 0.006 m² left in thin pieces). Where it would
    // give up (max_failures in a row), what is left goes to the sliver step below instead, whose
    // guards stand on the pieces' borders and whose rounds end in the verifier's own pieces; so
    // only runs that failed before can change.
    stall_instead_of_failing_ = true;
    while (!exterior.empty() && !stalled_) exterior_guard(exterior);
    stall_instead_of_failing_ = false;
    // The verifier drops the slivers of W minus all views by the components of that region as
    // it recomputes it (verify_coverage), and there slivers that Parts II-III dropped one by one,
    // each no larger than ε_A, can form one piece above it: at d = 1 m on 2p04 (seed 1), 22 pairs
    // of tiny triangles that touch at a vertex, 6e-3 m² in all, failed the check, and which pairs
    // it joins depends on the rest of the region (Clipper's strictly simple union). So when U
    // still holds more than ε_A, every group of its pieces whose boxes meet and whose areas add
    // up to more than ε_A, and then every piece the verifier itself would still report (1 piece
    // on 2p04 after the groups), gets a guard at a border point p of each piece, as the
    // small-region strategy does when no guard sees p (§6.7): the pieces are far smaller than d,
    // below the ε_A of §6.7's target test. Not in the paper, whose exact arithmetic leaves no
    // slivers; counted as part3_sliver_pieces (present only when some were covered).
    std::uint64_t sliver_pieces = 0;
    auto guard_at_border = [&](const geometry::PolygonWithHoles& piece) {
      // A piece of three nearly collinear vertices (area ~1e-11 m²; two such in a group on 2p04
      // at d = 1 m, seeds 7 and 8) is empty once normalised on the grid: nothing of it is left to
      // cover, and it has no border point to draw (which threw, failing the job).
      const Region region = Region::from_polygon(piece);
      if (region.empty()) return;
      const auto g = in_.index.nudge_into(region.random_border_point(rng_));
      if (!g) {
        fail("a border point of a sliver piece outside W");
        return;
      }
      add_guard(*g, visible(*g));
      ++part_guards_[2];
      ++sliver_pieces;
    };
    if (uncovered_.area() > tolerance_) {
      const auto pieces = uncovered_.components();
      const std::vector<std::size_t> group = groups_of_touching_boxes(pieces);
      std::vector<double> group_area(pieces.size(), 0.0);
      std::vector<int> group_size(pieces.size(), 0);
      for (std::size_t i = 0; i < pieces.size(); ++i) group_area[group[i]] += geometry::area(pieces[i]), ++group_size[group[i]];
      for (std::size_t i = 0; i < pieces.size(); ++i)
        if (group_size[group[i]] > 1 && group_area[group[i]] > tolerance_) guard_at_border(pieces[i]);
    }
    for (int round = 0; round < 8 && uncovered_.area() > tolerance_; ++round) {
      const auto report = in_.coverage_memo ? in_.coverage_memo->verify(in_.workspace, in_.index, guards_, in_.range, tolerance_)
                                            : geometry::verify_coverage(in_.workspace, in_.index, guards_, in_.range, tolerance_);
      if (report.complete()) break;
      for (const auto& piece : report.uncovered_pieces) guard_at_border(piece);
    }
    timing_["part3"] = seconds_since(start);

    Placement placement;
    placement.guards = guards_;
    placement.stats = {{"boundary", b},
                       {"boundary_length", boundary_length},
                       {"guards_part1", part_guards_[0]},
                       {"part1_uncovered_area", left_after_part1},
                       {"part1_uncovered_near_walls", left_after_part1 - left_away_from_walls},
                       {"part1_uncovered_pieces", pieces_after_part1},
                       {"guards_part2", part_guards_[1]},
                       {"guards_part3", part_guards_[2]},
                       {"large_region", large_},
                       {"large_region_fallbacks", large_fallbacks_},
                       {"small_region_at_p", small_at_p_},
                       {"small_region_shifted", small_shifted_},
                       {"no_frontier_components", no_frontier_},
                       {"failures", failures_},
                       {"visibility_queries", queries_},
                       {"boolean_ops", boolean_ops_},
                       {"timing_s", timing_}};
    if (stalled_) placement.stats["part3_stalled"] = true;  // only when Part III stalled (it then stops)
    if (sliver_pieces > 0) placement.stats["part3_sliver_pieces"] = sliver_pieces;  // only when there were any
    if (trace_) placement.stats["trace"] = trace_log_;
    return placement;
  }

 private:
  Region visible(Point p, bool unlimited = false) {
    ++queries_;
    return Region::from_ring(in_.index.visible(p, unlimited ? geometry::RangeModel{} : in_.range));
  }

  void add_guard(Point g, const Region& seen) {
    guard_grid_.add(g, guards_.size());
    guards_.push_back(g);
    ++boolean_ops_;
    uncovered_.subtract(seen);
    failures_in_a_row_ = 0;
  }

  void fail(const std::string& why) {
    ++failures_;
    if (++failures_in_a_row_ <= max_failures_) return;
    if (stall_instead_of_failing_) {  // Part III: what is left goes to the sliver step
      stalled_ = true;
      failures_in_a_row_ = 0;
      return;
    }
    throw PlannerError("bp: " + std::to_string(max_failures_) + " failed iterations in a row (last: " + why +
                           "), " + std::to_string(uncovered_.area()) + " m^2 uncovered",
                       {{"guards", guards_.size()}, {"failures", failures_}});
  }

  template <class Weight>
  const Component& pick(const std::vector<Component>& parts, double total, Weight weight) {
    double s = rng_.uniform01() * total;
    for (const auto& c : parts) {
      if (s < weight(c)) return c;
      s -= weight(c);
    }
    for (auto it = parts.rbegin(); it != parts.rend(); ++it)
      if (weight(*it) > 0) return *it;
    return parts.back();
  }

  // One guard of Parts II-III. With samples m = 1 (Algorithm 3, as in the paper's experiments) the
  // guard of one random border point; with m > 1 the "RDS schema of the random point selection"
  // the paper allows (§4.3: "In these three parts, the same RDS schema of the random point
  // selection can be used in similar manner"): m border points, each through the cover strategy,
  // and the candidate that covers most of the part's uncovered area wins (ties: the first).
  template <class Draw>
  std::optional<std::pair<Point, Region>> best_of_samples(const ComponentSet& set, double mu, Draw draw) {
    std::optional<std::pair<Point, Region>> best;
    double best_area = -1;
    for (int i = 0; i < samples_; ++i) {
      const auto [component, p] = draw(set);
      const auto g = cover(p, component->region, mu, set);
      if (!g) continue;
      Region seen = visible(*g);
      if (samples_ == 1) return std::make_pair(*g, std::move(seen));
      ++boolean_ops_;
      const double a = set.covered_area(seen);
      if (a > best_area) best_area = a, best = std::make_pair(*g, std::move(seen));
    }
    return best;
  }

  // Eq. 2: the large region strategy for a component of at least μπd², else the small one.
  std::optional<Point> cover(Point sample, const Region& component, double mu, const ComponentSet& part) {
    const auto p = in_.index.nudge_into(sample);
    if (!p) {
      fail("a border point outside W");
      return std::nullopt;
    }
    const double d = in_.range.range;
    if (!in_.range.unlimited() && component.area() >= mu * M_PI * d * d) {
      if (const auto g = large_region(*p, component)) {
        ++large_;
        return g;
      }
      ++large_fallbacks_;
    }
    return small_region(*p, component, part);
  }

  // §6.6: the midpoint between p and the middle of the longest run of the radius-2d k-gon's
  // vertices that lie in the component.
  std::optional<Point> large_region(Point p, const Region& component) {
    if (exact_arc_) return large_region_arc(p, component);
    const int k = in_.range.disk_vertices;
    const geometry::RangeModel circle{2 * in_.range.range, k};
    std::vector<bool> inside(static_cast<std::size_t>(k));
    int count = 0;
    for (int j = 0; j < k; ++j) count += (inside[j] = component.locate(circle.vertex(p, j)) >= 0);
    if (count == 0) return std::nullopt;
    double angle_index = 0;  // the whole circle inside: c at angle 0
    if (count < k) {
      int best_start = 0, best_length = 0;
      for (int s = 0; s < k; ++s) {
        if (!inside[s] || inside[(s + k - 1) % k]) continue;  // runs start after an outside vertex
        int length = 0;
        while (length < k && inside[(s + length) % k]) ++length;
        if (length > best_length) best_start = s, best_length = length;
      }
      angle_index = best_start + (best_length - 1) / 2.0;  // middle vertex, or halfway between two
    }
    const double angle = 2 * M_PI * angle_index / k;
    const Point c{p.x + 2 * in_.range.range * std::cos(angle), p.y + 2 * in_.range.range * std::sin(angle)};
    return large_region_guard(p, c, component);
  }

  // §6.6 with the exact circle (`large_region_circle = arc`), see longest_arc_inside.
  std::optional<Point> large_region_arc(Point p, const Region& component) {
    const auto middle = longest_arc_inside(component, p, 2 * in_.range.range);
    if (!middle) return std::nullopt;
    const double r = 2 * in_.range.range;
    return large_region_guard(p, {p.x + r * std::cos(*middle), p.y + r * std::sin(*middle)}, component);
  }

  // The guard in the middle of (p, c), when it lies in W and sees some of the component.
  std::optional<Point> large_region_guard(Point p, Point c, const Region& component) {
    const Point g = 0.5 * (p + c);
    if (!in_.index.contains(g)) return std::nullopt;
    ++boolean_ops_;
    // The view as the first operand: intersect copies and may tile its first operand, and a copy
    // of a large component was tiled per call (24 % of BP at d = 1 m on 2p04); the same set.
    if ((visible(g) & component).area() <= tolerance_) return std::nullopt;
    log("large", g, p, c);
    return g;
  }

  // §6.7: move the nearest guard that sees p towards p until it covers what p would cover of
  // the component; p itself when no guard sees p.
  std::optional<Point> small_region(Point p, const Region& component, const ComponentSet& part) {
    const Ring view = in_.index.visible(p, geometry::RangeModel{});
    ++queries_;
    const int nearest = guard_grid_.nearest(p, geometry::bbox(view), guards_, [&](std::size_t i) {
      return geometry::locate_in_ring(view, guards_[i]) >= 0;
    });
    if (nearest < 0) {
      ++small_at_p_;
      log("small_at_p", p, p, p);
      return p;
    }
    ++boolean_ops_;
    // The literal target: "Only this particular region is considered to be covered, i.e. only its
    // area covered by p is considered" (§4.3). Option `part`: "The new guard should cover same
    // portion of the uncovered free space as the point p", read as all of the current part's
    // uncovered components (I or E) that p sees, so that one guard may clear several pieces.
    const Region seen_from_p = visible(p);
    Region target = seen_from_p & component;  // the small operand copied, as above
    if (target_part_)
      for (const Component& c : part.parts())
        if (&c.region != &component && c.box.overlaps(seen_from_p.bbox()))
          target.unite(seen_from_p & c.region);
    if (target.area() <= tolerance_) {
      // p sees nothing of the component: a degenerate sample, draw again.
      fail("a border point that sees none of its component");
      return std::nullopt;
    }
    const Point g = guards_[nearest];
    const double length = geometry::distance(g, p);
    const double farthest = component.farthest_vertex_distance(g);  // |g v| for the farthest vertex v
    const double d = in_.range.range;
    const double s0 = in_.range.unlimited() ? 0.0 : std::clamp(farthest - d, 0.0, length);
    auto at = [&](double s) { return length > 0 ? g + (s / length) * (p - g) : p; };
    auto covers = [&](double s) {
      const auto q = in_.index.nudge_into(at(s));
      if (!q) return false;
      ++boolean_ops_;
      return (target - visible(*q)).area() <= tolerance_;
    };
    double chosen = length;
    if (covers(s0)) {
      chosen = s0;
    } else {
      double lo = s0, hi = length;
      for (int step = 0; step < 10; ++step) {
        const double mid = 0.5 * (lo + hi);
        (covers(mid) ? hi : lo) = mid;
      }
      chosen = hi;
    }
    if (chosen >= length) {
      ++small_at_p_;
      log("small_at_p", p, p, g);
      return p;
    }
    const auto shifted = in_.index.nudge_into(at(chosen));
    if (!shifted) {
      ++small_at_p_;
      log("small_at_p", p, p, g);
      return p;
    }
    ++small_shifted_;
    log("small_shifted", *shifted, p, g);
    return shifted;
  }

  // With params.trace: one entry per strategy decision, for tests and figures. "small_shifted":
  // the guard lies on the segment from the nearest visible guard `from` to the sample p;
  // "large": the guard is the midpoint of p and the circle point `from` (§6.6, §6.7).
  void log(const char* kind, Point guard, Point p, Point from) {
    if (trace_)
      trace_log_.push_back({{"kind", kind}, {"guard", {guard.x, guard.y}}, {"p", {p.x, p.y}}, {"from", {from.x, from.y}}});
  }

  const PlannerInput& in_;
  bool trace_ = false;
  nlohmann::json trace_log_ = nlohmann::json::array();
  WallIndex walls_;
  Rng rng_;
  double tolerance_;
  Region uncovered_;  // W minus everything the guards placed so far see
  std::vector<Point> guards_;
  GuardGrid guard_grid_;  // the same guards, for small_region's nearest visible guard
  int part_guards_[3] = {0, 0, 0};
  std::uint64_t large_ = 0, large_fallbacks_ = 0, small_at_p_ = 0, small_shifted_ = 0, no_frontier_ = 0;
  std::uint64_t failures_ = 0, queries_ = 0, boolean_ops_ = 0;
  int failures_in_a_row_ = 0, max_failures_ = 1000;
  bool stall_instead_of_failing_ = false, stalled_ = false;
  int samples_ = 1;
  bool exact_arc_ = false, target_part_ = false;
  nlohmann::json timing_ = nlohmann::json::object();
};

class BpPlanner final : public GuardPlanner {
 public:
  ParamSpecs param_specs() const override {
    return {
        {.name = "boundary",
         .default_value = 0.0,
         .min = 0,
         .doc = "b in m: guards of Part I lie on the border dB of W shrunk by b (§4.3, Table 4); 0: min(d, 1 m) "
                "(§6.0, maps without a Table 4 entry); at most half the map's diagonal"},
        {.name = "mu_interior",
         .default_value = 0.66,
         .min = 0,
         .min_exclusive = true,
         .doc = "mu_I: an interior region above mu_I pi d^2 gets the large-region strategy (§4.3; 0.66 in Sect. 5)"},
        {.name = "mu_exterior",
         .default_value = 0.66,
         .min = 0,
         .min_exclusive = true,
         .doc = "mu_E: the same for the exterior (§4.3; 0.66 in Sect. 5)"},
        {.name = "length_tolerance",
         .default_value = 1e-6,
         .min = 0,
         .min_exclusive = true,
         .doc = "pieces of dB shorter than this (m) count as covered: Part I runs while dB is longer"},
        {.name = "max_failures",
         .default_value = 1000,
         .min = 1,
         .max = 10000000,
         .doc = "consecutive strategy attempts without gain before BP gives up (in Part III: hands what is left to its sliver step)"},
        {.name = "trace", .default_value = false, .doc = "record every strategy decision in stats.planner.trace"},
        {.name = "samples",
         .default_value = 1,
         .min = 1,
         .max = 10000,
         .doc = "m of Parts II-III, the RDS schema the text allows (§4.3); 1 = Algorithm 3 as run in the paper"},
        {.name = "large_region_circle",
         .default_value = "vertices",
         .choices = {"vertices", "arc"},
         .doc = "large-region strategy: the 2d circle's k vertices tested in R, or the exact longest arc inside R (§6.6)"},
        {.name = "small_region_target",
         .default_value = "component",
         .choices = {"component", "part"},
         .doc = "small-region strategy: g' covers what p sees of its own component (the literal §4.3), or of all of "
                "I (resp. E) (§6.7)"},
        {.name = "reduce", .default_value = true, .doc = "Part IV (§4.3); false gives BP-notopt"},
    };
  }

  Placement place(const PlannerInput& input) const override { return BpRun(input).run(); }
};

}  // namespace

std::optional<double> longest_arc_inside(const Region& region, Point p, double radius) {
  std::vector<double> angles;  // where the circle crosses the region's rings
  for (const Ring& ring : region.rings())
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point a = ring[i] - p, b = ring[(i + 1) % ring.size()] - p, ab = b - a;
      const double qa = geometry::dot(ab, ab), qb = 2 * geometry::dot(a, ab),
                   qc = geometry::dot(a, a) - radius * radius;
      const double disc = qb * qb - 4 * qa * qc;
      if (qa == 0 || disc < 0) continue;
      for (double t : {(-qb - std::sqrt(disc)) / (2 * qa), (-qb + std::sqrt(disc)) / (2 * qa)})
        if (t >= 0 && t <= 1) {
          const Point x = a + t * ab;
          double angle = std::atan2(x.y, x.x);
          if (angle < 0) angle += 2 * M_PI;
          angles.push_back(angle);
        }
    }
  auto on_circle = [&](double angle) { return Point{p.x + radius * std::cos(angle), p.y + radius * std::sin(angle)}; };
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
  if (angles.size() < 2) {  // no crossing (a tangent point at most): all inside or all outside
    if (region.locate(on_circle(0)) > 0) return 0.0;
    return std::nullopt;
  }
  const std::size_t n = angles.size();
  std::vector<bool> inside(n);  // arc i runs from angles[i] to angles[i + 1] (cyclic)
  std::vector<double> span(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double from = angles[i], to = i + 1 < n ? angles[i + 1] : angles[0] + 2 * M_PI;
    span[i] = to - from;
    inside[i] = region.locate(on_circle(0.5 * (from + to))) > 0;
  }
  std::size_t first = n;  // a run of inside arcs starts after an outside arc
  for (std::size_t i = 0; i < n; ++i)
    if (!inside[(i + n - 1) % n]) first = i;
  if (first == n) return 0.0;  // every arc inside: the whole circle, c at angle 0 (§6.6 [interpretation])
  double best = 0, best_from = 0;
  for (std::size_t k = 0; k < n;) {
    if (!inside[(first + k) % n]) {
      ++k;
      continue;
    }
    const double from = angles[(first + k) % n];
    double length = 0;
    while (k < n && inside[(first + k) % n]) length += span[(first + k) % n], ++k;
    if (length > best) best = length, best_from = from;
  }
  if (best == 0) return std::nullopt;
  return std::fmod(best_from + 0.5 * best, 2 * M_PI);
}

std::unique_ptr<GuardPlanner> make_bp_planner() { return std::make_unique<BpPlanner>(); }

}  // namespace vigil::planners
