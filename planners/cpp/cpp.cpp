#include "planners/cpp/cpp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <tuple>


namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Ring;

// Intersection of edge ab with the line f = 0, computed from the lexicographically smaller end so
// that the two pieces of a cut get bit-identical vertices.
Point cut_point(Point a, double fa, Point b, double fb) {
  if (std::tie(b.x, b.y) < std::tie(a.x, a.y)) std::swap(a, b), std::swap(fa, fb);
  return a + (fa / (fa - fb)) * (b - a);
}

// The part of convex `ring` where sign * f(x) <= 0, f(x) = dot(x - origin, normal).
Ring clip(const Ring& ring, Point origin, Point normal, double sign) {
  Ring out;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = ring[i], b = ring[(i + 1) % n];
    const double fa = sign * geometry::dot(a - origin, normal), fb = sign * geometry::dot(b - origin, normal);
    if (fa <= 0) out.push_back(a);
    if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) out.push_back(cut_point(a, fa, b, fb));
  }
  Ring clean;
  for (const Point& p : out)
    if (clean.empty() || !(p == clean.back())) clean.push_back(p);
  while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
  return clean;
}

Point area_centroid(const Ring& ring) {
  double a = 0, cx = 0, cy = 0;
  const Point o = ring[0];
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    const double t = geometry::cross(ring[i] - o, ring[i + 1] - o);
    a += t;
    cx += t * (o.x + ring[i].x + ring[i + 1].x);
    cy += t * (o.y + ring[i].y + ring[i + 1].y);
  }
  if (a == 0) {
    Point s{};
    for (const Point& p : ring) s = s + p;
    return (1.0 / ring.size()) * s;
  }
  return {cx / (3 * a), cy / (3 * a)};
}

double max_vertex_distance(Point g, const Ring& ring) {
  double best = 0;
  for (const Point& p : ring) best = std::max(best, geometry::distance(g, p));
  return best;
}

Circle circle_of_two(Point a, Point b) { return {0.5 * (a + b), 0.5 * geometry::distance(a, b)}; }

Circle circle_of_three(Point a, Point b, Point c) {
  const Point ab = b - a, ac = c - a;
  const double den = 2 * geometry::cross(ab, ac);
  if (den == 0) {  // collinear: the circle on the farthest pair
    Circle best = circle_of_two(a, b);
    for (const Circle& o : {circle_of_two(a, c), circle_of_two(b, c)})
      if (o.radius > best.radius) best = o;
    return best;
  }
  const double ab2 = geometry::dot(ab, ab), ac2 = geometry::dot(ac, ac);
  const Point centre{a.x + (ac.y * ab2 - ab.y * ac2) / den, a.y + (ab.x * ac2 - ac.x * ab2) / den};
  return {centre, std::max({geometry::distance(centre, a), geometry::distance(centre, b), geometry::distance(centre, c)})};
}

class CppPlanner final : public GuardPlanner {
 public:
  // The planner's own default partition stays the merged triangulation (what `vigil place` users
  // have always got); the paper's variants ask for "trapezoids" in their configs (README, CPP row).
  ParamSpecs param_specs() const override {
    return {
        {.name = "partition",
         .default_value = "hertel_mehlhorn",
         .choices = {"hertel_mehlhorn", "triangles", "trapezoids", "trapezoids_merged"},
         .doc = "the primal convex partition (ALGORITHMS.md §3): trapezoids = the vertical trapezoidal decomposition "
                "§4.1 names (\"Seidel's algorithm [23]\"), unmerged; trapezoids_merged = those merged while convex; "
                "hertel_mehlhorn = the constrained triangulation merged while convex; triangles = unmerged"},
        {.name = "guard_position",
         .default_value = "mec",
         .choices = {"mec", "centroid"},
         .doc = "a feasible piece's guard: the centre of its minimum enclosing circle, or its centroid (§3 [ambiguity])"},
        {.name = "feasibility",
         .default_value = "inradius",
         .choices = {"inradius", "range"},
         .doc = "a piece is feasible within the range k-gon's inradius of its guard, or within d (the literal |g v| <= d)"},
        {.name = "max_depth",
         .default_value = 64,
         .min = 0,
         .max = 1000,
         .doc = "recursion limit of the splitting of infeasible pieces before the grid fallback (0: the grid at once)"},
    };
  }

