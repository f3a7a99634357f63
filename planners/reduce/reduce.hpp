// Part IV guard reduction reduce(W, d, G) (ALGORITHMS.md §6.8), a post-processing step for any
// guard set: pair mutually d-visible guards greedily by distance and replace each pair by its
// midpoint, by one of the two, or keep both (cases (a)-(d)), never losing coverage.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/kernel.hpp"
#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/coverage.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::planners {

struct ReduceOptions {
  double area_tolerance = geometry::kDefaultAreaTolerance;  // "= ∅" means area <= this
  // Not in the paper (§6.8 [ambiguity]): rule (0) drops both guards of a pair whose P_s ∪ P'_s is
  // empty, instead of keeping the midpoint that case (a) would add.
  bool rule0 = false;
  // Not in the paper: repeat the pass until the count stops falling, at most this many passes.
  int passes = 1;
  // What U is when a pair is judged (§4.3, step 4; ALGORITHMS.md §6.8 step 4):
  //  kUnpaired - the literal step 4: "Compute coverage of guards, which are not in the selected
  //              pairs, the uncovered free space is denoted as U", updated by each pair's case.
  //  kOthers   - the sentence before the procedure: "A difference between guards coverage can be
  //              covered by other guards, so only particular not covered part of the free space
  //              can be considered": U is W minus what every other *current* guard sees (the
  //              unpaired ones, the kept guards of pairs already judged and both guards of every
  //              pair not judged yet).
  enum class Uncovered { kUnpaired, kOthers };
  Uncovered uncovered = Uncovered::kUnpaired;
  // The job's remembered verifications: Part IV's own check of the set it returns is then the
  // final check's too (plan_guards passes its memo). Null: checked without it.
  geometry::CoverageMemo* coverage_memo = nullptr;
};

// "unpaired" / "others" (the reduce_uncovered parameter); throws std::invalid_argument otherwise.
ReduceOptions::Uncovered parse_reduce_uncovered(const std::string& name);

struct ReduceResult {
  std::vector<geometry::Point> guards;
  nlohmann::json stats;  // pairs, cases a-d (and 0), guards before/after, per pass; timing_s
};

// True when the segment pq lies in W (closed): q lies in or on p's unlimited visibility polygon.
bool segment_in_workspace(const geometry::VisibilityIndex& index, geometry::Point p, geometry::Point q);

ReduceResult reduce_guards(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                           const geometry::RangeModel& range, std::vector<geometry::Point> guards,
                           const ReduceOptions& options = {});

}  // namespace vigil::planners
