// The disturbance experiments of ALGORITHMS.md §8 on one finished solution: how much of W the
// guards still see when the robot stands somewhere near each guard (§8.1, localization error) or
// when the sensor sees less far than planned (§8.2, range reduction). Coverage is always exact
// (geometry::verify_coverage), never sampled.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/nearest_point.hpp"
#include "geometry/visibility/range_model.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::disturbance {

using geometry::Point;

// §8.1 [ambiguity] per-guard or per-solution draw of the accuracy step.
enum class PerturbationMode {
  per_guard,          // ε_a and ε_r independently for every guard (the literal reading, default)
  per_solution_bias,  // ε_a once per repetition for all guards (a common bias), ε_r per guard
};
// §8.1 [ambiguity] a perturbed guard outside W.
enum class OutsidePolicy {
  nearest,       // replace it by the nearest point of W (default)
  sees_nothing,  // the guard contributes no coverage
  resample,      // redraw that guard's perturbation (up to kMaxResamples, then nearest)
};
inline constexpr int kMaxResamples = 100;

std::optional<PerturbationMode> parse_mode(const std::string& text);
std::optional<OutsidePolicy> parse_policy(const std::string& text);
const char* to_string(PerturbationMode mode);
const char* to_string(OutsidePolicy policy);

struct PositionSettings {
  double sigma_a = 0, sigma_r = 0;  // metres, per-axis standard deviations
  int repetitions = 20;
  PerturbationMode mode = PerturbationMode::per_guard;
  OutsidePolicy outside = OutsidePolicy::nearest;
};

// The nearest point of W to p (geometry/visibility/nearest_point.hpp, where robust placement
// uses it too): a perturbed guard outside W goes there under OutsidePolicy::nearest.
using geometry::nearest_point_in;

// One repetition's guard positions after the two-step Gaussian of §8.1, before any out-of-W
// handling: g + ε_a + ε_r.
std::vector<Point> perturb(std::span<const Point> guards, double sigma_a, double sigma_r, PerturbationMode mode, Rng& rng);

struct RepetitionResult {
  double coverage_pct = 0;   // 100 |W ∩ ⋃ visible| / |W|
  int outside_w = 0;         // perturbed positions that fell outside W (resample: every draw)
  int moved_into_w = 0;      // guards replaced by the nearest point of W
  int dropped = 0;           // guards that saw nothing (sees_nothing)
};

struct PositionResult {
  PositionSettings settings;
  std::vector<double> coverage_pct;  // one per repetition
  double coverage_pct_mean = 0, coverage_pct_sd = 0, coverage_pct_min = 0;  // sd: sample (n - 1)
  int outside_w = 0, moved_into_w = 0, dropped = 0;                          // summed over repetitions
};

// The seed of repetition `repetition` of disturbance set `set` for a job seeded `job_seed`: the
// same triple always draws the same perturbations, whatever ran before.
std::uint64_t repetition_seed(std::uint64_t job_seed, std::uint64_t set, std::uint64_t repetition);

RepetitionResult perturbed_coverage(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                                    std::span<const Point> guards, const geometry::RangeModel& range,
                                    const PositionSettings& settings, Rng& rng);

// §8.1: `settings.repetitions` repetitions, repetition i drawn from repetition_seed(job_seed, set, i).
PositionResult position_disturbance(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                                    std::span<const Point> guards, const geometry::RangeModel& range,
                                    const PositionSettings& settings, std::uint64_t job_seed, std::uint64_t set);

struct RangeResult {
  double fraction = 1, range = 0, coverage_pct = 0;
};
// §8.2: coverage of W by the unchanged guards with the k-gon rebuilt at radius f·d.
RangeResult range_reduction(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                            std::span<const Point> guards, const geometry::RangeModel& range, double fraction);

}  // namespace vigil::disturbance