  Placement place(const PlannerInput& input) const override {
    const std::string partition = input.params["partition"].get<std::string>();
    const std::string position = input.params["guard_position"].get<std::string>();
    const std::string feasibility = input.params["feasibility"].get<std::string>();
    const int max_depth = input.params["max_depth"].get<int>();
    const double tol = input.params["area_tolerance"].get<double>();
    const auto partition_kind = partition_from_name(partition);

    State s{input, position == "mec", tol, max_depth, 0};
    // Feasibility radius: the 24-gon's inradius guarantees the piece lies inside the range model
    // in every direction (§3 [interpretation]); a hair less absorbs rounding of the k-gon vertices.
    s.limit = input.range.unlimited()
                  ? std::numeric_limits<double>::infinity()
                  : (feasibility == "inradius" ? input.range.inradius() : input.range.range) * (1 - 1e-12);

    // §4.1: "The primal convex partition is found by Seidel's algorithm [23]" = "trapezoids".
    const auto partitioned = convex_partition(input.workspace.polygons, *partition_kind);
    const auto& pieces = partitioned.pieces;
    Placement placement;
    for (const Ring& piece : pieces) s.place_piece(piece, 0, placement.guards);
    placement.stats = {{"partition", partition},
                       {"primal_pieces", pieces.size()},
                       {"primal_degenerate_dropped", partitioned.degenerate_dropped},
                       {"final_pieces", s.final_pieces},
                       {"splits", s.splits},
                       {"grid_fallbacks", s.grid_fallbacks},
                       {"dropped_slivers", s.dropped},
                       {"unplaceable_pieces", s.unplaceable},
                       {"max_depth_reached", s.deepest},
                       {"guards", placement.guards.size()}};
    return placement;
  }

 private:
  struct State {
    const PlannerInput& input;
    bool mec;
    double tol;
    int max_depth;
    double limit;
    std::uint64_t final_pieces = 0, splits = 0, grid_fallbacks = 0, dropped = 0, unplaceable = 0;
    int deepest = 0;

    // The guard of a convex piece, when one guard can cover it (§3 step 2): the MEC centre (or
    // centroid); if rounding puts it outside W, points a little toward the centroid are tried.
    std::optional<Point> guard_for(const Ring& piece) const {
      const Point centroid = area_centroid(piece);
      const Point primary = mec ? min_enclosing_circle(piece).centre : centroid;
      for (double t : {0.0, 1e-9, 1e-6, 1e-3, 1.0}) {
        const Point g = primary + t * (centroid - primary);
        if (input.index.contains(g) && max_vertex_distance(g, piece) <= limit) return g;
      }
      return std::nullopt;
    }

    void place_piece(const Ring& piece, int depth, std::vector<Point>& guards) {
      if (piece.size() < 3 || std::abs(geometry::signed_area(piece)) <= tol) {
        ++dropped;  // §3 degenerate pieces
        return;
      }
      deepest = std::max(deepest, depth);
      if (const auto g = guard_for(piece)) {
        guards.push_back(*g);
        ++final_pieces;
        return;
      }
      if (depth >= max_depth) {
        grid_fallback(piece, guards);
        return;
      }
      // Cut perpendicular to the diameter through its midpoint (§3 [interpretation]).
      std::size_t bi = 0, bj = 0;
      double best = -1;
      for (std::size_t i = 0; i < piece.size(); ++i)
        for (std::size_t j = i + 1; j < piece.size(); ++j)
          if (const double d = geometry::distance(piece[i], piece[j]); d > best) best = d, bi = i, bj = j;
      const Point mid = 0.5 * (piece[bi] + piece[bj]), normal = piece[bj] - piece[bi];
      ++splits;
      place_piece(clip(piece, mid, normal, 1.0), depth + 1, guards);
      place_piece(clip(piece, mid, normal, -1.0), depth + 1, guards);
    }

    // Square cells of side √2·limit: each cell's circumradius is the limit, so this always ends.
    void grid_fallback(const Ring& piece, std::vector<Point>& guards) {
      ++grid_fallbacks;
      const auto box = geometry::bbox(piece);
      const double side = std::sqrt(2.0) * limit * (1 - 1e-9);
      for (double x = box.xmin; x < box.xmax; x += side)
        for (double y = box.ymin; y < box.ymax; y += side) {
          Ring cell = clip(piece, {x, 0}, {-1, 0}, 1.0);
          cell = clip(cell, {x + side, 0}, {1, 0}, 1.0);
          cell = clip(cell, {0, y}, {0, -1}, 1.0);
          cell = clip(cell, {0, y + side}, {0, 1}, 1.0);
          if (cell.size() < 3 || std::abs(geometry::signed_area(cell)) <= tol) continue;
          if (const auto g = guard_for(cell)) {
            guards.push_back(*g);
            ++final_pieces;
          } else {
            ++unplaceable;  // verify_coverage will then report the gap
          }
        }
    }
  };
};

}  // namespace

Circle min_enclosing_circle(const std::vector<Point>& points) {
  // Incremental (Welzl's move-to-front without shuffling): pieces have few vertices, so the
  // O(n^3) worst case does not matter, and the result is deterministic.
  if (points.empty()) return {};
  auto outside = [](const Circle& c, Point p) { return geometry::distance(c.centre, p) > c.radius * (1 + 1e-12); };
  Circle c{points[0], 0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!outside(c, points[i])) continue;
    c = {points[i], 0};
    for (std::size_t j = 0; j < i; ++j) {
      if (!outside(c, points[j])) continue;
      c = circle_of_two(points[i], points[j]);
      for (std::size_t k = 0; k < j; ++k)
        if (outside(c, points[k])) c = circle_of_three(points[i], points[j], points[k]);
    }
  }
  return c;
}

std::unique_ptr<GuardPlanner> make_cpp_planner() { return std::make_unique<CppPlanner>(); }

}  // namespace vigil::planners
