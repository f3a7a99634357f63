// Robust to occlusion (issue 12 §4, planners/robust): with robust_views = J, every guard's robust
// view R(g) is what it sees from its centre and from each of its J ring points, and guards are added
// until those views cover W. The guarantee checked here by the independent oracle
// (tests/coverage_oracle.hpp: its own point sampling and segment-in-W test): move every guard to
// its centre or to any one of its ring points, each independently, and every sample point of W is
// still seen within d. The same plan without the step fails that check (the control). Off (the
// default) changes nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "common/random.hpp"
#include "experiments/pipeline/pipeline.hpp"
#include "geometry/visibility/nearest_point.hpp"
#include "planners/registry.hpp"
#include "planners/robust/robust.hpp"
#include "tests/coverage_oracle.hpp"
#include "tests/oracle_parts.hpp"

namespace vigil {
namespace {

const double kSigma = std::hypot(0.14, 0.08);  // Table 7's first setting, both steps combined
constexpr int kViews = 8;
constexpr double kD = 3.0;

// Each guard moved to its centre or to one of its ring points g + r (cos 2πj/J, sin 2πj/J), drawn
// uniformly and independently; a ring point outside W goes to the nearest point of W, as Table 7's
// procedure moves a perturbed guard (the ring is written out here, not taken from planners/robust).
std::vector<oracle::P> moved_onto_rings(const experiments::Environment& env, const std::vector<geometry::Point>& guards,
                                        double radius, Rng& rng) {
  std::vector<oracle::P> moved;
  for (const auto& g : guards) {
    const auto j = static_cast<int>(rng.below(kViews + 1));  // kViews: the centre
    geometry::Point p = g;
    if (j < kViews) {
      const double a = 2.0 * M_PI * j / kViews;
      p = geometry::nearest_point_in(env.workspace, *env.index, {g.x + radius * std::cos(a), g.y + radius * std::sin(a)});
    }
    moved.push_back({p.x, p.y});
  }
  return moved;
}

// Samples unseen within d, summed over `draws` independent placements of the guards on their rings.
std::size_t unseen_on_rings(const experiments::Environment& env, const oracle::CoverageOracle& o,
                            const std::vector<geometry::Point>& guards, double radius, int draws) {
  Rng rng(7);
  std::size_t unseen = 0;
  for (int draw = 0; draw < draws; ++draw) {
    const auto report = o.check(moved_onto_rings(env, guards, radius, rng), {kD, 24}, 6000, 300 + static_cast<std::uint64_t>(draw));
    EXPECT_TRUE(report.guards_outside.empty());
    unseen += report.unseen.size();
  }
  return unseen;
}

TEST(RobustViews, EveryGuardAnywhereOnItsRingStillCoversW) {
  const auto env = experiments::load_environment("generated:office:1", {}, {experiments::kPaperRelevance, 0});
  const oracle::CoverageOracle o(oracle::parts_of(env.workspace));
  const geometry::RangeModel range{kD, 24};
  const nlohmann::json shrink = {{"robust_sigma", kSigma}};
  const nlohmann::json views = {{"robust_sigma", kSigma}, {"robust_views", kViews}};
  const auto plain = planners::plan_guards("bp", {env.workspace, *env.index, range, shrink, 1});
  const auto robust = planners::plan_guards("bp", {env.workspace, *env.index, range, views, 1});
  const double radius = planners::kRobustKViews * kSigma;

  const auto& stats = robust.placement.stats.at("robust").at("views");
  EXPECT_EQ(stats.at("views"), kViews);
  EXPECT_NEAR(stats.at("radius").get<double>(), radius, 1e-12);
  EXPECT_EQ(stats.at("ring_range"), kD);
  EXPECT_FALSE(stats.at("stopped").get<bool>());
  EXPECT_GT(stats.at("uncovered_before").get<double>(), 0.0);
  // The step starts from the shrink-only plan: what it keeps of it comes first, in its order, then
  // the added guards that were not pruned.
  const auto& before = plain.placement.guards;
  const auto& after = robust.placement.guards;
  const auto added = stats.at("guards_added").get<std::size_t>(), pruned = stats.at("guards_pruned").get<std::size_t>();
  ASSERT_EQ(after.size() + pruned, before.size() + added);
  EXPECT_GT(added, 0u);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < before.size() && kept < after.size(); ++i)
    if (after[kept] == before[i]) ++kept;
  EXPECT_GE(kept + added, after.size());  // the rest are added guards
  EXPECT_TRUE(robust.coverage.complete());  // the plain verification at d'

