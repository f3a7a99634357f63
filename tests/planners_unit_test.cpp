// Properties of the placement algorithms on hand-made workspaces: convex rooms, the CPP split
// rule, reduction invariants, parameter handling and determinism.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "geometry/map/map_source.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/cpp/cpp.hpp"
#include "planners/reduce/reduce.hpp"
#include "planners/registry.hpp"
#include "planners/region_tools.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/test_support.hpp"

namespace vigil::planners {
namespace {

using geometry::Point;
using geometry::RangeModel;
using test::rect;

constexpr double kInf = std::numeric_limits<double>::infinity();

PlanResult run(const std::string& name, const geometry::Workspace& w, double d, std::uint64_t seed = 1,
               Params params = Params::object()) {
  const geometry::VisibilityIndex index(w.polygons);
  return plan_guards(name, {w, index, RangeModel{d, 24}, params, seed});
}

TEST(PlannersConvexRoom, UnlimitedRangeNeedsOneGuard) {
  const auto room = test::workspace_of({{0, 0}, {7, 0}, {9, 4}, {3, 6}, {-1, 3}});
  for (const std::string name : {"cpp", "rds"}) {
    const auto result = run(name, room, kInf);
    EXPECT_EQ(result.placement.guards.size(), 1u) << name;
    EXPECT_TRUE(result.coverage.complete()) << name;
  }
}

TEST(PlannersCpp, ConvexPartitionOfRectangleIsOnePiece) {
  const auto room = test::workspace_of(rect(0, 0, 10, 4));
  EXPECT_EQ(primal_convex_partition(room.polygons).size(), 1u);
  EXPECT_EQ(primal_convex_partition(room.polygons, false).size(), 2u);
}

TEST(PlannersCpp, PartitionPiecesAreConvexAndTileTheWorkspace) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:office:1"), {0.05, 0});
  const auto pieces = primal_convex_partition(w.polygons);
  double total = 0;
  for (const auto& piece : pieces) {
    total += geometry::signed_area(piece);
    for (std::size_t i = 0; i < piece.size(); ++i)
      ASSERT_GE(geometry::orientation(piece[i], piece[(i + 1) % piece.size()], piece[(i + 2) % piece.size()]), 0);
  }
  EXPECT_NEAR(total, w.area, 1e-6 * w.area);
  EXPECT_LT(pieces.size(), primal_convex_partition(w.polygons, false).size());
}

// Square of side 4: the diameter cut (across the other diagonal) leaves two right triangles of
// the same circumradius, their cuts leave four with hypotenuse 4 (radius 2), then eight with
// radius √2. So the guard counts jump 1 -> 4 -> 8 as d cos(π/24) drops below 2√2 and 2.
TEST(PlannersCpp, SquareGuardCountFollowsTheSplitRule) {
  const auto square = test::workspace_of(rect(0, 0, 4, 4));
  const double c = std::cos(M_PI / 24);
  struct Case {
    double d;
    std::size_t guards;
  };
  for (const Case k : {Case{2.9 / c, 1}, Case{2.7 / c, 4}, Case{2.1 / c, 4}, Case{1.9 / c, 8}, Case{1.5 / c, 8}}) {
    const auto result = run("cpp", square, k.d);
    EXPECT_EQ(result.placement.guards.size(), k.guards) << "d = " << k.d;
    EXPECT_TRUE(result.coverage.complete());
    EXPECT_EQ(result.placement.stats["planner"]["unplaceable_pieces"], 0);
    EXPECT_EQ(result.placement.stats["planner"]["grid_fallbacks"], 0);
  }
}

TEST(PlannersCpp, EveryGuardIsWithinTheInradiusOfItsPieceOnARangeLimitedRoom) {
  const auto room = test::workspace_of({{0, 0}, {12, 0}, {14, 5}, {6, 9}, {-2, 4}});
  for (double d : {5.0, 2.0, 1.0}) {
    const auto result = run("cpp", room, d);
    EXPECT_TRUE(result.coverage.complete());
    // Lower bound: no piece of circumradius r has area above π r².
    const double r = RangeModel{d, 24}.inradius();
    EXPECT_GE(result.placement.guards.size(), static_cast<std::size_t>(room.area / (M_PI * r * r)));
    EXPECT_EQ(result.placement.stats["planner"]["final_pieces"], result.placement.guards.size());
  }
}

TEST(PlannersCpp, GridFallbackCovers) {
  const auto room = test::workspace_of({{0, 0}, {12, 0}, {14, 5}, {6, 9}, {-2, 4}});
  const auto result = run("cpp", room, 2.0, 1, {{"max_depth", 0}});
  EXPECT_TRUE(result.coverage.complete());
  EXPECT_EQ(result.placement.stats["planner"]["grid_fallbacks"], 1);
  EXPECT_EQ(result.placement.stats["planner"]["unplaceable_pieces"], 0);
}

TEST(PlannersCpp, MinEnclosingCircle) {
  const auto c = min_enclosing_circle({{0, 0}, {4, 0}, {2, 1}, {2, -1}});
  EXPECT_NEAR(c.centre.x, 2, 1e-12);
  EXPECT_NEAR(c.centre.y, 0, 1e-12);
  EXPECT_NEAR(c.radius, 2, 1e-12);
  const auto t = min_enclosing_circle({{0, 0}, {2, 0}, {1, 1.5}});
  EXPECT_NEAR(geometry::distance(t.centre, {0, 0}), t.radius, 1e-12);
  EXPECT_NEAR(geometry::distance(t.centre, {1, 1.5}), t.radius, 1e-12);
}

TEST(PlannersReduce, RemovesOneOfTwoCoincidentGuards) {
  const auto room = test::workspace_of(rect(0, 0, 6, 4));
  const geometry::VisibilityIndex index(room.polygons);
  const auto reduced = reduce_guards(room, index, RangeModel{}, {{1, 1}, {1, 1}});
  EXPECT_EQ(reduced.guards.size(), 1u);
  EXPECT_TRUE(geometry::verify_coverage(room, index, reduced.guards, RangeModel{}).complete());
}

// Step 2's candidate pairs (mutually visible, |g g'| <= d) against a count over all pairs written
// here, in a convex room where every pair sees each other: random guards, a lattice of spacing d
// (pairs at exactly d, the sweep's boundary case), columns of equal x and coincident guards.
TEST(PlannersReduce, CandidatePairsAreEveryPairWithinTheRange) {
  const auto room = test::workspace_of(rect(0, 0, 60, 40));
  const geometry::VisibilityIndex index(room.polygons);
  const double d = 3.0;
  std::vector<Point> guards;
  std::uint64_t state = 12345;
  auto next = [&state] {  // splitmix64, uniform in [0, 1)
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 150; ++i) guards.push_back({0.5 + 59 * next(), 0.5 + 39 * next()});
  for (int x = 1; x <= 6; ++x)
    for (int y = 1; y <= 4; ++y) guards.push_back({3.0 * x, 3.0 * y});
  for (int y = 0; y < 12; ++y) guards.push_back({45.0, 1.0 + 3.1 * y});
  guards.push_back({45.0, 1.0});  // coincident with a column guard
  std::size_t expected = 0;
  for (std::size_t i = 0; i < guards.size(); ++i)
    for (std::size_t j = i + 1; j < guards.size(); ++j) {
      const double dx = guards[i].x - guards[j].x, dy = guards[i].y - guards[j].y;
      if (std::sqrt(dx * dx + dy * dy) <= d) ++expected;
    }
  ASSERT_GT(expected, 40u);
  const auto reduced = reduce_guards(room, index, RangeModel{d, 24}, guards);
  EXPECT_EQ(reduced.stats["passes"][0]["candidate_pairs"].get<std::size_t>(), expected);
  // With d = inf every pair is a candidate.
  const std::vector<Point> few(guards.begin(), guards.begin() + 30);
  const auto all = reduce_guards(room, index, RangeModel{}, few);
  EXPECT_EQ(all.stats["passes"][0]["candidate_pairs"].get<std::size_t>(), 30u * 29u / 2u);
}

TEST(PlannersReduce, NeverIncreasesTheCountAndKeepsCoverage) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:office:2"), {0.05, 0});
  const geometry::VisibilityIndex index(w.polygons);
  for (double d : {kInf, 3.0}) {
    const RangeModel range{d, 24};
    const auto planned = plan_guards("cpp", {w, index, range, Params::object(), 1});
    for (int variant = 0; variant < 3; ++variant) {
      const bool rule0 = variant == 1;
      ReduceOptions options;
      options.rule0 = rule0;
      options.passes = rule0 ? 3 : 1;
      if (variant == 2) options.uncovered = ReduceOptions::Uncovered::kOthers;
      const auto reduced = reduce_guards(w, index, range, planned.placement.guards, options);
      EXPECT_LE(reduced.guards.size(), planned.placement.guards.size());
      EXPECT_TRUE(geometry::verify_coverage(w, index, reduced.guards, range).complete()) << d;
    }
  }
}

