// Coverage verification, the project's source of truth (ALGORITHMS.md §1): which part of W a
// guard set leaves unseen under the range model. The union of the guards' visibility regions is
// subtracted from W exactly on the region grid; pieces no larger than the sliver tolerance are
// counted in the area but not reported as uncovered pieces.
#pragma once

#include <span>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::geometry {

struct CoverageReport {
  double workspace_area = 0;
  double uncovered_area = 0;    // exact area of W minus the union, slivers included
  double covered_fraction = 0;  // 1 - uncovered_area / workspace_area
  std::vector<PolygonWithHoles> uncovered_pieces;  // components larger than the tolerance
  bool complete() const { return uncovered_pieces.empty(); }
};

// Throws std::invalid_argument naming the guard when a guard lies outside W.
CoverageReport verify_coverage(const Workspace& workspace, const VisibilityIndex& index,
                               std::span<const Point> guards, const RangeModel& range,
                               double sliver_tolerance = kDefaultAreaTolerance);

}  // namespace vigil::geometry
