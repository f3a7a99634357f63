#include "planners/robust/robust.hpp"

#include <algorithm>
#include <cmath>

#include "common/random.hpp"
#include "geometry/visibility/coverage.hpp"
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
    // As our Table 7 procedure moves a perturbed guard that left W (experiments/disturbance,
    // OutsidePolicy::nearest, the default; the paper does not say what it did with such a guard):
    // the ring point stands for such a guard.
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

namespace {

double dist2(Point a, Point b) { return geometry::dot(a - b, a - b); }

// Drops every guard whose robust view the other guards' robust views cover (up to ε_A), as the
// greedy planner prunes with plain views: the guards of the plan were chosen for plain coverage,
// and the added ones often make some of them redundant. Last first, as greedy prunes: the added
// guards (last added, smallest gains, first), then the plan's, last placed first.
// What a removal leaves unseen (at most ε_A) is kept in `residue`; a removal whose leftover would
// join earlier ones into a piece above ε_A is refused, so that the slivers the removals leave
// never add up to an uncovered piece (on dense at d = 4 m three removals' slivers did, 2.7e-6 m²,
// and the final verification failed).
std::vector<Point> prune_robustly(const std::vector<Point>& guards, const std::vector<Region>& views, double tol,
                                  Region residue, std::size_t& pruned, WorkCounters& work) {
  std::vector<geometry::BBox> boxes;
  for (const Region& v : views) boxes.push_back(v.bbox());
  std::vector<bool> alive(guards.size(), true);
  auto no_piece_above_tol = [&](const Region& r) {
    for (const auto& c : r.components())
      if (geometry::area(c) > tol) return false;
    return true;
  };
  for (std::size_t i = guards.size(); i-- > 0;) {
    Region rest = views[i];
    geometry::BBox box = rest.bbox();
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t j = 0; j < guards.size(); ++j)
      if (alive[j] && j != i && boxes[j].overlaps(box)) near.push_back({dist2(guards[j], guards[i]), j});
    std::sort(near.begin(), near.end());
    for (const auto& [d2, j] : near) {
      if (rest.area() <= tol) break;
      if (!boxes[j].overlaps(box)) continue;
      ++work.boolean_ops;
      rest.subtract(views[j]);
      box = rest.bbox();
    }
    if (rest.area() > tol) continue;
    if (!rest.empty()) {
      ++work.boolean_ops;
      Region joined = residue | rest;
      if (!no_piece_above_tol(joined)) continue;
      residue = std::move(joined);
    }
    alive[i] = false, ++pruned;
  }
  std::vector<Point> kept;
  for (std::size_t i = 0; i < guards.size(); ++i)
    if (alive[i]) kept.push_back(guards[i]);
  return kept;
}

}  // namespace

RobustCover cover_robustly(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                           std::span<const Point> guards, const RobustViewOptions& options, double area_tolerance,
                           std::uint64_t seed, bool prune, int max_idle_rounds) {
  RobustCover result;
  result.guards.assign(guards.begin(), guards.end());
  WorkCounters work;
  std::uint64_t queries = 0;
  auto view_of = [&](Point g) {
    ++work.boolean_ops;
    return robust_view(workspace, index, g, options, &queries);
  };
  Region uncovered = workspace.region;
  std::vector<Region> views;  // R(g) of every guard of the result, in its order
  views.reserve(guards.size());
  // One view at a time: each subtraction clips only the tiles of U that the view's box meets.
  for (const Point& g : guards) {
    views.push_back(view_of(g));
    ++work.boolean_ops;
    uncovered.subtract(views.back());
  }
  result.uncovered_before = uncovered.area();
  Region slivers = drop_slivers_by_subtraction(uncovered, area_tolerance);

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
  for (Region& v : cover.views) views.push_back(std::move(v));
  if (prune) {
    auto kept = prune_robustly(result.guards, views, area_tolerance, std::move(slivers), result.pruned, work);
    // The slivers the greedy core dropped while covering are not in the residue: the plain
    // verification at the centre range decides (it is the one plan_guards makes next), and if it
    // disagrees the unpruned set is kept.
    if (result.pruned > 0 &&
        !geometry::verify_coverage(workspace, index, kept, options.centre_range, area_tolerance).complete()) {
      result.prune_fallback = true;
    } else {
      result.guards = std::move(kept);
    }
    if (result.prune_fallback) result.pruned = 0;
  }
  result.stats = work.to_json();
  // The greedy core counts one query per candidate and one per dual sample; the polygons behind
  // the robust views (1 + J per view) are counted apart.
  result.stats["robust_view_polygons"] = queries;
  result.stats["rounds"] = cover.rounds;
  result.stats["candidates"] = cover.candidates;
  return result;
}

}  // namespace vigil::planners