// The two readings of U in Part IV step 4, worked by hand on a corridor [0, 7.9] x [0, 1] with d = 3
// (24-gon: reach 2.93-3 m along the corridor). Guards s = 4.5, t = 5 (pair 0.5 m apart) and u = 0.5,
// u2 = 1.2 (pair 0.7 m), all at y = 0.5. s sees [1.57, 7.43], t [2.07, 7.9], u and u2 cover [0, 4.13].
//  unpaired (literal): U = W; s and t each see something the other does not ([1.57, 2.07) and
//    (7.43, 7.9]) and their midpoint misses both ends -> (d), keep both; then U = [0, 1.57) and the
//    pair u, u2 -> (a), their midpoint: 3 guards.
//  others: u and u2 see [1.57, 2.07), so P_s ⊆ P'_s -> (c), keep t; then u, u2 -> (a): 2 guards.
TEST(PlannersReduce, TheTwoReadingsOfUDifferAsWorkedByHand) {
  const auto corridor = test::workspace_of(rect(0, 0, 7.9, 1));
  const geometry::VisibilityIndex index(corridor.polygons);
  const RangeModel range{3.0, 24};
  const std::vector<geometry::Point> guards = {{4.5, 0.5}, {5.0, 0.5}, {0.5, 0.5}, {1.2, 0.5}};
  ASSERT_TRUE(geometry::verify_coverage(corridor, index, guards, range).complete());
  ReduceOptions literal, others;
  others.uncovered = ReduceOptions::Uncovered::kOthers;
  const auto a = reduce_guards(corridor, index, range, guards, literal);
  const auto b = reduce_guards(corridor, index, range, guards, others);
  EXPECT_EQ(a.guards.size(), 3u);
  EXPECT_EQ(a.stats["passes"][0]["case_d"], 1);
  EXPECT_EQ(b.guards.size(), 2u);
  EXPECT_EQ(b.stats["passes"][0]["case_c"], 1);
  EXPECT_NE(std::find(b.guards.begin(), b.guards.end(), geometry::Point{5.0, 0.5}), b.guards.end());  // t kept
  EXPECT_EQ(b.stats["uncovered"], "others");
  EXPECT_TRUE(geometry::verify_coverage(corridor, index, a.guards, range).complete());
  EXPECT_TRUE(geometry::verify_coverage(corridor, index, b.guards, range).complete());
  EXPECT_THROW(parse_reduce_uncovered("unpaired "), std::invalid_argument);
}

