// Polygon filter (Algorithm 1, ALGORITHMS.md §2): removes low-relevance vertices, never below 3
// per ring, never by making rings cross or touch, and keeps the area within the paper's 1 %.

#include <gtest/gtest.h>


#include "geometry/map/filter.hpp"
#include "geometry/map/generate.hpp"
#include "test_support.hpp"

namespace vigil::geometry {
namespace {

const Ring kSquare{{0, 0}, {10, 0}, {10, 10}, {0, 10}};

TEST(MapFilter, CollinearVertexGoesWithTinyThreshold) {
  const Map m{"m", {{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{1, 1}, {1, 3}, {1, 4}, {2, 4}}}};
  ASSERT_NO_THROW(validate_map(m, "m"));
  FilterReport report;
  const Map f = filter_map(m, {1e-12}, &report);
  EXPECT_EQ(f.border, kSquare);
  EXPECT_EQ(f.holes[0], (Ring{{1, 1}, {1, 4}, {2, 4}}));
  EXPECT_EQ(report.vertices_before, 9);
  EXPECT_EQ(report.vertices_after, 7);
  EXPECT_EQ(report.area_before, report.area_after);
  EXPECT_EQ(report.max_displacement, 0.0);
}

TEST(MapFilter, NothingBelowThresholdNothingRemoved) {
  const Map m{"m", kSquare, {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}};
  FilterReport report;
  const Map f = filter_map(m, {0.05}, &report);
  EXPECT_EQ(f.border, m.border);
  EXPECT_EQ(f.holes, m.holes);
  EXPECT_EQ(report.vertices_after, report.vertices_before);
}

TEST(MapFilter, TiesGoToLowestIndexAndRingsKeepThree) {
  // All four corners have the same K; the first one goes, then the ring is a triangle.
  const Map m{"m", kSquare, {}};
  const Map f = filter_map(m, {100.0});
  EXPECT_EQ(f.border, (Ring{{10, 0}, {10, 10}, {0, 10}}));
}

TEST(MapFilter, RingsNeverBelowThree) {
  for (const std::string& kind : generator_kinds()) {
    SCOPED_TRACE(kind);
    const Map m = generate_map(kind, 3);
    const Map f = filter_map(m, {1e9});
    EXPECT_GE(f.border.size(), 3u);
    for (const Ring& h : f.holes) EXPECT_GE(h.size(), 3u);
    EXPECT_NO_THROW(validate_map(f, "filtered"));
  }
}

TEST(MapFilter, SkipsRemovalThatWouldCutAHole) {
  // The border vertex (5, -0.02) has K of about 8e-5, but its chord y = 0 would pass above the
  // hole's lowest vertex (5, -0.01) and cut the hole.
  const Map m{"m", {{0, 0}, {5, -0.02}, {10, 0}, {10, 10}, {0, 10}}, {{{5, -0.01}, {4.5, 1}, {5.5, 1}}}};
  ASSERT_NO_THROW(validate_map(m, "m"));
  FilterReport report;
  const Map f = filter_map(m, {0.05}, &report);
  EXPECT_EQ(f.border, m.border);
  EXPECT_EQ(f.holes, m.holes);
  EXPECT_GE(report.skipped, 1);
}

TEST(MapFilter, SkipsRemovalThatWouldSelfIntersect) {
  // A spike from the top wall reaches below y = 0, where the chord replacing (5, -0.02) would run.
  const Map m{"m", {{0, 0}, {5, -0.02}, {10, 0}, {10, 10}, {5.1, 10}, {5, -0.01}, {4.9, 10}, {0, 10}}, {}};
  ASSERT_NO_THROW(validate_map(m, "m"));
  FilterReport report;
  const Map f = filter_map(m, {0.05}, &report);
  EXPECT_NE(std::find(f.border.begin(), f.border.end(), Point{5, -0.02}), f.border.end());
  EXPECT_NO_THROW(validate_map(f, "f"));
  EXPECT_GE(report.skipped, 1);
}

TEST(MapFilter, SkipsRemovalThatWouldSwallowAHole) {
  // A tiny hole sits inside the triangle cut off by removing (5, -0.1); no edge would cross.
  const Map m{"m", {{0, 0}, {5, -0.1}, {10, 0}, {10, 10}, {0, 10}}, {{{5, -0.05}, {4.9, -0.02}, {5.1, -0.02}}}};
  ASSERT_NO_THROW(validate_map(m, "m"));
  const Map f = filter_map(m, {0.05});
  EXPECT_EQ(f.border, m.border);
}

TEST(MapFilter, DisplacementCap) {
  const Map m{"m", {{0, 0}, {5, -0.02}, {10, 0}, {10, 10}, {0, 10}}, {}};
  FilterReport report;
  filter_map(m, {0.05}, &report);
  EXPECT_EQ(report.vertices_after, 4);
  EXPECT_NEAR(report.max_displacement, 0.02, 1e-12);
  FilterOptions capped;
  capped.max_displacement = 0.01;
  filter_map(m, capped, &report);
  EXPECT_EQ(report.vertices_after, 5);
}

TEST(MapFilter, GeneratedMapsStayValid) {
  for (const std::string& kind : generator_kinds())
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const Map m = generate_map(kind, seed);
      for (double r : {0.05, 0.5, 5.0}) EXPECT_NO_THROW(validate_map(filter_map(m, {r}), "f"));
    }
}

TEST(MapFilterShared, DenseAndPotholes) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const char* name : {"dense.txt", "potholes.txt"}) {
    SCOPED_TRACE(name);
    const Map m = load_map(shared / "maps" / name);
    FilterReport report;
    const Map f = filter_map(m, {0.05}, &report);
    EXPECT_NO_THROW(validate_map(f, "f"));
    EXPECT_LT(report.vertices_after, report.vertices_before);
    EXPECT_EQ(report.vertices_after, map_info(f).vertices);
    EXPECT_LT(std::abs(report.area_after - report.area_before), 0.01 * report.area_before);
    EXPECT_GT(report.max_displacement, 0.0);
    EXPECT_LT(report.max_displacement, 1.0);
    EXPECT_EQ(f.holes.size(), m.holes.size());
  }
}

// Timing of the filter on these maps is measured in experiments/bench/bm_map.cpp, not here.
TEST(MapFilterShared, LargeMapsStayValidAndClose) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const char* name : {"rus06_smoothed.txt", "endmaps_smoothed.txt", "4p03_smoothed.txt"}) {
    SCOPED_TRACE(name);
    const Map m = load_map(shared / "maps" / "ironharvest" / name);
    FilterReport report;
    const Map f = filter_map(m, {0.5}, &report);
    EXPECT_NO_THROW(validate_map(f, name));
    EXPECT_LT(report.vertices_after, report.vertices_before);
    EXPECT_LT(std::abs(report.area_after - report.area_before), 0.01 * report.area_before);
  }
}

}  // namespace
}  // namespace vigil::geometry
