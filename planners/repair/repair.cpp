#include "planners/repair/repair.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "common/random.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/greedy/greedy.hpp"
#include "planners/region_tools.hpp"

namespace vigil::planners {

namespace {

using geometry::Region;

// The nearest point of W's boundary to p, in floating point (the foot of the perpendicular on the
// nearest wall), then moved into the closed W by VisibilityIndex::snap_into, which accepts points
// within 1 nm of W: the foot is exact up to rounding, so it lies within that distance.
std::optional<Point> nearest_point_of(const geometry::Workspace& w, const geometry::VisibilityIndex& index, Point p) {
  double best = std::numeric_limits<double>::infinity();
  Point foot = p;
  auto visit = [&](const geometry::Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point a = ring[i], b = ring[(i + 1) % ring.size()];
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const Point q{a.x + t * dx, a.y + t * dy};
      const double d = std::hypot(q.x - p.x, q.y - p.y);
      if (d < best) best = d, foot = q;
    }
  };
  for (const auto& polygon : w.polygons) {
    visit(polygon.outer);
    for (const auto& hole : polygon.holes) visit(hole);
  }
  if (auto snapped = index.snap_into(foot)) return snapped;
  return index.nudge_into(foot);
}

}  // namespace

nlohmann::json RawCoverage::to_json() const {
  return {{"guards_outside", guards_outside},
          {"workspace_area", workspace_area},
          {"uncovered_area", uncovered_area},
          {"covered_fraction", covered_fraction},
          {"uncovered_pieces", uncovered_pieces},
          {"complete", complete()}};
}

RawCoverage raw_coverage(const geometry::Workspace& raw, const geometry::VisibilityIndex& raw_index,
                         std::span<const Point> guards, const geometry::RangeModel& range, double area_tolerance,
                         geometry::CoverageMemo* memo) {
  RawCoverage result;
  std::vector<Point> inside;
  for (const Point& g : guards)
    if (raw_index.contains(g))
      inside.push_back(g);
    else
      ++result.guards_outside;
  const auto report = memo ? memo->verify(raw, raw_index, inside, range, area_tolerance)
                           : geometry::verify_coverage(raw, raw_index, inside, range, area_tolerance);
  result.workspace_area = report.workspace_area;
  result.uncovered_area = report.uncovered_area;
  result.covered_fraction = report.covered_fraction;
  result.uncovered_pieces = report.uncovered_pieces.size();
  return result;
}

Repair repair_coverage(const geometry::Workspace& raw, const geometry::VisibilityIndex& raw_index,
                       std::span<const Point> guards, const geometry::RangeModel& range, std::uint64_t seed,
                       double area_tolerance, geometry::CoverageMemo* memo) {
  Repair repair;
  std::size_t dropped = 0;
  std::vector<Point> inside, moved;  // the guards the raw-map check counted, and the moved ones
  for (const Point& g : guards) {
    if (raw_index.contains(g)) {
      repair.guards.push_back(g);
      inside.push_back(g);
      continue;
    }
    if (const auto to = nearest_point_of(raw, raw_index, g)) {
      repair.guards.push_back(*to);
      moved.push_back(*to);
      ++repair.moved;
      repair.max_move = std::max(repair.max_move, std::hypot(to->x - g.x, to->y - g.y));
    } else {
      ++dropped;  // no point of W found next to it; what it would have seen is covered below
    }
  }

  WorkCounters work;
  // W minus the views of the (moved) guards, grown from the raw-map check's region: W minus the
  // views of the guards inside the raw W (raw_coverage's guards in the same order, so the memo's
  // region), then minus the views of the moved guards (geometry::subtract_views). That is one
  // union of all views instead of a second one with a dozen guards changed, which was a quarter
  // of CPP's process on rus06 at d = 20 (issue 11 §1).
  work.visibility_queries += repair.guards.size();
  ++work.boolean_ops;
  Region unseen = memo ? memo->uncovered(raw, raw_index, inside, range)
                       : geometry::uncovered_region(raw, raw_index, inside, range);
  unseen = geometry::subtract_views(std::move(unseen), raw_index, moved, range);
  repair.uncovered_before = unseen.area();
  Region uncovered = unseen;
  drop_slivers_by_subtraction(uncovered, area_tolerance);

  GreedyCover cover;
  if (uncovered.area() > area_tolerance) {
    // Its own stream, derived from the job's seed, so that a repaired plan is as reproducible as
    // the plan; the constant only separates it from the planner's stream of the same seed.
    Rng rng(seed ^ 0x5265706169725f31ULL);
    GreedyOptions options;
    options.area_tolerance = area_tolerance;
    options.name = "repair";
    cover = cover_greedily(raw_index, range, std::move(uncovered), options, rng, work);
  }
  repair.added = cover.guards.size();
  repair.guards.insert(repair.guards.end(), cover.guards.begin(), cover.guards.end());

  // The final exact check of the set returned: the region above minus the added guards' views
  // (the same set as W minus the union of all, up to the grid rounding of each step's new points;
  // SubtractViews in tests/planners_reuse_test.cpp compares the two).
  const auto check =
      geometry::coverage_report(raw, geometry::subtract_views(std::move(unseen), raw_index, cover.guards, range), area_tolerance);
  repair.stats = work.to_json();
  repair.stats["rounds"] = cover.rounds;
  repair.stats["candidates"] = cover.candidates;
  repair.stats["dropped"] = dropped;
  if (!check.complete())
    throw PlannerError("repair: " + std::to_string(check.uncovered_area) + " m^2 of the raw workspace still unseen",
                       repair.stats);
  repair.coverage.workspace_area = check.workspace_area;  // every guard lies in the raw W by now
  repair.coverage.uncovered_area = check.uncovered_area;
  repair.coverage.covered_fraction = check.covered_fraction;
  return repair;
}

}  // namespace vigil::planners
