// Coverage checked by an oracle that shares no code with the region, visibility, distance or
// planner stages (tests/coverage_oracle.hpp): 8,000 points sampled uniformly in W, each must be
// seen by some guard (in its 24-gon, segment in closed W). First the oracle itself on hand-made
// cases with known answers, then every planner through the public pipeline on the shared maps
// (and one tour per range, every path segment in W), and a negative control (one guard with a
// private region removed) so that the check can fail.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "experiments/pipeline/pipeline.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/registry.hpp"
#include "tests/coverage_oracle.hpp"
#include "tests/oracle_parts.hpp"
#include "tests/geometry_fixtures.hpp"
#include "tests/test_support.hpp"

namespace vigil::oracle {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Part square(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }
std::vector<P> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// Independent of the oracle: does segment [a, b] meet the OPEN axis-aligned box? (Liang-Barsky
// clipping; the parameter interval inside the open box must have positive length.)
bool meets_open_box(P a, P b, double x0, double y0, double x1, double y1) {
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  auto clip = [&](double p, double q) {  // keep t with p t < q
    if (p == 0) return q > 0;
    const double t = q / p;
    if (p < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    return true;
  };
  if (!clip(-dx, a.x - x0) || !clip(dx, x1 - a.x) || !clip(-dy, a.y - y0) || !clip(dy, y1 - a.y)) return false;
  return t1 - t0 > 1e-12;
}

TEST(Oracle, ConvexSquareEveryGuardPositionSeesAll) {
  const CoverageOracle o({square(0, 0, 10, 10)});
  EXPECT_DOUBLE_EQ(o.area(), 100.0);
  for (const P g : {P{5, 5}, P{0, 0}, P{5, 0}, P{10, 10}, P{0, 3.3}}) {
    const auto report = o.check({g}, {}, 2000, 1);
    EXPECT_EQ(report.samples, 2000u);
    EXPECT_TRUE(report.unseen.empty()) << g.x << " " << g.y;
    EXPECT_TRUE(report.guards_outside.empty());
  }
  EXPECT_FALSE(o.in_w({10.5, 5}));
  EXPECT_TRUE(o.in_w({10, 5}));  // closed
  EXPECT_EQ(o.check({{11, 5}}, {}, 10, 1).guards_outside.size(), 1u);
  // Along the wall and corner to corner: inside (W is closed).
  EXPECT_TRUE(o.segment_in_w({0, 0}, {10, 0}));
  EXPECT_TRUE(o.segment_in_w({0, 0}, {10, 10}));
  EXPECT_TRUE(o.segment_in_w({2, 0}, {7, 0}));
}

TEST(Oracle, PillarShadowMatchesClipping) {
  Part room = square(0, 0, 10, 10);
  room.holes.push_back(box(4, 4, 6, 6));
  const CoverageOracle o({room});
  EXPECT_DOUBLE_EQ(o.area(), 96.0);
  const P g{1, 1};
  const auto points = o.sample(4000, 7);
  int shadowed = 0;
  for (const P& p : points) {
    EXPECT_FALSE(p.x > 4 && p.x < 6 && p.y > 4 && p.y < 6) << "sample in the pillar";
    const bool blocked = meets_open_box(g, p, 4, 4, 6, 6);
    shadowed += blocked;
    EXPECT_EQ(o.sees(g, p, {}), !blocked) << p.x << " " << p.y;
  }
  // Shadow of the pillar from (1, 1): polygon (4,6) (6,6) (6,4) (10,6.4) (10,10) (6.4,10), area
  // 22.4 m^2 of 96: about 933 of 4000 samples (4 standard deviations allowed).
  EXPECT_NEAR(shadowed, 4000 * 22.4 / 96, 4 * std::sqrt(4000 * (22.4 / 96) * (1 - 22.4 / 96)));
  const auto report = o.check({g}, {}, 4000, 7);
  EXPECT_EQ(report.unseen.size(), static_cast<std::size_t>(shadowed));
  // A second guard in the opposite corner sees the whole shadow.
  EXPECT_TRUE(o.check({g, {9, 9}}, {}, 4000, 7).unseen.empty());
  // Grazing and along walls count as seen; through the pillar does not.
  EXPECT_TRUE(o.sees({0, 4}, {10, 4}, {}));     // along the pillar's bottom edge
  EXPECT_TRUE(o.sees({2, 2}, {10, 6}, {}));     // touches the corner (6, 4) only
  EXPECT_TRUE(o.sees({4, 4}, {6, 4}, {}));      // the pillar's edge itself
  EXPECT_FALSE(o.sees({1, 1}, {9, 9}, {}));     // through two corners and the interior
  EXPECT_FALSE(o.sees({4, 6}, {6, 4}, {}));     // corner to corner, across the pillar
  EXPECT_FALSE(o.sees({5, 1}, {5, 9}, {}));     // properly across two edges
  EXPECT_FALSE(o.sees({5, 4}, {5, 9}, {}));     // from an edge into the pillar
  EXPECT_TRUE(o.sees({5, 4}, {5, 0}, {}));      // from an edge away from it
  EXPECT_FALSE(o.sees({5, 5}, {0, 0}, {}));     // from inside the pillar
}

TEST(Oracle, ReflexCornerOfAnLShapedRoom) {
  const CoverageOracle o({Part{{{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}}, {}}});
  EXPECT_DOUBLE_EQ(o.area(), 64.0);
  EXPECT_TRUE(o.check({{4, 4}}, {}, 3000, 3).unseen.empty());  // the reflex vertex sees all of W
  EXPECT_TRUE(o.sees({1, 7}, {7, 1}, {}));    // grazes the reflex vertex (4, 4)
  EXPECT_FALSE(o.sees({2, 8}, {8, 2}, {}));   // cuts the corner outside W
  EXPECT_FALSE(o.sees({2, 8}, {6, 2}, {}));   // crosses the wall x = 4 properly
  EXPECT_TRUE(o.sees({4, 10}, {4, 4}, {}));   // along the wall
  EXPECT_FALSE(o.sees({4, 4}, {10, 10}, {}));  // from the vertex straight out of W
  EXPECT_FALSE(o.sees({10, 4}, {4, 10}, {}));  // between two boundary points, outside
  // Guard in the upper arm: unseen points are exactly those with x > 4 that the segment reaches
  // only by leaving W; check against the analytic rule "segment stays in x <= 4 or y <= 4".
  const P g{2, 8};
  for (const P& p : o.sample(3000, 5)) {
    // From (2, 8) the visible part of the lower arm is below the ray through (4, 4): y <= 4 and
    // the segment passes x = 4 at height <= 4, i.e. (p - g) crosses x = 4 at y <= 4.
    bool visible = p.x <= 4;
    if (!visible) visible = g.y + (p.y - g.y) * (4 - g.x) / (p.x - g.x) <= 4 + 1e-12;
    const double slack = std::abs(g.y + (p.y - g.y) * (4 - g.x) / (p.x - g.x) - 4);
    if (p.x > 4 && slack < 1e-9) continue;  // too close to the shadow ray to decide in doubles
    EXPECT_EQ(o.sees(g, p, {}), visible) << p.x << " " << p.y;
  }
}

TEST(Oracle, RangeIsTheInscribedKGonNotTheCircle) {
  const P g{0, 0};
  const Range r{10, 24};
  const double mid = M_PI / 24;  // the direction of the middle of the first edge
  const double inradius = 10 * std::cos(mid);
  EXPECT_TRUE(in_range(g, {9.999999 * std::cos(0.0), 0}, r));  // towards vertex 0
  EXPECT_TRUE(in_range(g, {10, 0}, r));                         // vertex 0 itself (closed)
  EXPECT_FALSE(in_range(g, {10.000001, 0}, r));
  EXPECT_TRUE(in_range(g, {(inradius - 1e-6) * std::cos(mid), (inradius - 1e-6) * std::sin(mid)}, r));
  EXPECT_FALSE(in_range(g, {(inradius + 1e-6) * std::cos(mid), (inradius + 1e-6) * std::sin(mid)}, r));
  EXPECT_FALSE(in_range(g, {9.95 * std::cos(mid), 9.95 * std::sin(mid)}, r));  // inside the circle
  EXPECT_TRUE(in_range(g, {9.95 * std::cos(0.01), 9.95 * std::sin(0.01)}, r));   // near a vertex
  const Range diamond{10, 4};
  EXPECT_TRUE(in_range(g, {5, 5}, diamond));  // on the edge from (10, 0) to (0, 10)
  EXPECT_FALSE(in_range(g, {5.0001, 5}, diamond));
  EXPECT_TRUE(in_range({100, 100}, {95, 95}, diamond));  // centred on the guard
  EXPECT_FALSE(in_range({100, 100}, {95.0001, 94.9}, diamond));
  EXPECT_TRUE(in_range(g, {1e6, 1e6}, {}));  // d = inf

  // Sampled: in a big convex room the unseen points are exactly those outside the 24-gon,
  // including those between its edges and the circle.
  const CoverageOracle o({square(-20, -20, 20, 20)});
  const auto report = o.check({g}, r, 4000, 11);
  std::size_t outside = 0, between_gon_and_circle = 0;
  for (const P& p : o.sample(4000, 11)) {
    const double rho = std::hypot(p.x, p.y);
    double theta = std::atan2(p.y, p.x);
    if (theta < 0) theta += 2 * M_PI;
    const double sector = std::floor(theta / (2 * M_PI / 24));
    const double edge_mid = (sector + 0.5) * (2 * M_PI / 24);
    const double limit = inradius / std::cos(theta - edge_mid);  // distance to the k-gon's edge
    outside += rho > limit;
    between_gon_and_circle += rho > limit && rho <= 10;
  }
  EXPECT_EQ(report.unseen.size(), outside);
  EXPECT_GT(between_gon_and_circle, 0u);  // about 4000 * (pi - 12 sin 15 deg) * 100 / 1600 = 9
  EXPECT_NEAR(static_cast<double>(outside), 4000 * (1600 - 1200 * std::sin(M_PI / 12)) / 1600, 100);
  for (const P& p : report.unseen) EXPECT_FALSE(in_range(g, p, r));
}

TEST(Oracle, OverlappingHolesTouchingRingsAndSeveralParts) {
  // Raw maps may have overlapping obstacles: W = outer minus the union of the holes' interiors.
  Part room = square(0, 0, 10, 10);
  room.holes.push_back(box(2, 2, 5, 5));
  std::vector<P> ccw_hole = box(4, 4, 7, 7);  // overlaps the first; given counter-clockwise
  room.holes.push_back(ccw_hole);
  std::reverse(room.holes[0].begin(), room.holes[0].end());  // the other one clockwise
  room.holes.push_back(box(0, 8, 2, 10));  // touches the outer ring along two edges (a corner notch)
  const CoverageOracle o({room, square(20, 0, 30, 10)});
  EXPECT_FALSE(o.in_w({4.5, 4.5}));  // in both holes
  EXPECT_FALSE(o.in_w({6, 6}));
  EXPECT_TRUE(o.in_w({5, 2}));  // on a hole's boundary
  EXPECT_FALSE(o.in_w({1, 9}));
  EXPECT_TRUE(o.in_w({25, 5}));
  EXPECT_FALSE(o.in_w({15, 5}));
  EXPECT_FALSE(o.sees({1, 1}, {8, 8}, {}));        // through both holes
  EXPECT_FALSE(o.sees({3, 1}, {3, 9}, {}));        // through the first hole only
  EXPECT_TRUE(o.sees({1, 5}, {1, 7.5}, {}));
  EXPECT_FALSE(o.sees({1, 5}, {1, 9}, {}));        // into the notch
  EXPECT_TRUE(o.sees({0, 8}, {2, 8}, {}));         // along the notch's edge
  EXPECT_FALSE(o.sees({5, 5}, {25, 5}, {}));       // other part
  EXPECT_TRUE(o.sees({21, 1}, {29, 9}, {}));
  EXPECT_FALSE(o.sees({9, 1}, {21, 1}, {}));       // across the gap between parts
  // Sampling covers both parts in proportion to their areas (79 and 100 m^2).
  const auto points = o.sample(4000, 2);
  const auto right = std::count_if(points.begin(), points.end(), [](P p) { return p.x > 15; });
  EXPECT_NEAR(static_cast<double>(right), 4000 * 100.0 / 179.0, 150);
  EXPECT_NEAR(o.area(), 100 - 9 - 9 - 4 + 100, 1e-12);  // ring areas: overlap counted twice
}

TEST(Oracle, RingTouchingItselfAtAVertex) {
  // Two 2 x 2 squares meeting at (2, 2), as ONE ring (it visits (2, 2) twice); also as a hole.
  const std::vector<P> pinched{{0, 0}, {2, 0}, {2, 2}, {4, 2}, {4, 4}, {2, 4}, {2, 2}, {0, 2}};
  const CoverageOracle o({Part{pinched, {}}});
  EXPECT_DOUBLE_EQ(o.area(), 8.0);
  EXPECT_TRUE(o.sees({1, 1}, {3, 3}, {}));       // through the touching point, inside both squares
  EXPECT_TRUE(o.sees({1, 2}, {3, 2}, {}));       // along two walls
  EXPECT_TRUE(o.sees({2, 1}, {2, 3}, {}));
  EXPECT_FALSE(o.sees({2, 2}, {3, 1}, {}));      // from the touching point into the empty quadrant
  EXPECT_FALSE(o.sees({1.5, 2}, {2.5, 1.5}, {}));  // crosses a wall
  EXPECT_FALSE(o.in_w({1, 3}));
  Part room = square(-1, -1, 5, 5);
  room.holes.push_back(pinched);
  const CoverageOracle h({room});
  EXPECT_DOUBLE_EQ(h.area(), 28.0);
  EXPECT_TRUE(h.sees({1, 3}, {3, 1}, {}));       // between the two hole squares, through (2, 2)
  EXPECT_TRUE(h.sees({0, 3}, {2, 2}, {}));       // to the touching point
  EXPECT_FALSE(h.sees({-0.5, -0.5}, {4.5, 4.5}, {}));  // through both squares
  EXPECT_FALSE(h.sees({2, 2}, {3, 3}, {}));      // from the touching point into a square
}

TEST(Oracle, ReaderParsesTheMapFormat) {
  const auto file = std::filesystem::temp_directory_path() / ("vigil_oracle_map_" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(file);
    out << "[SCALE]\n0.01\n\n[BORDER]\n0 0\n1000 0 1000\n1000\n0 1000\n\n[OBSTACLE]\n400 400\n400 600\n600 600\n600 400\n";
  }
  const Part part = read_trivis_map(file.string());
  std::filesystem::remove(file);
  ASSERT_EQ(part.outer.size(), 4u);
  ASSERT_EQ(part.holes.size(), 1u);
  EXPECT_EQ(part.outer[2], (P{10, 10}));
  EXPECT_NEAR(CoverageOracle({part}).area(), 96.0, 1e-12);
}

TEST(Oracle, ReaderAgreesWithTheSharedMapsTable) {
  VIGIL_REQUIRE_SHARED(shared);
  // ../shared/maps/README.md: free-space area (m^2) as computed by shapely.
  EXPECT_NEAR(CoverageOracle({read_trivis_map((shared / "maps/dense.txt").string())}).area(), 298.839, 5e-4);
  EXPECT_NEAR(CoverageOracle({read_trivis_map((shared / "maps/potholes.txt").string())}).area(), 366.470, 5e-4);
  EXPECT_NEAR(CoverageOracle({read_trivis_map((shared / "maps/ironharvest/pol01_smoothed.txt").string())}).area(), 12838.540, 5e-3);
}

// ---------------------------------------------------------------------------------------------
// Every planner on the shared maps, through the pipeline that `vigil place` / `vigil plan` run.

constexpr std::size_t kSamples = 8000;

std::string describe(const std::vector<P>& points, std::size_t max = 10) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < points.size() && i < max; ++i) {
    std::snprintf(buf, sizeof buf, " (%.9g, %.9g)", points[i].x, points[i].y);
    s += buf;
  }
  return s;
}

