// Placement robust to occlusion (issue 12 §4, not in the paper): after a plan, each guard's view is
// replaced by what it sees from every point of a ring around it (its robust view), and guards are
// added greedily until those robust views cover W, so that moving any guard onto its ring loses nothing.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/region/region.hpp"
#include "geometry/visibility/range_model.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::planners {

using geometry::Point;

struct RobustViewOptions {
  int views = 8;        // J, the ring's points; u_j = (cos 2πj/J, sin 2πj/J)
  double radius = 0;    // r (m), the ring's radius
  geometry::RangeModel centre_range;  // the range g itself is taken at (the planned d')
  geometry::RangeModel ring_range;    // the range each ring point is taken at (d or d')
};

// The J ring points of g: g + r u_j, each outside W replaced by the nearest point of W
// (geometry::nearest_point_in, Table 7's "nearest" policy), in the order j = 0 .. J-1.
std::vector<Point> ring_points(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index, Point g,
                               int views, double radius);

// R(g) = V(g, centre_range) ∩ ⋂_j V(p_j, ring_range) over g's ring points p_j (g in W): the part
// of W that a guard standing at g or at any one of its ring points sees. `queries` counts the
// visibility polygons computed.
geometry::Region robust_view(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index, Point g,
                             const RobustViewOptions& options, std::uint64_t* queries = nullptr);

struct RobustCover {
  std::vector<Point> guards;     // the given guards in order, then the added ones (less the pruned)
  std::size_t added = 0;         // guards added so that the robust views cover W
  std::size_t pruned = 0;        // guards (given or added) dropped afterwards: their robust view
                                 // the others' robust views cover
  bool prune_fallback = false;   // the pruned set failed the plain verification: not pruned
  double uncovered_before = 0;   // |U_R| in m^2: W minus the union of the given guards' robust views
  // What the added guards left when the greedy core stopped for want of a candidate whose robust
  // view meets it (`stopped`), else 0 (slivers of at most ε_A each, dropped, are not counted).
  double uncovered_after = 0;
  bool stopped = false;
  // The greedy core's visibility queries and Boolean operations, rounds, candidates, and the
  // visibility polygons computed for robust views (robust_view_polygons).
  nlohmann::json stats;
};
// U_R = W minus the union of R(g) over `guards` (points of W), then covered by the greedy set
// cover over dual samples (planners/greedy, the raw-map repair's defaults: 20 samples per round,
// 10 candidates each), each candidate scored and subtracted with its own robust view; its own
// random stream from `seed`. Stops after `max_idle_rounds` rounds in a row that placed no guard.
// With `prune`, then drops every guard whose robust view the other guards' robust views cover
// (what each removal leaves, at most ε_A, never joins earlier leftovers into a larger piece), and
// keeps the unpruned set if the pruned one fails geometry::verify_coverage at centre_range.
// Guarantee: every point of W outside `uncovered_after` is seen by some guard of the result from
// wherever that guard stands among its centre and its J ring points, each guard independently.
RobustCover cover_robustly(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                           std::span<const Point> guards, const RobustViewOptions& options, double area_tolerance,
                           std::uint64_t seed, bool prune = true, int max_idle_rounds = 5);

}  // namespace vigil::planners
