#include "geometry/visibility/coverage.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vigil::geometry {

namespace {

// visible(W, d, g) for each guard, in order; a guard outside W is an input error naming it.
std::vector<Ring> views_of(const VisibilityIndex& index, std::span<const Point> guards, const RangeModel& range) {
  std::vector<Ring> regions;
  regions.reserve(guards.size());
  for (std::size_t g = 0; g < guards.size(); ++g) {
    if (!index.contains(guards[g]))
      throw std::invalid_argument("guard " + std::to_string(g) + " at (" + std::to_string(guards[g].x) + ", " +
                                  std::to_string(guards[g].y) + ") lies outside the workspace");
    regions.push_back(index.visible(guards[g], range));
  }
  return regions;
}

}  // namespace

double covered_fraction(const Workspace& workspace, double uncovered_area) {
  return workspace.area > 0 ? 1.0 - uncovered_area / workspace.area : 1.0;
}

CoverageReport coverage_report(const Workspace& workspace, Region uncovered, double sliver_tolerance) {
  CoverageReport report;
  report.workspace_area = workspace.area;
  report.uncovered_area = uncovered.area();
  report.covered_fraction = covered_fraction(workspace, report.uncovered_area);
  // The components above the tolerance; none when a bound on the areas proves it (the usual
  // answer for a complete plan, whose U is slivers: their components were 2-3 % of a BP job per
  // check), the same empty list that dropping the slivers would leave.
  if (!uncovered.components_at_most(sliver_tolerance))
    report.uncovered_pieces = uncovered.drop_slivers(sliver_tolerance).components();
  return report;
}

Region subtract_views(Region uncovered, const VisibilityIndex& index, std::span<const Point> guards,
                      const RangeModel& range) {
  if (guards.empty()) return uncovered;
  uncovered.subtract(Region::union_of(views_of(index, guards, range)));
  return uncovered;
}

Region uncovered_region(const Workspace& workspace, const VisibilityIndex& index, std::span<const Point> guards,
                        const RangeModel& range) {
  return subtract_views(workspace.region, index, guards, range);
}

CoverageReport verify_coverage(const Workspace& workspace, const VisibilityIndex& index,
                               std::span<const Point> guards, const RangeModel& range,
                               double sliver_tolerance) {
  return coverage_report(workspace, uncovered_region(workspace, index, guards, range), sliver_tolerance);
}

CoverageMemo::Entry& CoverageMemo::entry(const Workspace& workspace, const VisibilityIndex& index,
                                         std::span<const Point> guards, const RangeModel& range) {
  for (Entry& e : entries_)
    if (e.workspace == &workspace && e.index == &index && e.range.range == range.range &&
        e.range.disk_vertices == range.disk_vertices && std::equal(e.guards.begin(), e.guards.end(), guards.begin(), guards.end())) {
      ++reused_;
      return e;
    }
  Entry fresh{&workspace, &index, range, {guards.begin(), guards.end()}, uncovered_region(workspace, index, guards, range), {}};
  ++computed_;
  if (entries_.size() == kEntries) entries_.erase(entries_.begin());
  entries_.push_back(std::move(fresh));
  return entries_.back();
}

const Region& CoverageMemo::uncovered(const Workspace& workspace, const VisibilityIndex& index,
                                      std::span<const Point> guards, const RangeModel& range) {
  return entry(workspace, index, guards, range).uncovered;
}

CoverageReport CoverageMemo::verify(const Workspace& workspace, const VisibilityIndex& index,
                                    std::span<const Point> guards, const RangeModel& range, double sliver_tolerance) {
  Entry& e = entry(workspace, index, guards, range);
  for (const auto& [tolerance, report] : e.reports)
    if (tolerance == sliver_tolerance) return report;
  e.reports.emplace_back(sliver_tolerance, coverage_report(workspace, e.uncovered, sliver_tolerance));
  return e.reports.back().second;
}

}  // namespace vigil::geometry