struct MapCase {
  const char* file;  // under ../shared/maps
  std::vector<double> ranges;
};

// The first sample only one guard sees, and that guard: removing it must leave the sample unseen.
std::optional<std::pair<P, std::size_t>> private_sample(const CoverageOracle& o, const std::vector<P>& guards, Range r) {
  for (const P& p : o.sample(kSamples, 99)) {
    std::size_t viewers = 0, last = 0;
    for (std::size_t g = 0; g < guards.size() && viewers < 2; ++g)
      if (o.sees(guards[g], p, r)) ++viewers, last = g;
    if (viewers == 1) return std::make_pair(p, last);
  }
  return std::nullopt;
}

void check_map(const std::filesystem::path& shared, const MapCase& c) {
  const auto env = experiments::load_environment((shared / "maps" / c.file).string(), {}, {experiments::kPaperRelevance, 0});
  const CoverageOracle oracle(parts_of(env.workspace));
  EXPECT_NEAR(oracle.area(), env.workspace.area, 1e-6 * env.workspace.area) << c.file;
  bool control_done = false;
  for (const double d : c.ranges) {
    for (const std::string algorithm : {"cpp", "rds", "bp", "greedy", "tour"}) {
      for (const bool reduce : {false, true}) {
        if (algorithm == "tour" && reduce) continue;  // Part IV after a tour-aware plan: not a variant we run
        const auto t0 = std::chrono::steady_clock::now();
        nlohmann::json solution;
        experiments::PlacementSpec spec;
        spec.algorithm = algorithm;
        spec.range = {d, 24};
        spec.overrides = {{"reduce", reduce}};
        ASSERT_NO_THROW(solution = experiments::place_guards(env, spec)) << c.file << " " << algorithm << " d=" << d;
        const auto t1 = std::chrono::steady_clock::now();
        std::vector<P> guards;
        for (const auto& g : experiments::solution_guards(solution, "solution")) guards.push_back({g.x, g.y});
        const Range range{d, 24};
        const auto report = oracle.check(guards, range, kSamples, 42);
        const auto t2 = std::chrono::steady_clock::now();
        std::printf("oracle %-26s d=%-4g %-3s reduce=%d: %5zu guards, %zu/%zu unseen, %zu guards outside W (plan %.2f s, oracle %.2f s)\n",
                    c.file, d, algorithm.c_str(), reduce, guards.size(), report.unseen.size(), report.samples,
                    report.guards_outside.size(), std::chrono::duration<double>(t1 - t0).count(),
                    std::chrono::duration<double>(t2 - t1).count());
        EXPECT_EQ(report.samples, kSamples);
        EXPECT_TRUE(report.unseen.empty())
            << report.unseen.size() << " unseen:" << describe(report.unseen) << "\n  reproduce: vigil place "
            << (shared / "maps" / c.file).string() << " --algorithm " << algorithm << " --range " << d
            << " --seed 1 --relevance 0.05 " << (reduce ? "--reduce" : "--no-reduce") << " -o SOLUTION.json";
        EXPECT_TRUE(report.guards_outside.empty()) << c.file << " " << algorithm << ":" << describe(report.guards_outside);

        // The inspection tour of one plan per range (BP with Part IV): every segment of its path
        // lies in closed W by the oracle's segment test (shortest paths run vertex to vertex along
        // walls, so this exercises the grazing cases), and the path is closed.
        if (algorithm == "bp" && reduce) {
          experiments::add_tour(solution, env, {});
          const auto& path = solution.at("tour").at("path");
          ASSERT_GE(path.size(), 2u);
          EXPECT_EQ(path.front(), path.back()) << c.file << ": tour path not closed";
          std::size_t legs_outside = 0;
          for (std::size_t i = 0; i + 1 < path.size(); ++i) {
            const P a{path[i][0].get<double>(), path[i][1].get<double>()}, b{path[i + 1][0].get<double>(), path[i + 1][1].get<double>()};
            if (!oracle.segment_in_w(a, b)) {
              ++legs_outside;
              ADD_FAILURE() << c.file << " d=" << d << ": tour path segment " << i << " leaves W:" << describe({a, b});
            }
          }
          std::printf("oracle %-26s d=%-4g bp  reduce=1: tour path of %zu segments, %zu outside W\n", c.file, d,
                      path.size() - 1, legs_outside);
        }

        // Negative control, once per map and range: drop a guard that alone sees some point.
        if (control_done || guards.size() < 2) continue;
        const auto priv = private_sample(oracle, guards, range);
        ASSERT_TRUE(priv.has_value()) << c.file << ": no guard with a private sample";
        auto fewer = guards;
        fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(priv->second));
        const auto control = oracle.check(fewer, range, kSamples, 99);
        EXPECT_FALSE(control.unseen.empty()) << c.file << ": removing guard " << priv->second << " left nothing unseen";
        EXPECT_NE(std::find(control.unseen.begin(), control.unseen.end(), priv->first), control.unseen.end());
        // The production verification agrees that W is no longer covered.
        std::vector<geometry::Point> fewer_points;
        for (const P& g : fewer) fewer_points.push_back({g.x, g.y});
        EXPECT_FALSE(geometry::verify_coverage(env.workspace, *env.index, fewer_points, {d, 24}).complete());
        std::printf("oracle %-26s negative control: without guard %zu, %zu/%zu unseen\n", c.file, priv->second,
                    control.unseen.size(), control.samples);
        control_done = true;
      }
    }
  }
}