TEST(PlannersReduce, SegmentInWorkspace) {
  const auto w = test::workspace_of(rect(0, 0, 10, 10), {rect(4, 4, 6, 6)});
  const geometry::VisibilityIndex index(w.polygons);
  EXPECT_TRUE(segment_in_workspace(index, {1, 1}, {9, 1}));
  EXPECT_FALSE(segment_in_workspace(index, {1, 1}, {9, 9}));
  EXPECT_TRUE(segment_in_workspace(index, {4, 1}, {4, 9}));  // along the hole's wall: W is closed
}

TEST(PlannersRegistry, RejectsUnknownAlgorithmAndParameters) {
  EXPECT_THROW(make_planner("nope"), ParamError);
  EXPECT_THROW(resolve_params("rds", {{"sampels", 3}}), ParamError);
  EXPECT_THROW(resolve_params("rds", {{"samples", "many"}}), ParamError);
  const auto p = resolve_params("rds", {{"samples", 5}, {"reduce", true}});
  EXPECT_EQ(p["samples"], 5);
  EXPECT_EQ(p["reduce"], true);
  EXPECT_TRUE(p.contains("area_tolerance"));
  // An integer stands for a float parameter (stored as a float); a float never for an integer one.
  const auto bp = resolve_params("bp", {{"boundary", 1}});
  EXPECT_TRUE(bp["boundary"].is_number_float());
  EXPECT_EQ(bp["boundary"].get<double>(), 1.0);
  EXPECT_THROW(resolve_params("rds", {{"samples", 2.5}}), ParamError);
}

// A planner that forgets part of an L-shaped room: plan_guards must refuse its result.
struct OneCornerPlanner final : GuardPlanner {
  ParamSpecs param_specs() const override { return {}; }
  Placement place(const PlannerInput&) const override { return {{{0.5, 0.5}}, {}}; }
};

