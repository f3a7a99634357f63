#include "experiments/disturbance/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/visibility/coverage.hpp"

namespace vigil::disturbance {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Point gaussian2(double sigma, Rng& rng) {
  const double x = rng.normal();
  const double y = rng.normal();
  return {sigma * x, sigma * y};
}

}  // namespace

std::optional<PerturbationMode> parse_mode(const std::string& text) {
  if (text == "per_guard") return PerturbationMode::per_guard;
  if (text == "per_solution_bias") return PerturbationMode::per_solution_bias;
  return std::nullopt;
}
std::optional<OutsidePolicy> parse_policy(const std::string& text) {
  if (text == "nearest") return OutsidePolicy::nearest;
  if (text == "sees_nothing") return OutsidePolicy::sees_nothing;
  if (text == "resample") return OutsidePolicy::resample;
  return std::nullopt;
}
const char* to_string(PerturbationMode mode) {
  return mode == PerturbationMode::per_guard ? "per_guard" : "per_solution_bias";
}
const char* to_string(OutsidePolicy policy) {
  switch (policy) {
    case OutsidePolicy::nearest: return "nearest";
    case OutsidePolicy::sees_nothing: return "sees_nothing";
    case OutsidePolicy::resample: return "resample";
  }
  return "nearest";
}

// One guard's error: ε_a (the repetition's common `bias` in per_solution_bias mode) plus ε_r.
static Point guard_error(const PositionSettings& s, Point bias, Rng& rng) {
  const Point accuracy = s.mode == PerturbationMode::per_guard ? gaussian2(s.sigma_a, rng) : bias;
  return accuracy + gaussian2(s.sigma_r, rng);
}

static Point draw_bias(const PositionSettings& s, Rng& rng) {
  return s.mode == PerturbationMode::per_solution_bias ? gaussian2(s.sigma_a, rng) : Point{};
}

std::vector<Point> perturb(std::span<const Point> guards, double sigma_a, double sigma_r, PerturbationMode mode,
                           Rng& rng) {
  const PositionSettings s{sigma_a, sigma_r, 1, mode, OutsidePolicy::nearest};
  const Point bias = draw_bias(s, rng);
  std::vector<Point> moved;
  moved.reserve(guards.size());
  for (const Point g : guards) moved.push_back(g + guard_error(s, bias, rng));
  return moved;
}

// 100 |W ∩ ⋃ visible| / |W|: verify_coverage's covered_fraction of the same exact region
// (geometry::uncovered_region), without the list of uncovered pieces that the report also makes.
// A disturbed plan leaves U in many pieces above the sliver tolerance, and listing them
// (drop_slivers, components) is work whose result nothing here reads.
static double covered_pct(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                          std::span<const Point> guards, const geometry::RangeModel& range) {
  return 100.0 * geometry::covered_fraction(workspace, geometry::uncovered_region(workspace, index, guards, range).area());
}

std::uint64_t repetition_seed(std::uint64_t job_seed, std::uint64_t set, std::uint64_t repetition) {
  return splitmix(splitmix(splitmix(job_seed) ^ (set + 1)) ^ (repetition + 1));
}

RepetitionResult perturbed_coverage(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                                    std::span<const Point> guards, const geometry::RangeModel& range,
                                    const PositionSettings& settings, Rng& rng) {
  RepetitionResult result;
  // The same draws as perturb(): bias first, then each guard in order; resampling continues
  // the stream, so a repetition is a function of its seed alone.
  const Point bias = draw_bias(settings, rng);
  std::vector<Point> moved;
  moved.reserve(guards.size());
  for (const Point g : guards) moved.push_back(g + guard_error(settings, bias, rng));
  std::vector<Point> kept;
  kept.reserve(moved.size());
  for (std::size_t i = 0; i < moved.size(); ++i) {
    if (index.contains(moved[i])) {
      kept.push_back(moved[i]);
      continue;
    }
    ++result.outside_w;
    if (settings.outside == OutsidePolicy::sees_nothing) {
      ++result.dropped;
      continue;
    }
    if (settings.outside == OutsidePolicy::resample) {
      std::optional<Point> inside;
      for (int attempt = 0; attempt < kMaxResamples && !inside; ++attempt) {
        const Point candidate = guards[i] + guard_error(settings, bias, rng);  // the bias stays
        if (index.contains(candidate))
          inside = candidate;
        else
          ++result.outside_w;
      }
      if (inside) {
        kept.push_back(*inside);
        continue;
      }
    }
    kept.push_back(nearest_point_in(workspace, index, moved[i]));
    ++result.moved_into_w;
  }
  result.coverage_pct = covered_pct(workspace, index, kept, range);
  return result;
}

PositionResult position_disturbance(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                                    std::span<const Point> guards, const geometry::RangeModel& range,
                                    const PositionSettings& settings, std::uint64_t job_seed, std::uint64_t set) {
  PositionResult result;
  result.settings = settings;
  double sum = 0;
  for (int r = 0; r < settings.repetitions; ++r) {
    Rng rng(repetition_seed(job_seed, set, static_cast<std::uint64_t>(r)));
    const auto rep = perturbed_coverage(workspace, index, guards, range, settings, rng);
    result.coverage_pct.push_back(rep.coverage_pct);
    result.outside_w += rep.outside_w;
    result.moved_into_w += rep.moved_into_w;
    result.dropped += rep.dropped;
    sum += rep.coverage_pct;
  }
  const auto n = static_cast<double>(result.coverage_pct.size());
  if (n > 0) {
    result.coverage_pct_mean = sum / n;
    double ss = 0, lo = result.coverage_pct.front();
    for (const double c : result.coverage_pct) {
      ss += (c - result.coverage_pct_mean) * (c - result.coverage_pct_mean);
      lo = std::min(lo, c);
    }
    result.coverage_pct_sd = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    result.coverage_pct_min = lo;
  }
  return result;
}

RangeResult range_reduction(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                            std::span<const Point> guards, const geometry::RangeModel& range, double fraction) {
  if (!(fraction > 0) || !std::isfinite(fraction)) throw std::invalid_argument("range fraction must be positive");
  geometry::RangeModel reduced = range;
  reduced.range = range.range * fraction;
  return {fraction, reduced.range, covered_pct(workspace, index, guards, reduced)};
}

}  // namespace vigil::disturbance