// One test per map and range, so that CTest can spread them over its workers. The Iron Harvest
// maps are the two smallest by free area (`vigil map info`: pol01 12,839 m^2, rus02 31,114 m^2).
TEST(OracleCoverage, DenseD4) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"dense.txt", {4.0}});
}
TEST(OracleCoverage, DenseD2) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"dense.txt", {2.0}});
}
TEST(OracleCoverage, PotholesD2) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"potholes.txt", {2.0}});
}
TEST(OracleCoverage, PotholesDInf) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"potholes.txt", {kInf}});
}
TEST(OracleCoverage, IronHarvestPol01D10) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"ironharvest/pol01_smoothed.txt", {10.0}});
}
TEST(OracleCoverage, IronHarvestPol01D5) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"ironharvest/pol01_smoothed.txt", {5.0}});
}
TEST(OracleCoverage, IronHarvestRus02D10) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"ironharvest/rus02_smoothed.txt", {10.0}});
}
TEST(OracleCoverage, IronHarvestRus02D5) {
  VIGIL_REQUIRE_SHARED(shared);
  check_map(shared, {"ironharvest/rus02_smoothed.txt", {5.0}});
}

// BP's sliver cases at d = 1 m, jobs that failed in the paper grid, all with 26,000-46,000 guards
// (about 30 s each). 2p04, seed 7 (no Part IV): the last step gave a guard to each piece of a
// group of sliver pieces above ε_A, and such a group held pieces that are empty on the grid;
// drawing a border point of one threw ("random_border_point on an empty region", fixed in
// d126103). 2p04, seed 14: Part III stalled on thin pieces from whose border points no view holds
// more than ε_A of them, and gave up after max_failures draws in a row; what is left now goes to
// the sliver step (793955c). rus02, seed 17 (with Part IV): two touching slivers, apart in the
// planned set's U, formed one piece above ε_A in the reduced set's, with no removed guard near
// to put back; Part IV now gives it a guard. Each must now finish, and the oracle checks the
// guards: 40,000 samples (one per 0.8-1.3 m^2 of W) and every guard in W.
TEST(OracleCoverage, IronHarvestBpSliverCasesD1) {
  VIGIL_REQUIRE_SHARED(shared);
  struct Case {
    const char* map;
    std::uint64_t seed;
    bool reduce;
  };
  for (const Case c : {Case{"2p04_smoothed.txt", 7, false}, Case{"2p04_smoothed.txt", 14, false},
                       Case{"rus02_smoothed.txt", 17, true}}) {
    const auto env = experiments::load_environment((shared / "maps/ironharvest" / c.map).string(), {},
                                                   {experiments::kPaperRelevance, 0});
    const CoverageOracle oracle(parts_of(env.workspace));
    EXPECT_NEAR(oracle.area(), env.workspace.area, 1e-6 * env.workspace.area) << c.map;
    // The planner alone (as the grid's jobs ran it before their raw-map check, which would add
    // a union of all views per case here).
    planners::PlanResult result;
    ASSERT_NO_THROW(result = planners::plan_guards("bp", {env.workspace, *env.index, {1.0, 24}, {{"reduce", c.reduce}}, c.seed}))
        << c.map << " bp seed " << c.seed;
    std::vector<P> guards;
    for (const auto& g : result.placement.guards) guards.push_back({g.x, g.y});
    EXPECT_GT(guards.size(), 20000u) << c.map << " seed " << c.seed;
    const auto report = oracle.check(guards, {1.0, 24}, 40000, 42);
    std::printf("oracle %s d=1 bp seed %llu reduce=%d: %zu guards, %zu/%zu unseen, %zu outside W\n", c.map,
                static_cast<unsigned long long>(c.seed), c.reduce, guards.size(), report.unseen.size(), report.samples,
                report.guards_outside.size());
    EXPECT_TRUE(report.unseen.empty()) << c.map << " seed " << c.seed << ": " << report.unseen.size()
                                       << " unseen:" << describe(report.unseen);
    EXPECT_TRUE(report.guards_outside.empty()) << c.map << " seed " << c.seed << ":" << describe(report.guards_outside);
  }
}

