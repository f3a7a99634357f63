// Coverage verification, the project's source of truth (ALGORITHMS.md §1): which part of W a
// guard set leaves unseen under the range model. The union of the guards' visibility regions is
// subtracted from W exactly on the region grid; pieces no larger than the sliver tolerance are
// counted in the area but not reported as uncovered pieces.
#pragma once

#include <span>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/region/region.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::geometry {

struct CoverageReport {
  double workspace_area = 0;
  double uncovered_area = 0;    // exact area of W minus the union, slivers included
  double covered_fraction = 0;  // 1 - uncovered_area / workspace_area
  std::vector<PolygonWithHoles> uncovered_pieces;  // components larger than the tolerance
  bool complete() const { return uncovered_pieces.empty(); }
};

// The covered part of W that a report states, 1 - uncovered_area / |W| (1 for a W of no area):
// the one formula for every fraction of coverage (reports, the disturbance experiments).
double covered_fraction(const Workspace& workspace, double uncovered_area);

// Throws std::invalid_argument naming the guard when a guard lies outside W.
CoverageReport verify_coverage(const Workspace& workspace, const VisibilityIndex& index,
                               std::span<const Point> guards, const RangeModel& range,
                               double sliver_tolerance = kDefaultAreaTolerance);

// W minus the union of the guards' visibility regions, before any sliver drop: the region that
// verify_coverage measures (the same operations, so the same region to the last grid unit).
// Throws std::invalid_argument naming the guard when a guard lies outside W.
Region uncovered_region(const Workspace& workspace, const VisibilityIndex& index, std::span<const Point> guards,
                        const RangeModel& range);

// `uncovered` minus the union of the guards' visibility regions: uncovered_region(W, index, A ++ B)
// grown from uncovered_region(W, index, A) by the guards B, for a caller that adds a few guards to
// a thousand (the raw-map repair: 1-13 moved and 0-50 added guards, where a second union of all
// views was half of CPP's process, issue 11 §1). The same set; each step rounds its own new
// intersection points to the grid, so the region equals uncovered_region's up to that rounding
// (areas agree to ~1e-11 m^2, far below any ε_A). Throws as uncovered_region does.
Region subtract_views(Region uncovered, const VisibilityIndex& index, std::span<const Point> guards,
                      const RangeModel& range);

// The report verify_coverage makes of an uncovered region of `workspace` (its area, and the
// components above the sliver tolerance as the uncovered pieces).
CoverageReport coverage_report(const Workspace& workspace, Region uncovered,
                               double sliver_tolerance = kDefaultAreaTolerance);

// The verifications of one job, remembered (issue 11 §1): a job checks the same guard set more
// than once (BP's sliver check or Part IV's, then plan_guards' final check; the raw-map check,
// then the repair's union of the same guards, then its final check when it added and moved
// nothing), and each check unites a thousand views. A result is reused only when everything it
// depends on is the same: the workspace and index objects (by address: the memo must not outlive
// them), the range model, the guards in order and, for a report, the tolerance; anything else is
// computed. It keeps the last few guard sets.
class CoverageMemo {
 public:
  CoverageReport verify(const Workspace& workspace, const VisibilityIndex& index, std::span<const Point> guards,
                        const RangeModel& range, double sliver_tolerance = kDefaultAreaTolerance);
  const Region& uncovered(const Workspace& workspace, const VisibilityIndex& index, std::span<const Point> guards,
                          const RangeModel& range);
  std::size_t reused() const { return reused_; }      // answers given from a remembered union
  std::size_t computed() const { return computed_; }  // unions computed

 private:
  struct Entry {
    const Workspace* workspace = nullptr;
    const VisibilityIndex* index = nullptr;
    RangeModel range;
    std::vector<Point> guards;
    Region uncovered;
    std::vector<std::pair<double, CoverageReport>> reports;  // by tolerance
  };
  Entry& entry(const Workspace& workspace, const VisibilityIndex& index, std::span<const Point> guards,
               const RangeModel& range);
  static constexpr std::size_t kEntries = 4;
  std::vector<Entry> entries_;  // oldest first
  std::size_t reused_ = 0, computed_ = 0;
};

}  // namespace vigil::geometry
