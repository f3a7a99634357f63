// Polygon filter (Algorithm 1, ALGORITHMS.md §2): removes low-relevance vertices, never below 3
// per ring, never by making rings cross or touch, and keeps the area within the paper's 1 %.

#include <gtest/gtest.h>


#include <set>

#include "geometry/map/filter.hpp"
#include "geometry/map/generate.hpp"
#include "test_support.hpp"
#include "tests/coverage_oracle.hpp"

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

// ---------------------------------------------------------------------------------------------
// The inside variant (issue 10 §1): the filtered free space lies in the map's free space and
// within r of it. Checked with the coverage oracle's own point location and segment test
// (tests/coverage_oracle.hpp, no vigil geometry), and distances computed here.

oracle::Part part_of(const Map& m) {
  oracle::Part part;
  for (const Point& v : m.border) part.outer.push_back({v.x, v.y});
  for (const Ring& h : m.holes) {
    part.holes.emplace_back();
    for (const Point& v : h) part.holes.back().push_back({v.x, v.y});
  }
  return part;
}

double point_segment_distance(Point p, Point a, Point b) {
  const long double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  long double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp<long double>(t, 0, 1);
  return static_cast<double>(std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y));
}

struct InsideCheck {
  std::size_t edges_outside = 0, samples_outside = 0, foreign_vertices = 0;
  double hausdorff = 0;  // farthest original vertex from its filtered ring
};

InsideCheck check_inside(const Map& raw, const Map& filtered) {
  InsideCheck c;
  const oracle::CoverageOracle raw_w({part_of(raw)});
  const oracle::CoverageOracle filtered_w({part_of(filtered)});
  std::set<std::pair<double, double>> raw_vertices;
  auto rings = [](const Map& m) {
    std::vector<const Ring*> r{&m.border};
    for (const Ring& h : m.holes) r.push_back(&h);
    return r;
  };
  for (const Ring* ring : rings(raw))
    for (const Point& v : *ring) raw_vertices.insert({v.x, v.y});
  const auto raw_rings = rings(raw), filtered_rings = rings(filtered);
  for (std::size_t r = 0; r < filtered_rings.size(); ++r) {
    const Ring& f = *filtered_rings[r];
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Point a = f[i], b = f[(i + 1) % f.size()];
      c.foreign_vertices += !raw_vertices.count({a.x, a.y});
      c.edges_outside += !raw_w.segment_in_w({a.x, a.y}, {b.x, b.y});
    }
    for (const Point& v : *raw_rings[r]) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < f.size(); ++i) best = std::min(best, point_segment_distance(v, f[i], f[(i + 1) % f.size()]));
      c.hausdorff = std::max(c.hausdorff, best);
    }
  }
  for (const oracle::P& p : filtered_w.sample(2000, 5)) c.samples_outside += !raw_w.in_w(p);
  return c;
}

FilterOptions inside_options(double r) {
  FilterOptions o{r};
  o.inside = true;
  o.max_displacement = r;
  return o;
}

TEST(MapFilterInside, GeneratedMapsStayInsideAndClose) {
  for (const std::string& kind : generator_kinds())
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const Map m = generate_map(kind, seed);
      for (double r : {0.05, 0.5}) {
        SCOPED_TRACE(kind + " seed " + std::to_string(seed) + " r " + std::to_string(r));
        FilterReport report;
        const Map f = filter_map(m, inside_options(r), &report);
        EXPECT_NO_THROW(validate_map(f, "f"));
        EXPECT_LE(report.area_after, report.area_before);
        const auto c = check_inside(m, f);
        EXPECT_EQ(c.foreign_vertices, 0u);
        EXPECT_EQ(c.edges_outside, 0u);
        EXPECT_EQ(c.samples_outside, 0u);
        EXPECT_LE(c.hausdorff, r * (1 + 1e-9));
      }
    }
}

TEST(MapFilterInside, RightTurnsAreKeptLeftTurnsGo) {
  // A square room (border counter-clockwise, free space on its left) with a bump of the bottom
  // wall up into the room at (5, 0.01): a right turn, whose removal would add the bump (obstacle)
  // to the free space; and with a dent down to (5, -0.01): a left turn, whose removal cuts free
  // space off. K = 2 sqrt(25 + 1e-4) - 10 = 2e-5 m is far below r in both cases.
  const Map bump{"m", {{0, 0}, {5, 0.01}, {10, 0}, {10, 10}, {0, 10}}, {}};
  const Map dent{"m", {{0, 0}, {5, -0.01}, {10, 0}, {10, 10}, {0, 10}}, {}};
  ASSERT_NO_THROW(validate_map(bump, "bump"));
  ASSERT_NO_THROW(validate_map(dent, "dent"));
  EXPECT_EQ(filter_map(bump, inside_options(0.05)).border.size(), 5u);  // kept
  EXPECT_EQ(filter_map(dent, inside_options(0.05)).border.size(), 4u);  // removed
  EXPECT_EQ(filter_map(bump, {0.05}).border.size(), 4u);                // the paper's filter removes both
  EXPECT_EQ(filter_map(dent, {0.05}).border.size(), 4u);
  // The same for a hole (clockwise, free space on its left, i.e. outside the hole).
  const Map hole{"m", kSquare, {{{4, 4}, {4, 6}, {5, 6.01}, {6, 6}, {6, 4}}}};
  ASSERT_NO_THROW(validate_map(hole, "hole"));
  EXPECT_EQ(filter_map(hole, inside_options(0.05)).holes[0].size(), 5u);  // the hole's bump out: kept
  EXPECT_EQ(filter_map(hole, {0.05}).holes[0].size(), 4u);
}

TEST(MapFilterInsideShared, EveryRealMapStaysInsideAndClose) {
  VIGIL_REQUIRE_SHARED(shared);
  std::vector<std::filesystem::path> files{shared / "maps" / "dense.txt", shared / "maps" / "potholes.txt"};
  for (const char* name : {"pol01_smoothed.txt", "rus02_smoothed.txt", "rus06_smoothed.txt"})
    files.push_back(shared / "maps" / "ironharvest" / name);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const Map m = load_map(file);
    FilterReport report;
    const Map f = filter_map(m, inside_options(0.05), &report);
    EXPECT_NO_THROW(validate_map(f, "f"));
    // On the smoothed Iron Harvest maps every vertex the paper's filter removes is farther than
    // r from its chord (long walls: a detour K < r over an edge of length L moves the wall by up
    // to sqrt(K L / 2)), so the inside variant keeps them all; dense and potholes lose a few.
    EXPECT_LE(report.vertices_after, report.vertices_before);
    if (file.filename() == "dense.txt" || file.filename() == "potholes.txt") {
      EXPECT_LT(report.vertices_after, report.vertices_before);
    }
    const auto c = check_inside(m, f);
    EXPECT_EQ(c.foreign_vertices, 0u);
    EXPECT_EQ(c.edges_outside, 0u);
    EXPECT_EQ(c.samples_outside, 0u);
    EXPECT_LE(c.hausdorff, 0.05 * (1 + 1e-9));
  }
  // The control: the paper's filter moves walls into obstacles on dense, and the check sees it.
  const Map dense = load_map(shared / "maps" / "dense.txt");
  const auto paper = check_inside(dense, filter_map(dense, {0.05}));
  EXPECT_GT(paper.edges_outside + paper.samples_outside, 0u);
  EXPECT_GT(paper.hausdorff, 0.05);
}

}  // namespace
}  // namespace vigil::geometry