// ---------------------------------------------------------------------------------------------
// Plans checked in the map as given (issue 10 §1). `vigil place` / `vigil plan` plan in the W of
// the paper's filter (r = 5 cm) and, by default, repair the plan in the raw W. The oracle checks
// the raw W: its area against the oracle's own reader of the unfiltered map file, then coverage
// by 8,000 samples and every tour segment, in the raw W as vigil built it (snapped to the 1 nm
// grid, so that a path along a wall is not called outside by the snapping alone).

struct RawOutcome {
  std::size_t guards = 0, repair = 0, unseen = 0, outside = 0, segments = 0, segments_outside = 0;
};

RawOutcome check_raw(const std::filesystem::path& shared, const char* file, const std::string& algorithm, double d,
                     bool repair, bool inside_filter = false) {
  const auto path = (shared / "maps" / file).string();
  const auto env = experiments::load_environment(path, {}, {experiments::kPaperRelevance, 0, inside_filter});
  EXPECT_TRUE(env.filtered());
  const CoverageOracle raw_file({read_trivis_map(path)});
  EXPECT_NEAR(raw_file.area(), env.raw().area, 1e-6 * raw_file.area()) << file << ": raw W differs from the map file";
  const CoverageOracle oracle(parts_of(env.raw()));
  experiments::PlacementSpec spec;
  spec.algorithm = algorithm;
  spec.range = {d, 24};
  spec.repair = repair;
  nlohmann::json solution;
  EXPECT_NO_THROW(solution = experiments::place_guards(env, spec)) << file << " " << algorithm << " d=" << d;
  if (!solution.is_object()) return {};
  experiments::add_tour(solution, env, {});
  RawOutcome out;
  std::vector<P> guards;
  for (const auto& g : experiments::solution_guards(solution, "solution")) guards.push_back({g.x, g.y});
  out.guards = guards.size();
  out.repair = repair ? solution.at("raw_map").at("guards_repair").get<std::size_t>() : 0;
  const auto report = oracle.check(guards, {d, 24}, kSamples, 42);
  out.unseen = report.unseen.size();
  out.outside = report.guards_outside.size();
  const auto& tour = solution.at("tour").at("path");
  for (std::size_t i = 0; i + 1 < tour.size(); ++i) {
    const P a{tour[i][0].get<double>(), tour[i][1].get<double>()}, b{tour[i + 1][0].get<double>(), tour[i + 1][1].get<double>()};
    ++out.segments;
    out.segments_outside += !oracle.segment_in_w(a, b);
  }
  std::printf("raw-map %-26s d=%-4g %-3s filter=%s repair=%d: %4zu guards (%zu repair), %zu/%zu unseen, %zu guards outside, "
              "%zu/%zu tour segments outside\n",
              file, d, algorithm.c_str(), inside_filter ? "inside" : "paper", repair, out.guards, out.repair, out.unseen, kSamples, out.outside,
              out.segments_outside, out.segments);
  // The pipeline's own account agrees with the oracle's verdict.
  const auto& raw_map = solution.at("raw_map");
  EXPECT_EQ(raw_map.at("coverage").at("complete").get<bool>(), repair || out.unseen == 0) << file;
  if (repair) {
    EXPECT_TRUE(raw_map.at("tour").at("valid").get<bool>()) << file;
  }
  return out;
}

