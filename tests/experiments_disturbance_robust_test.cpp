// Robust placement (issue 12 §4, planners/registry.hpp robust_range): a plan made with
// robust_sigma at the shrunk range d' keeps >= 99.99 % coverage under Table 7's position
// disturbance (sigma_a = 14 cm, sigma_r = 8 cm, 20 repetitions, fixed seed), measured twice: by
// the exact disturbance code (experiments/disturbance) and by the independent oracle
// (tests/coverage_oracle.hpp: its own point sampling and segment-in-W test) on the same perturbed
// positions. The unshrunk plan on the same map loses more (the control that the measure can fail).
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/disturbance/disturbance.hpp"
#include "experiments/pipeline/pipeline.hpp"
#include "planners/registry.hpp"
#include "tests/coverage_oracle.hpp"
#include "tests/oracle_parts.hpp"

namespace vigil {
namespace {

constexpr double kSigmaA = 0.14, kSigmaR = 0.08;           // Table 7, first setting (metres)
const double kSigma = std::hypot(kSigmaA, kSigmaR);        // both steps combined, per axis
constexpr int kRepetitions = 20;                           // Table 7's procedure
constexpr std::uint64_t kSeed = 1;                         // the job seed of the draws
constexpr std::size_t kOracleSamples = 4000;               // per repetition

struct Measured {
  std::size_t guards = 0;
  double exact_pct = 0;   // mean over repetitions, exact (experiments/disturbance)
  double oracle_pct = 0;  // mean over repetitions, the oracle's sampled estimate
};

// Table 7's procedure on a plan made with `params`, at the nominal range d.
Measured disturbed(const experiments::Environment& env, const oracle::CoverageOracle& o, double d,
                   const nlohmann::json& params) {
  const geometry::RangeModel range{d, 24};
  const auto plan = planners::plan_guards("bp", {env.workspace, *env.index, range, params, 1});
  Measured m;
  m.guards = plan.placement.guards.size();
  const disturbance::PositionSettings settings{kSigmaA, kSigmaR, kRepetitions, disturbance::PerturbationMode::per_guard,
                                               disturbance::OutsidePolicy::nearest};
  m.exact_pct = disturbance::position_disturbance(env.workspace, *env.index, plan.placement.guards, range, settings, kSeed, 0)
                    .coverage_pct_mean;
  // The oracle on the same draws: perturbed_coverage draws exactly as perturb() does, from the
  // same repetition seeds, and moves a guard outside W to its nearest point of W.
  std::size_t seen = 0, samples = 0;
  for (int r = 0; r < kRepetitions; ++r) {
    Rng rng(disturbance::repetition_seed(kSeed, 0, static_cast<std::uint64_t>(r)));
    auto moved = disturbance::perturb(plan.placement.guards, kSigmaA, kSigmaR, disturbance::PerturbationMode::per_guard, rng);
    std::vector<oracle::P> guards;
    for (auto& g : moved) {
      g = disturbance::nearest_point_in(env.workspace, *env.index, g);
      guards.push_back({g.x, g.y});
    }
    const auto report = o.check(guards, {d, 24}, kOracleSamples, 100 + static_cast<std::uint64_t>(r));
    samples += report.samples;
    seen += report.samples - report.unseen.size();
  }
  m.oracle_pct = 100.0 * static_cast<double>(seen) / static_cast<double>(samples);
  return m;
}

TEST(RobustPlacement, ShrunkRangeIsRecordedAndVerifiedExactly) {
  const geometry::RangeModel range{3.0, 24};
  const double planned = planners::robust_range(range, kSigma, planners::kRobustK);
  EXPECT_NEAR(planned, 3.0 - planners::kRobustK * kSigma / std::cos(M_PI / 24), 1e-12);
  EXPECT_EQ(planners::robust_range(range, 0.0, 3.0), 3.0);  // off
  EXPECT_TRUE(std::isinf(planners::robust_range({}, kSigma, 3.0)));  // d = inf stays inf
  EXPECT_THROW(planners::robust_range({0.5, 24}, kSigma, 4.0), planners::ParamError);  // d' <= 0

  const auto env = experiments::load_environment("generated:hall:2", {}, {experiments::kPaperRelevance, 0});
  experiments::PlacementSpec spec;
  spec.algorithm = "bp";
  spec.range = range;
  spec.overrides = {{"robust_sigma", kSigma}};
  const auto solution = experiments::place_guards(env, spec);
  EXPECT_EQ(solution.at("range"), 3.0);  // the nominal d
  EXPECT_NEAR(solution.at("coverage").at("range").get<double>(), planned, 1e-12);  // verified at d'
  const auto& robust = solution.at("stats").at("robust");
  EXPECT_EQ(robust.at("range"), 3.0);
  EXPECT_NEAR(robust.at("planned_range").get<double>(), planned, 1e-12);
  EXPECT_EQ(robust.at("k"), planners::kRobustK);
  // Complete at d' by the oracle too (so at d as well).
  const oracle::CoverageOracle o(oracle::parts_of(env.workspace));
  std::vector<oracle::P> guards;
  for (const auto& g : experiments::solution_guards(solution, "solution")) guards.push_back({g.x, g.y});
  const auto report = o.check(guards, {planned, 24}, 8000, 42);
  EXPECT_TRUE(report.unseen.empty()) << report.unseen.size() << " of 8000 samples unseen at d'";
  EXPECT_TRUE(report.guards_outside.empty());
}

TEST(RobustPlacement, KeepsTable7CoverageOnAGeneratedHall) {
  const double d = 3.0;
  const auto env = experiments::load_environment("generated:hall:2", {}, {experiments::kPaperRelevance, 0});
  const oracle::CoverageOracle o(oracle::parts_of(env.workspace));
  const auto plain = disturbed(env, o, d, nlohmann::json::object());
  const auto robust = disturbed(env, o, d, {{"robust_sigma", kSigma}});
  std::printf("generated:hall:2 d=%g: plain BP %zu guards, %.4f %% exact, %.4f %% oracle; robust %zu guards, %.4f %% exact, %.4f %% oracle\n",
              d, plain.guards, plain.exact_pct, plain.oracle_pct, robust.guards, robust.exact_pct, robust.oracle_pct);
  EXPECT_GE(robust.exact_pct, 99.99);
  EXPECT_GE(robust.oracle_pct, 99.99);
  // The control: without the shrink the same procedure finds the loss, by both measures.
  EXPECT_LT(plain.exact_pct, 99.99);
  EXPECT_LT(plain.oracle_pct, 99.99);
  EXPECT_GT(robust.guards, plain.guards);
}

}  // namespace
}  // namespace vigil