TEST(PlannersRegistry, IncompleteCoverageIsAnErrorNamingTheUncoveredArea) {
  const auto room = test::workspace_of({{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}});
  const geometry::VisibilityIndex index(room.polygons);
  try {
    plan_guards(OneCornerPlanner{}, "one-corner", {room, index, RangeModel{3.0, 24}, Params::object(), 1});
    FAIL() << "expected PlannerError";
  } catch (const PlannerError& e) {
    EXPECT_NE(std::string(e.what()).find("uncovered area"), std::string::npos) << e.what();
  }
}

TEST(PlannersRds, SameSeedSameGuardsDifferentSeedsDifferentGuards) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:hall:3"), {0.05, 0});
  const auto a = run("rds", w, 5.0, 7), b = run("rds", w, 5.0, 7), c = run("rds", w, 5.0, 8);
  EXPECT_EQ(a.placement.guards, b.placement.guards);
  EXPECT_NE(a.placement.guards, c.placement.guards);
  auto strip = [](nlohmann::json s) {
    s.erase("timing_s");
    s["planner"].erase("timing_s");
    return s;
  };
  EXPECT_EQ(strip(a.placement.stats), strip(b.placement.stats));
}

TEST(PlannersRds, ComponentAreaBorderSamplingCovers) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:office:4"), {0.05, 0});
  EXPECT_TRUE(run("rds", w, 3.0, 2, {{"border_sampling", "component_area"}}).coverage.complete());
}

TEST(PlannersRds, OneSampleStillCovers) {
  const auto w = geometry::make_workspace(geometry::resolve_map("generated:maze:1"), {0.05, 0});
  const auto result = run("rds", w, 2.0, 3, {{"samples", 1}});
  EXPECT_TRUE(result.coverage.complete());
}

// Regression: on dense.txt the first RDS subtraction followed by Region::drop_slivers filled one
// of W's holes (1.51 m^2 outside W); dropping slivers by subtraction keeps U ⊂ W.
TEST(PlannersRegionTools, DroppingSliversNeverAddsArea) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto w = geometry::make_workspace(geometry::resolve_map((shared / "maps" / "dense.txt").string()), {0.05, 0});
  const geometry::VisibilityIndex index(w.polygons);
  geometry::Region u = w.region;
  u.subtract(geometry::Region::from_ring(index.visible({5.5792996825226115, 8.6679230491110584}, RangeModel{4, 24})));
  const double before = u.area();
  drop_slivers_by_subtraction(u, geometry::kDefaultAreaTolerance);
  EXPECT_LE(u.area(), before);
  EXPECT_LE((u - w.region).area(), 1e-8);
}

}  // namespace
}  // namespace vigil::planners

namespace vigil::planners {
namespace {

// Greedy set cover (issue 12 §2): exactly covered (plan_guards verifies, and throws otherwise),
// deterministic per seed, and never worse than one guard per dual sample's own candidate would be.
TEST(PlannersGreedy, CoversGeneratedMapsDeterministically) {
  for (const std::string spec : {"generated:office:1", "generated:maze:3"}) {
    const auto w = geometry::make_workspace(geometry::resolve_map(spec), {0.05, 0});
    const geometry::VisibilityIndex index(w.polygons);
    for (double d : {std::numeric_limits<double>::infinity(), 4.0}) {
      const RangeModel range{d, 24};
      const auto a = plan_guards("greedy", {w, index, range, Params::object(), 7});
      const auto b = plan_guards("greedy", {w, index, range, Params::object(), 7});
      EXPECT_TRUE(a.coverage.complete()) << spec << " d=" << d;
      EXPECT_EQ(a.placement.guards, b.placement.guards);
      EXPECT_GE(a.placement.guards.size(), 1u);
      const auto unpruned = plan_guards("greedy", {w, index, range, Params{{"prune", false}}, 7});
      EXPECT_LE(a.placement.guards.size(), unpruned.placement.guards.size());
    }
  }
  const auto room = test::workspace_of(rect(0, 0, 8, 5));
  const geometry::VisibilityIndex index(room.polygons);
  EXPECT_EQ(plan_guards("greedy", {room, index, RangeModel{}, Params::object(), 1}).placement.guards.size(), 1u);
  EXPECT_THROW(plan_guards("greedy", {room, index, RangeModel{}, Params{{"samples", 0}}, 1}), ParamError);
}

}  // namespace
}  // namespace vigil::planners