void expect_valid_in_raw(const std::filesystem::path& shared, const char* file, const std::string& algorithm, double d) {
  const auto out = check_raw(shared, file, algorithm, d, true);
  EXPECT_EQ(out.unseen, 0u) << file << " " << algorithm << " d=" << d;
  EXPECT_EQ(out.outside, 0u) << file << " " << algorithm << " d=" << d;
  EXPECT_EQ(out.segments_outside, 0u) << file << " " << algorithm << " d=" << d;
}

// The acceptance cases of issue 10 §1 (`vigil plan` with defaults).
TEST(OracleRawMap, DenseBpD4Repaired) {
  VIGIL_REQUIRE_SHARED(shared);
  expect_valid_in_raw(shared, "dense.txt", "bp", 4.0);
}
TEST(OracleRawMap, PotholesRdsD2Repaired) {
  VIGIL_REQUIRE_SHARED(shared);
  expect_valid_in_raw(shared, "potholes.txt", "rds", 2.0);
}
TEST(OracleRawMap, IronHarvestCppAndBpD10Repaired) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const char* file : {"ironharvest/pol01_smoothed.txt", "ironharvest/rus02_smoothed.txt"})
    for (const std::string algorithm : {"cpp", "bp"}) expect_valid_in_raw(shared, file, algorithm, 10.0);
}
// The inside filter keeps W inside the raw W, so even without a repair no guard stands in an
// obstacle and no tour leg crosses one (what it cuts off may still go unseen).
TEST(OracleRawMap, InsideFilterToursStayInTheRawMap) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const char* file : {"dense.txt", "potholes.txt"}) {
    const auto out = check_raw(shared, file, "bp", file[0] == 'd' ? 4.0 : 2.0, false, true);
    EXPECT_EQ(out.outside, 0u) << file;
    EXPECT_EQ(out.segments_outside, 0u) << file;
  }
}
// The control: without the repair, the paper's procedure leaves points of the real free space
// unseen or runs the tour through real obstacles on dense (measured: 0.34 m^2 unseen, 3 legs).
TEST(OracleRawMap, DenseBpD4WithoutRepairFailsInTheRawMap) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto out = check_raw(shared, "dense.txt", "bp", 4.0, false);
  EXPECT_GT(out.unseen + out.outside + out.segments_outside, 0u);
}

