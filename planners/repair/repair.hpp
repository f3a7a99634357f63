// A plan made in the filtered workspace, checked and repaired in the raw one (issue 10 §1). The
// paper plans after its polygon filter (r = 5 cm, Algorithm 1), which bounds the detour, not the
// displacement: the filtered W can drop real free space and add real obstacle. These functions
// measure a guard set in the raw W (the map as given, shrunk by the robot radius only) and cover
// what it leaves unseen with extra guards, so that the plan holds in the map the user gave.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/coverage.hpp"
#include "geometry/visibility/range_model.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::planners {

using geometry::Point;

// Coverage of the raw W by the guards' visibility computed in the raw W. Guards that lie outside
// the raw W (in real obstacle the filter turned into free space) see nothing there and are counted.
struct RawCoverage {
  std::size_t guards_outside = 0;
  double workspace_area = 0;
  double uncovered_area = 0;  // slivers included, as geometry::verify_coverage counts it
  double covered_fraction = 0;
  std::size_t uncovered_pieces = 0;  // components above ε_A
  bool complete() const { return uncovered_pieces == 0 && guards_outside == 0; }
  nlohmann::json to_json() const;
};
// With `memo`, the union is remembered for repair_coverage (the same memo), which starts from it.
RawCoverage raw_coverage(const geometry::Workspace& raw, const geometry::VisibilityIndex& raw_index,
                         std::span<const Point> guards, const geometry::RangeModel& range,
                         double area_tolerance = geometry::kDefaultAreaTolerance,
                         geometry::CoverageMemo* memo = nullptr);

struct Repair {
  std::vector<Point> guards;  // the repaired set: the moved originals in order, then the added ones
  std::size_t moved = 0;      // originals outside the raw W, moved to its nearest point
  double max_move = 0;        // the longest such move (m)
  std::size_t added = 0;      // guards_repair: chosen greedily to see what the originals leave unseen
  double uncovered_before = 0;  // m² of the raw W the (moved) originals leave unseen
  nlohmann::json stats;       // the greedy core's work counters and rounds
  RawCoverage coverage;       // the repaired set's coverage of the raw W (the final verification)
};
// Moves every guard outside the raw W to the nearest point of its boundary, then covers what is
// still unseen of the raw W by the greedy set cover over dual samples (planners/greedy; its
// defaults: 20 samples per round, 10 candidates each), seeded from `seed`. The result is verified
// exactly in the raw W: W minus the views of the guards inside it (raw_coverage's region, from
// `memo` when given), minus those of the moved and then of the added guards
// (geometry::subtract_views), so that the job unites all views in the raw W once; a failure there
// throws PlannerError. The stats count the views and operations the result rests on, whether or
// not the memo answered.
Repair repair_coverage(const geometry::Workspace& raw, const geometry::VisibilityIndex& raw_index,
                       std::span<const Point> guards, const geometry::RangeModel& range, std::uint64_t seed,
                       double area_tolerance = geometry::kDefaultAreaTolerance,
                       geometry::CoverageMemo* memo = nullptr);

}  // namespace vigil::planners