  const std::size_t robust_unseen = unseen_on_rings(env, o, after, radius, 8);
  const std::size_t plain_unseen = unseen_on_rings(env, o, before, radius, 8);
  std::printf("generated:office:1 d=%g: shrink only %zu guards, %zu of 48000 samples unseen on the rings; with %d views "
              "%zu guards (|U_R| = %.4f m^2), %zu unseen\n",
              kD, before.size(), plain_unseen, kViews, after.size(), stats.at("uncovered_before").get<double>(), robust_unseen);
  EXPECT_EQ(robust_unseen, 0u);
  EXPECT_GT(plain_unseen, 0u);  // the control: the check can fail
}

// With the ring points seeing at d' ("planned"), the guarantee holds at d' too.
TEST(RobustViews, PlannedRingRangeCoversAtTheShrunkRange) {
  const auto env = experiments::load_environment("generated:hall:2", {}, {experiments::kPaperRelevance, 0});
  const oracle::CoverageOracle o(oracle::parts_of(env.workspace));
  const nlohmann::json views = {{"robust_sigma", kSigma}, {"robust_views", 4}, {"robust_views_range", "planned"}};
  const auto robust = planners::plan_guards("bp", {env.workspace, *env.index, {kD, 24}, views, 2});
  const double planned = robust.planned_range.range;
  EXPECT_EQ(robust.placement.stats.at("robust").at("views").at("ring_range"), planned);
  const double radius = planners::kRobustKViews * kSigma;
  Rng rng(11);
  for (int draw = 0; draw < 3; ++draw) {
    std::vector<oracle::P> moved;
    for (const auto& g : robust.placement.guards) {
      const auto j = static_cast<int>(rng.below(5));
      geometry::Point p = g;
      if (j < 4) p = geometry::nearest_point_in(env.workspace, *env.index, {g.x + radius * std::cos(M_PI / 2 * j), g.y + radius * std::sin(M_PI / 2 * j)});
      moved.push_back({p.x, p.y});
    }
    const auto report = o.check(moved, {planned, 24}, 4000, 500 + static_cast<std::uint64_t>(draw));
    EXPECT_TRUE(report.unseen.empty()) << report.unseen.size() << " samples unseen within d' = " << planned;
  }
}

// A robust view lies in the plain view at d' (so the final verification must pass) and in the
// view from each ring point.
TEST(RobustViews, RobustViewIsInEveryViewOfTheRing) {
  const auto env = experiments::load_environment("generated:office:1", {}, {experiments::kPaperRelevance, 0});
  planners::RobustViewOptions options{6, 0.5, {4.0, 24}, {4.5, 24}};
  Rng rng(3);
  for (const auto& g : env.workspace.region.random_interior_points(rng, 20)) {
    const auto r = planners::robust_view(env.workspace, *env.index, g, options);
    const auto centre = geometry::Region::from_ring(env.index->visible(g, options.centre_range));
    EXPECT_LE((r - centre).area(), 1e-9);
    const auto ring = planners::ring_points(env.workspace, *env.index, g, 6, 0.5);
    ASSERT_EQ(ring.size(), 6u);
    for (const auto& p : ring) {
      EXPECT_TRUE(env.index->contains(p));
      EXPECT_LE(std::hypot(p.x - g.x, p.y - g.y), 1.0 + 1e-9);  // within 2 r: the nearest point of W
      EXPECT_LE((r - geometry::Region::from_ring(env.index->visible(p, options.ring_range))).area(), 1e-9);
    }
  }
}

// Off (robust_views = 0, the default) changes no planner's guards or stats, whatever the other
// robust_views parameters say; with robust_sigma alone the plan is the shrink-only one.
TEST(RobustViews, OffLeavesEveryPlannerUnchanged) {
  const auto env = experiments::load_environment("generated:office:1", {}, {experiments::kPaperRelevance, 0});
  const geometry::RangeModel range{5.0, 24};
  for (const auto& name : planners::planner_names()) {
    for (const nlohmann::json& base : {nlohmann::json::object(), nlohmann::json{{"robust_sigma", kSigma}}}) {
      nlohmann::json off = base;
      off["robust_views"] = 0;
      off["robust_k_views"] = 1.5;
      off["robust_views_range"] = "planned";
      off["robust_views_prune"] = false;
      const auto a = planners::plan_guards(name, {env.workspace, *env.index, range, base, 1});
      const auto b = planners::plan_guards(name, {env.workspace, *env.index, range, off, 1});
      EXPECT_EQ(a.placement.guards, b.placement.guards) << name << " " << base.dump();
      EXPECT_EQ(experiments::without_timings(a.placement.stats), experiments::without_timings(b.placement.stats)) << name << " " << base.dump();
      if (base.contains("robust_sigma")) {
        EXPECT_FALSE(a.placement.stats.at("robust").contains("views")) << name;
      }
    }
  }
}

// Pruning only drops guards whose robust view the others cover: without it the same cover keeps
// every guard, and the pruned set is a subset of it that still passes the ring check above.
TEST(RobustViews, PruningKeepsASubsetThatIsStillRobust) {
  const auto env = experiments::load_environment("generated:office:1", {}, {experiments::kPaperRelevance, 0});
  const oracle::CoverageOracle o(oracle::parts_of(env.workspace));
  const auto plain = planners::plan_guards("bp", {env.workspace, *env.index, {kD, 24}, {{"robust_sigma", kSigma}}, 1});
  const double radius = planners::kRobustKViews * kSigma;
  const planners::RobustViewOptions options{kViews, radius, plain.planned_range, {kD, 24}};
  const auto all = planners::cover_robustly(env.workspace, *env.index, plain.placement.guards, options, 1e-6, 1, false);
  const auto pruned = planners::cover_robustly(env.workspace, *env.index, plain.placement.guards, options, 1e-6, 1, true);
  EXPECT_EQ(all.pruned, 0u);
  EXPECT_EQ(all.guards.size(), plain.placement.guards.size() + all.added);
  EXPECT_EQ(pruned.added, all.added);
  EXPECT_GT(pruned.pruned, 0u);
  ASSERT_EQ(pruned.guards.size() + pruned.pruned, all.guards.size());
  std::size_t k = 0;
  for (const auto& g : all.guards)
    if (k < pruned.guards.size() && pruned.guards[k] == g) ++k;
  EXPECT_EQ(k, pruned.guards.size());  // an order-preserving subset
  EXPECT_EQ(unseen_on_rings(env, o, pruned.guards, radius, 4), 0u);
}

TEST(RobustViews, ViewsWithoutSigmaIsAParameterError) {
  EXPECT_THROW(planners::resolve_params("bp", {{"robust_views", 8}}), planners::ParamError);
  EXPECT_NO_THROW(planners::resolve_params("bp", {{"robust_views", 8}, {"robust_sigma", 0.1}}));
  EXPECT_THROW(planners::resolve_params("bp", {{"robust_views", 8}, {"robust_sigma", 0.1}, {"robust_views_range", "far"}}),
               planners::ParamError);
  const auto env = experiments::load_environment("generated:office:1", {}, {experiments::kPaperRelevance, 0});
  EXPECT_THROW(planners::plan_guards("greedy", {env.workspace, *env.index, {5.0, 24}, {{"robust_views", 4}}, 1}),
               planners::ParamError);
}

}  // namespace
}  // namespace vigil