// ---------------------------------------------------------------------------------------------
// The tour-aware planner (issue 12 §3) on generated maps: every plan exactly covered by the
// oracle's 8,000 samples (plan_guards has verified it with the region machinery already), the
// same guards for the same seed, and a final tour, computed as the pipeline computes it, never
// longer than the start set's (the same start planner and seed) toured the same way.

// A placement of `algorithm` with the spec's other members (command, repair) at their defaults:
// assigned rather than aggregate-initialised, which -Wmissing-field-initializers flags.
experiments::PlacementSpec placement(const std::string& algorithm, const geometry::RangeModel& range,
                                     const nlohmann::json& overrides, std::uint64_t seed) {
  experiments::PlacementSpec spec;
  spec.algorithm = algorithm;
  spec.range = range;
  spec.overrides = overrides;
  spec.seed = seed;
  return spec;
}

double pipeline_tour_length(const experiments::Environment& env, const nlohmann::json& solution) {
  nlohmann::json toured = solution;
  experiments::add_tour(toured, env, {});
  return toured.at("tour").at("length").get<double>();
}

TEST(OracleTourPlanner, GeneratedMapsCoveredAndNeverLongerThanItsStart) {
  std::size_t shorter = 0, runs = 0;
  for (const std::string spec : {"generated:office:1", "generated:maze:3", "generated:hall:2"}) {
    const auto env = experiments::load_environment(spec, {}, {experiments::kPaperRelevance, 0});
    const CoverageOracle oracle(parts_of(env.workspace));
    for (const double d : {4.0, kInf}) {
      for (const std::uint64_t seed : {1u, 2u, 3u}) {
        for (const std::string start : {"greedy", "bp"}) {
          const experiments::PlacementSpec spec_tour = placement("tour", {d, 24}, {{"start", start}}, seed);
          const experiments::PlacementSpec spec_start = placement(start, {d, 24}, nlohmann::json::object(), seed);
          nlohmann::json planned, again, started;
          ASSERT_NO_THROW(planned = experiments::place_guards(env, spec_tour)) << spec << " d=" << d << " seed " << seed;
          again = experiments::place_guards(env, spec_tour);
          started = experiments::place_guards(env, spec_start);
          EXPECT_EQ(planned.at("guards"), again.at("guards")) << spec << ": not deterministic";
          std::vector<P> guards;
          for (const auto& g : experiments::solution_guards(planned, "solution")) guards.push_back({g.x, g.y});
          const auto report = oracle.check(guards, {d, 24}, kSamples, 42);
          EXPECT_TRUE(report.unseen.empty()) << spec << " d=" << d << " seed " << seed << " start " << start << ": "
                                             << report.unseen.size() << " unseen:" << describe(report.unseen);
          EXPECT_TRUE(report.guards_outside.empty()) << spec << ":" << describe(report.guards_outside);
          const double final_length = pipeline_tour_length(env, planned);
          const double start_length = pipeline_tour_length(env, started);
          const auto& stats = planned.at("stats").at("planner");
          // The planner's own record of its start is the start planner's plan and tour.
          EXPECT_EQ(stats.at("start_guards").get<std::size_t>(), started.at("guards").size()) << spec;
          EXPECT_DOUBLE_EQ(stats.at("start_length").get<double>(), start_length) << spec;
          EXPECT_DOUBLE_EQ(stats.at("final_length").get<double>(), final_length) << spec;
          EXPECT_LE(final_length, start_length) << spec << " d=" << d << " seed " << seed << " start " << start;
          shorter += final_length < start_length;
          ++runs;
          std::printf("tour %-20s d=%-4g seed %llu start %-6s: %3zu guards (start %3zu), tour %.3f m (start %.3f m)\n",
                      spec.c_str(), d, static_cast<unsigned long long>(seed), start.c_str(), guards.size(),
                      started.at("guards").size(), final_length, start_length);
        }
      }
    }
  }
  EXPECT_GT(shorter, runs / 2) << "the planner should usually shorten its start's tour";
}

