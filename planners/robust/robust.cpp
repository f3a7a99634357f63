#include "planners/robust/robust.hpp"

#include <cmath>

#include "common/random.hpp"
#include "geometry/visibility/nearest_point.hpp"
#include "planners/greedy/greedy.hpp"
#include "planners/guard_planner.hpp"
#include "planners/region_tools.hpp"

namespace vigil::planners {

using geometry::Region;

std::vector<Point> ring_points(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index, Point g,
                               int views, double radius) {
  std::vector<Point> ring;
  ring.reserve(static_cast<std::size_t>(std::max(views, 0)));
  for (int j = 0; j < views; ++j) {
    const double angle = 2.0 * M_PI * j / views;
    // Table 7's procedure: "a perturbed guard outside W is replaced by the nearest point of W"
    // (experiments/disturbance, OutsidePolicy::nearest); the ring point stands for such a guard.
    ring.push_back(geometry::nearest_point_in(workspace, index,
                                              {g.x + radius * std::cos(angle), g.y + radius * std::sin(angle)}));
  }
  return ring;
}

Region robust_view(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index, Point g,
                   const RobustViewOptions& options, std::uint64_t* queries) {
  Region view = Region::from_ring(index.visible(g, options.centre_range));
  std::uint64_t count = 1;
  for (const Point& p : ring_points(workspace, index, g, options.views, options.radius)) {
    if (view.empty()) break;
    ++count;
    view.intersect(Region::from_ring(index.visible(p, options.ring_range)));
  }
  if (queries) *queries += count;
  return view;
}

RobustCover cover_robustly(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                           std::span<const Point> guards, const RobustViewOptions& options, double area_tolerance,
                           std::uint64_t seed, int max_idle_rounds) {
  RobustCover result;
  result.guards.assign(guards.begin(), guards.end());
  WorkCounters work;
  std::uint64_t queries = 0;
  auto view_of = [&](Point g) {
    ++work.boolean_ops;
    return robust_view(workspace, index, g, options, &queries);
  };
  Region uncovered = workspace.region;
  // One view at a time: each subtraction clips only the tiles of U that the view's box meets.
  for (const Point& g : guards) {
    ++work.boolean_ops;
    uncovered.subtract(view_of(g));
  }
  result.uncovered_before = uncovered.area();
  drop_slivers_by_subtraction(uncovered, area_tolerance);

  GreedyCover cover;
  if (uncovered.area() > area_tolerance) {
    // Its own stream, derived from the job's seed (as the repair's), so that a robust plan is as
    // reproducible as the plan; the constant only separates it from the planner's stream.
    Rng rng(seed ^ 0x526f627573745f31ULL);
    GreedyOptions greedy;
    greedy.area_tolerance = area_tolerance;
    greedy.name = "robust";
    greedy.view = view_of;
    greedy.max_idle_rounds = max_idle_rounds;
    cover = cover_greedily(index, options.centre_range, std::move(uncovered), greedy, rng, work);
  }
  result.added = cover.guards.size();
  result.stopped = cover.stopped_idle;
  result.uncovered_after = cover.stopped_idle ? cover.left.area() : 0.0;
  result.guards.insert(result.guards.end(), cover.guards.begin(), cover.guards.end());
  result.stats = work.to_json();
  // The greedy core counts one query per candidate and one per dual sample; the polygons behind
  // the robust views (1 + J per view) are counted apart.
  result.stats["robust_view_polygons"] = queries;
  result.stats["rounds"] = cover.rounds;
  result.stats["candidates"] = cover.candidates;
  return result;
}

}  // namespace vigil::planners
