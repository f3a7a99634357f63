#include "geometry/visibility/coverage.hpp"

#include <stdexcept>
#include <string>

namespace vigil::geometry {

CoverageReport verify_coverage(const Workspace& workspace, const VisibilityIndex& index,
                               std::span<const Point> guards, const RangeModel& range,
                               double sliver_tolerance) {
  std::vector<Ring> regions;
  regions.reserve(guards.size());
  for (std::size_t g = 0; g < guards.size(); ++g) {
    if (!index.contains(guards[g]))
      throw std::invalid_argument("guard " + std::to_string(g) + " at (" + std::to_string(guards[g].x) + ", " +
                                  std::to_string(guards[g].y) + ") lies outside the workspace");
    regions.push_back(index.visible(guards[g], range));
  }
  Region uncovered = workspace.region;
  uncovered.subtract(Region::union_of(regions));
  CoverageReport report;
  report.workspace_area = workspace.area;
  report.uncovered_area = uncovered.area();
  report.covered_fraction = workspace.area > 0 ? 1.0 - report.uncovered_area / workspace.area : 1.0;
  report.uncovered_pieces = uncovered.drop_slivers(sliver_tolerance).components();
  return report;
}

}  // namespace vigil::geometry