// Greedy's pruning and 2-for-1 swaps (README "Beyond the paper"): on generated maps at d = 4 and
// inf, every set is exactly covered by the oracle's count, the same seed gives the same guards,
// and the swaps (which run after the same greedy core, on the same random stream) never leave more
// guards than pruning alone and do swap somewhere.
TEST(OracleGreedy, SwapsStayCoveredDeterministicAndNeverAddGuards) {
  std::uint64_t swaps = 0;
  for (const std::string spec : {"generated:office:1", "generated:maze:3", "generated:hall:2"}) {
    const auto env = experiments::load_environment(spec, {}, {experiments::kPaperRelevance, 0});
    const CoverageOracle oracle(parts_of(env.workspace));
    for (const double d : {4.0, kInf}) {
      for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const experiments::PlacementSpec with = placement("greedy", {d, 24}, nlohmann::json::object(), seed);
        const experiments::PlacementSpec without = placement("greedy", {d, 24}, {{"swap_partners", 0}}, seed);
        nlohmann::json planned, again, pruned;
        ASSERT_NO_THROW(planned = experiments::place_guards(env, with)) << spec << " d=" << d << " seed " << seed;
        again = experiments::place_guards(env, with);
        pruned = experiments::place_guards(env, without);
        EXPECT_EQ(planned.at("guards"), again.at("guards")) << spec << ": not deterministic";
        EXPECT_LE(planned.at("guards").size(), pruned.at("guards").size()) << spec << " d=" << d << " seed " << seed;
        const auto& stats = planned.at("stats").at("planner");
        EXPECT_FALSE(stats.at("swap_fallback").get<bool>()) << spec;
        EXPECT_EQ(pruned.at("stats").at("planner").at("swaps").get<std::uint64_t>(), 0u);
        swaps += stats.at("swaps").get<std::uint64_t>();
        for (const auto* solution : {&planned, &pruned}) {
          std::vector<P> guards;
          for (const auto& g : experiments::solution_guards(*solution, "solution")) guards.push_back({g.x, g.y});
          const auto report = oracle.check(guards, {d, 24}, kSamples, 42);
          EXPECT_TRUE(report.unseen.empty()) << spec << " d=" << d << " seed " << seed << ": " << report.unseen.size()
                                             << " unseen:" << describe(report.unseen);
          EXPECT_TRUE(report.guards_outside.empty()) << spec << ":" << describe(report.guards_outside);
        }
        std::printf("greedy %-20s d=%-4g seed %llu: %3zu guards (%zu without swaps, %llu swaps)\n", spec.c_str(), d,
                    static_cast<unsigned long long>(seed), planned.at("guards").size(), pruned.at("guards").size(),
                    static_cast<unsigned long long>(stats.at("swaps").get<std::uint64_t>()));
      }
    }
  }
  EXPECT_GT(swaps, 0u) << "no pair was ever replaced by one guard";
}

// The case that failed exact verification while the planner trusted the components of one union
// (touching pieces of what no guard sees were counted apart): dense, d = 4, seed 3, rounds = 8.
TEST(OracleTourPlanner, DenseD4Seed3StaysCovered) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto env = experiments::load_environment((shared / "maps/dense.txt").string(), {}, {experiments::kPaperRelevance, 0});
  const CoverageOracle oracle(parts_of(env.workspace));
  for (const int rounds : {4, 8}) {
    nlohmann::json solution;
    ASSERT_NO_THROW(solution = experiments::place_guards(env, placement("tour", {4.0, 24}, {{"rounds", rounds}}, 3))) << rounds;
    EXPECT_FALSE(solution.at("stats").at("planner").at("fallback_to_start").get<bool>());
    std::vector<P> guards;
    for (const auto& g : experiments::solution_guards(solution, "solution")) guards.push_back({g.x, g.y});
    const auto report = oracle.check(guards, {4.0, 24}, kSamples, 42);
    EXPECT_TRUE(report.unseen.empty()) << report.unseen.size() << " unseen:" << describe(report.unseen);
  }
}

// A workspace of two parts has no closed tour: the planner returns its start set, as it is.
TEST(OracleTourPlanner, TwoPartsReturnTheStartSet) {
  const auto w = test::workspace_of(test::rect(0, 0, 10, 4), {test::rect(4, 0, 6, 4)});
  ASSERT_EQ(w.polygons.size(), 2u);  // the wall across the room cuts W in two
  const geometry::VisibilityIndex index(w.polygons);
  const auto start = planners::plan_guards("greedy", {w, index, {4.0, 24}, {}, 1});
  const auto result = planners::plan_guards("tour", {w, index, {4.0, 24}, {}, 1});
  EXPECT_EQ(result.placement.guards, start.placement.guards);
  EXPECT_TRUE(result.placement.stats.at("planner").at("fallback_to_start").get<bool>());
  EXPECT_TRUE(result.placement.stats.at("planner").contains("no_tour"));
}

TEST(OracleTourPlanner, RejectsBadParameters) {
  const auto env = experiments::load_environment("generated:office:1", {}, {experiments::kPaperRelevance, 0});
  for (const nlohmann::json& params : {nlohmann::json{{"start", "rds"}}, nlohmann::json{{"rounds", -1}},
                                       nlohmann::json{{"steps", 0}}, nlohmann::json{{"tsp_kicks", -2}}})
    EXPECT_THROW(experiments::place_guards(env, placement("tour", {4.0, 24}, params, 1)), planners::ParamError) << params.dump();
}

}  // namespace
}  // namespace vigil::oracle
