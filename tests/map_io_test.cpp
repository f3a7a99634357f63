// TriVis map reading, writing and validation: every rejected input names its problem and line,
// cleaning warns, writing round-trips exactly, and map_info matches ../shared/maps/README.md.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/input_error.hpp"
#include "common/random.hpp"
#include "geometry/map/map.hpp"
#include "test_support.hpp"

namespace vigil::geometry {
namespace {

// Expects parse_map(text) to fail on `line` with a problem containing `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  try {
    parse_map(text, "t.txt");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "t.txt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.problem().find(what), std::string::npos) << "got: " << e.what() << "\nwanted: " << what;
  }
}

const std::string kSquare = "[SCALE]\n1\n[BORDER]\n0 0\n10 0\n10 10\n0 10\n";  // lines 1-7

TEST(MapParse, MinimalMap) {
  const Map m = parse_map(kSquare, "dir/square.txt");
  EXPECT_EQ(m.name, "square");
  EXPECT_EQ(m.border, (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  EXPECT_TRUE(m.holes.empty());
}

TEST(MapParse, TokensNotLines) {
  const Map m = parse_map("  [SCALE] 0.5 [BORDER] 0\t0 20\r\n0 20\n\n20 0 20 [OBSTACLE] 2 2 2 4\n4 4", "t");
  EXPECT_EQ(m.border, (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  ASSERT_EQ(m.holes.size(), 1u);
  EXPECT_LT(signed_area(m.holes[0]), 0);
  EXPECT_DOUBLE_EQ(map_info(m).free_area, 100 - 0.5);
}

TEST(MapParse, EitherOrientationAccepted) {
  const Map m = parse_map("[SCALE] 1 [BORDER] 0 0 0 10 10 10 10 0 [OBSTACLE] 2 2 4 2 4 4 [OBSTACLE] 6 6 6 8 8 8", "t");
  EXPECT_GT(signed_area(m.border), 0);
  ASSERT_EQ(m.holes.size(), 2u);
  for (const Ring& h : m.holes) EXPECT_LT(signed_area(h), 0);
  EXPECT_NO_THROW(validate_map(m, "t"));
  // Reversal keeps the vertices: the CW border 0 0, 0 10, 10 10, 10 0 becomes CCW.
  EXPECT_EQ(m.border, (Ring{{10, 0}, {10, 10}, {0, 10}, {0, 0}}));
}

TEST(MapParse, ScientificAndSignedNumbers) {
  const Map m = parse_map("[SCALE] 1e-2 [BORDER] -1e2 +0 1E3 0 1000 1000.0 -100 1000", "t");
  EXPECT_EQ(m.border[0], (Point{-1, 0}));
  EXPECT_EQ(m.border[2], (Point{10, 10}));
}

TEST(MapParseErrors, FileStructure) {
  expect_error("", 0, "empty file");
  expect_error(" \n\t\n", 0, "empty file");
  expect_error("[SCALE]\n1\n", 0, "missing [BORDER]");
  expect_error(kSquare + "[BORDER]\n0 0\n1 0\n1 1\n", 8, "repeated [BORDER] (first on line 3)");
  expect_error("[SCALE] 1\n[OBSTACLE]\n1 1 2 1 2 2\n[BORDER]\n0 0 10 0 10 10\n", 2, "[OBSTACLE] before [BORDER]");
  expect_error("[SCALE] 1\n[BORDER]\n0 0\n1 0\n", 2, "border has 2 vertices, needs at least 3");
  expect_error(kSquare + "\n[OBSTACLE]\n", 9, "obstacle 1 has 0 vertices, needs at least 3");
  expect_error(kSquare + "[OBSTACLE]\n1 1 2 1 2 2\n[OBSTACLE]\n[OBSTACLE]\n3 3 4 3 4 4\n", 10,
               "obstacle 2 has 0 vertices");
  expect_error("[SCALE] 1\n5\n[BORDER] 0 0 1 0 1 1\n", 2, "coordinate outside a [BORDER] or [OBSTACLE] section");
}

TEST(MapParseErrors, Tokens) {
  expect_error(kSquare + "abc 1\n", 8, "not a number: 'abc'");
  expect_error(kSquare + "1abc 1\n", 8, "not a number: '1abc'");
  expect_error(kSquare + "1,5 1\n", 8, "not a number: '1,5'");
  expect_error(kSquare + "0x10 1\n", 8, "not a number: '0x10'");
  expect_error(kSquare + "+-1 1\n", 8, "not a number: '+-1'");
  expect_error(kSquare + "# comment\n", 8, "not a number: '#'");
  expect_error(kSquare + "[FOO]\n", 8, "unknown section [FOO]");
  expect_error(kSquare + "[INFO]\n", 8, "unknown section [INFO]");
  expect_error("[SCALE] 1\n[border]\n0 0 1 0 1 1\n", 2, "unknown section [border] (section names are upper case)");
  expect_error(kSquare + std::string("\x01\xff", 2) + "\n", 8, "not a number: '\\x01\\xff'");
}

TEST(MapParseErrors, Coordinates) {
  expect_error(kSquare + "[OBSTACLE]\ninf 1\n", 9, "non-finite coordinate 'inf'");
  expect_error(kSquare + "[OBSTACLE]\n1 nan\n", 9, "non-finite coordinate 'nan'");
  expect_error(kSquare + "[OBSTACLE]\n1 -infinity\n", 9, "non-finite coordinate '-infinity'");
  expect_error(kSquare + "[OBSTACLE]\n1e999 1\n", 9, "coordinate '1e999' is out of range");
  expect_error("[SCALE] 1e300\n[BORDER]\n0 0\n1e300 0\n", 4, "coordinate '1e300' times [SCALE] is not finite");
  expect_error("[SCALE] 1\n[BORDER]\n0 0\n2e9 0\n0 1\n", 4, "exceeds the limit of 1e+09 m");
  expect_error("[SCALE] 100\n[BORDER]\n0 0\n1e8 0\n0 1\n", 4, "coordinate 1e+10 m exceeds the limit");
  expect_error("[SCALE] 1\n[BORDER]\n0 0\n10 0\n10 10\n0\n", 6, "odd number of coordinates in border (7 numbers)");
  expect_error(kSquare + "[OBSTACLE]\n1 1\n2 1\n2\n[OBSTACLE]\n", 11, "odd number of coordinates in obstacle 1 (5 numbers)");
  // Tiny values underflow to (sub)normals and are accepted, not reported as out of range.
  EXPECT_NO_THROW(parse_map("[SCALE] 1 [BORDER] 1e-400 0 10 0 10 10 0 10", "t"));
}

TEST(MapParseErrors, Scale) {
  expect_error("[BORDER]\n0 0\n10 0\n10 10\n", 2, "missing [SCALE] before the first coordinate");
  expect_error("[SCALE]\n0\n[BORDER]\n0 0 1 0 1 1\n", 2, "[SCALE] must be positive, got 0");
  expect_error("[SCALE]\n-0.01\n[BORDER]\n0 0 1 0 1 1\n", 2, "[SCALE] must be positive, got -0.01");
  expect_error("[SCALE]\ncm\n[BORDER]\n0 0 1 0 1 1\n", 2, "[SCALE] value 'cm' is not a number");
  expect_error("[SCALE]\ninf\n[BORDER]\n0 0 1 0 1 1\n", 2, "[SCALE] value 'inf' is not finite");
  expect_error("[SCALE]\n[BORDER]\n0 0 1 0 1 1\n", 1, "[SCALE] has no value");
  expect_error("[SCALE]", 1, "[SCALE] has no value");
  expect_error("[BORDER]\n0 0\n10 0\n10 10\n[SCALE]\n1\n", 5, "[SCALE] must come before the first coordinate (line 2)");
  expect_error("[SCALE] 1\n[SCALE] 1\n[BORDER] 0 0 1 0 1 1\n", 2, "repeated [SCALE] (first on line 1)");
  expect_error(kSquare + "[SCALE] 2\n", 8, "repeated [SCALE] (first on line 1)");
}

TEST(MapParseErrors, RingGeometry) {
  // Bow tie: edge 0-1 (line 3) crosses edge 2-3 (line 5).
  expect_error("[SCALE] 1\n[BORDER]\n0 0\n10 10\n10 0\n0 10\n", 5, "border is self-intersecting");
  // Edges are named by their vertices' lines, whichever way the ring ran in the file.
  expect_error(kSquare + "[OBSTACLE]\n1 1\n2 1\n2 2\n[OBSTACLE]\n3 3\n5 3\n3 5\n5 5\n", 14,
               "obstacle 2 is self-intersecting: the edge between lines 14 and 15 meets the edge between lines 13 and 16");
  // A ring that touches itself at a repeated (non-consecutive) vertex.
  expect_error("[SCALE] 1\n[BORDER]\n0 0\n4 0\n2 2\n4 4\n0 4\n2 2\n", 7,
               "border is self-intersecting: the edge between lines 7 and 8 meets the edge between lines 4 and 5");
  expect_error(kSquare + "[OBSTACLE]\n1 1\n2 1\n3 1\n", 8, "obstacle 1 has zero area: all its vertices are collinear");
  expect_error(kSquare + "[OBSTACLE]\n1 1\n1 1\n2 2\n", 8, "obstacle 1 has fewer than 3 distinct vertices");
  expect_error(kSquare + "[OBSTACLE]\n1 1\n2 2\n1 1\n2 2\n", 8, "obstacle 1 has fewer than 3 distinct vertices");
}

TEST(MapParseErrors, HolePlacement) {
  expect_error(kSquare + "[OBSTACLE]\n11 1\n12 1\n12 2\n", 8, "obstacle 1 lies outside the border");
  expect_error(kSquare + "[OBSTACLE]\n9 1\n11 1\n11 2\n9 2\n", 11,
               "obstacle 1 crosses the border: the edge between lines 11 and 12 meets the edge between lines 5 and 6");
  expect_error(kSquare + "[OBSTACLE]\n5 5\n10 5\n5 6\n", 10, "obstacle 1 touches the border");
  expect_error(kSquare + "[OBSTACLE]\n0 0\n2 1\n1 2\n", 9, "obstacle 1 touches the border");
  const std::string hole1 = kSquare + "[OBSTACLE]\n1 1\n4 1\n4 4\n1 4\n";  // lines 8-12
  expect_error(hole1 + "[OBSTACLE]\n3 3\n6 3\n6 6\n3 6\n", 14, "obstacle 2 crosses obstacle 1");
  expect_error(hole1 + "[OBSTACLE]\n4 2\n6 2\n6 3\n", 14,
               "obstacle 2 touches obstacle 1: the edge between lines 14 and 15 meets the edge between lines 10 and 11");
  expect_error(hole1 + "[OBSTACLE]\n4 1\n6 1\n6 3\n", 14, "obstacle 2 touches obstacle 1");
  expect_error(hole1 + "[OBSTACLE]\n2 2\n3 2\n3 3\n", 13, "obstacle 2 lies inside obstacle 1");
  expect_error("[SCALE] 1\n[BORDER] 0 0 10 0 10 10 0 10\n[OBSTACLE] 2 2 3 2 3 3\n[OBSTACLE] 1 1 4 1 4 4 1 4\n", 3,
               "obstacle 1 lies inside obstacle 2");
  // A hole that contains the whole border lies outside it.
  expect_error("[SCALE] 1\n[BORDER] 2 2 3 2 3 3\n[OBSTACLE] 0 0 10 0 10 10 0 10\n", 3, "obstacle 1 lies outside the border");
}

TEST(MapParse, CleaningWarns) {
  LoadReport report;
  const std::string text =
      "[SCALE] 1\n[BORDER]\n0 0\n0 0\n5 0\n10 0\n10 10\n0 10\n0 0\n"  // lines 3-9
      "[OBSTACLE]\n1 1\n2 2\n3 3\n1 3\n";                              // lines 10-14
  const Map m = parse_map(text, "t.txt", &report);
  EXPECT_EQ(m.border, (Ring{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  ASSERT_EQ(m.holes.size(), 1u);
  EXPECT_EQ(m.holes[0].size(), 3u);
  EXPECT_EQ(report.raw_vertices, 11);
  EXPECT_EQ(report.removed_vertices, 4);
  ASSERT_EQ(report.warnings.size(), 4u);
  EXPECT_EQ(report.warnings[0], "t.txt:4: removed repeated vertex (0, 0) of border");
  EXPECT_EQ(report.warnings[1], "t.txt:5: removed collinear vertex (5, 0) of border");
  EXPECT_EQ(report.warnings[2], "t.txt:9: removed repeated vertex (0, 0) of border");
  EXPECT_EQ(report.warnings[3], "t.txt:12: removed collinear vertex (2, 2) of obstacle 1");
  const MapInfo info = map_info(m, report);
  EXPECT_EQ(info.vertices, 7);
  EXPECT_EQ(info.raw_vertices, 11);
}

TEST(MapParse, CleaningRemovesSpikeAndCascades) {
  LoadReport report;
  // (20, 0) is a spike on the bottom edge; once it goes, (10, 0) becomes collinear too.
  const Map m = parse_map("[SCALE] 1 [BORDER] 0 0 10 0 20 0 15 0 30 0 30 30 0 30", "t", &report);
  EXPECT_EQ(m.border, (Ring{{0, 0}, {30, 0}, {30, 30}, {0, 30}}));
  EXPECT_EQ(report.removed_vertices, 3);
}

TEST(MapParse, CollinearityIsDecidedInFileUnits) {
  // 0.1 * 3 is not 0.3 in doubles; the vertex is collinear as written and must still go.
  LoadReport report;
  const Map m = parse_map("[SCALE] 0.1 [BORDER] 0 0 1 1 3 3 10 0 10 10 0 10", "t", &report);
  EXPECT_EQ(report.removed_vertices, 1);
  EXPECT_EQ(m.border.size(), 5u);
}

TEST(MapParse, ValidateInMemoryMap) {
  Map m{"m", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{1, 1}, {1, 2}, {2, 2}}}};
  EXPECT_NO_THROW(validate_map(m, "m"));
  Map cw = m;
  std::reverse(cw.border.begin(), cw.border.end());
  EXPECT_THROW(validate_map(cw, "m"), InputError);
  try {
    validate_map(cw, "m");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "m: border must be counter-clockwise");
  }
  Map ccw_hole = m;
  std::reverse(ccw_hole.holes[0].begin(), ccw_hole.holes[0].end());
  EXPECT_THROW(validate_map(ccw_hole, "m"), InputError);
  Map crossing = m;
  crossing.holes[0] = {{9, 1}, {9, 2}, {11, 2}, {11, 1}};
  try {
    validate_map(crossing, "m");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(e.problem().find("obstacle 1 crosses the border: the edge between vertices"), std::string::npos) << e.what();
  }
  Map repeated = m;
  repeated.border.insert(repeated.border.begin() + 1, Point{10, 0});
  EXPECT_THROW(validate_map(repeated, "m"), InputError);
  Map tiny = m;
  tiny.holes.push_back({{5, 5}});
  EXPECT_THROW(validate_map(tiny, "m"), InputError);
  Map nan = m;
  nan.holes[0][0].x = std::nan("");
  EXPECT_THROW(validate_map(nan, "m"), InputError);
}

TEST(MapFormat, RoundTripIsExact) {
  Map m{"m", {{0.1, 0.2}, {10.000000000000002, 1e-7}, {1e3 / 3, 77.7}, {-0.0, 12.5}}, {{{1, 1}, {1, 2}, {2.3, 2}}}};
  EXPECT_NO_THROW(validate_map(m, "m"));
  const std::string text = format_map(m);
  EXPECT_EQ(text.rfind("[SCALE]\n1\n\n[BORDER]\n0.1 0.2\n", 0), 0u) << text;
  const Map back = parse_map(text, "m");
  EXPECT_EQ(back.border, m.border);
  EXPECT_EQ(back.holes, m.holes);
  EXPECT_EQ(format_map(back), text);
}

TEST(MapLoad, FileErrors) {
  try {
    load_map("/nonexistent/dir/map.txt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/map.txt: file not found");
  }
  const auto dir = std::filesystem::temp_directory_path() / ("vigil_map_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  EXPECT_THROW(load_map(dir), InputError);
  const auto bad = dir / "bad.txt";
  std::ofstream(bad) << "[SCALE]\n0.01\n\n[BORDER]\n0 0\n100 0\n100 100\n\n[OBSTACLE]\n10 10\n20 x\n";
  try {
    load_map(bad);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() + ":11: not a number: 'x'");
  }
  const Map m{"m", {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{1, 1}, {1, 2}, {2, 2}}}};
  const auto good = dir / "good_map.txt";
  save_map(m, good);
  const Map back = load_map(good);
  EXPECT_EQ(back.name, "good_map");
  EXPECT_EQ(back.border, m.border);
  EXPECT_EQ(back.holes, m.holes);
  EXPECT_THROW(save_map(m, dir / "missing" / "x.txt"), InputError);
  std::filesystem::remove_all(dir);
}

// Garbage in: either a valid map or an InputError, never a crash, hang or other exception.
TEST(MapParse, FuzzGarbage) {
  Rng rng(12345);
  const std::vector<std::string> vocabulary{"[SCALE]", "[BORDER]", "[OBSTACLE]", "[FOO]", "0", "1", "10", "-3",
                                            "0.5",     "1e308",    "inf",        "nan",   "x", "2", "5", "\n"};
  int accepted = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    const int kind = round % 3;
    const int length = static_cast<int>(rng.below(60));
    if (kind == 0) {
      for (int i = 0; i < length; ++i) text += static_cast<char>(rng.below(256));
    } else {
      if (kind == 2) text = "[SCALE] 1 [BORDER] 0 0 10 0 10 10 0 10 ";
      for (int i = 0; i < length; ++i) text += vocabulary[rng.below(vocabulary.size())] + " ";
    }
    try {
      const Map m = parse_map(text, "fuzz");
      validate_map(m, "fuzz");
      ++accepted;
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected " << e.what() << " for:\n" << text;
    }
  }
  EXPECT_GT(accepted, 0);
}

TEST(MapParse, FuzzMutatedRealMap) {
  VIGIL_REQUIRE_SHARED(shared);
  const std::string original = vigil::test::read_text(shared / "maps" / "potholes.txt");
  Rng rng(7);
  for (int round = 0; round < 500; ++round) {
    std::string text = original;
    for (int k = 0; k < 3; ++k) {
      const std::size_t pos = rng.below(text.size());
      switch (rng.below(3)) {
        case 0: text.erase(pos, 1 + rng.below(6)); break;
        case 1: text.insert(pos, 1, "0123456789 -.\n["[rng.below(15)]); break;
        default: text[pos] = static_cast<char>('0' + rng.below(10));
      }
    }
    try {
      const Map m = parse_map(text, "mutant");
      validate_map(m, "mutant");
    } catch (const InputError&) {
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The shared maps.

struct ReadmeRow {
  std::string file;
  double width, height;
  int holes, vertices;
  double area;
};

std::vector<ReadmeRow> readme_table(const std::filesystem::path& readme) {
  std::ifstream in(readme);
  std::string line;
  std::vector<ReadmeRow> rows;
  // | `dense.txt` | 21.000 × 21.500 | 32 | 289 | 298.839 | yes | 0.3338 |
  const std::regex row(R"(^\| `([^`]+\.txt)` \| ([0-9.]+) × ([0-9.]+) \| (\d+) \| (\d+) \| ([0-9.]+) \|)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, row))
      rows.push_back({m[1], std::stod(m[2]), std::stod(m[3]), std::stoi(m[4]), std::stoi(m[5]), std::stod(m[6])});
  }
  return rows;
}

TEST(MapShared, InfoMatchesReadmeTable) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto rows = readme_table(shared / "maps" / "README.md");
  ASSERT_EQ(rows.size(), 27u);
  for (const ReadmeRow& row : rows) {
    SCOPED_TRACE(row.file);
    LoadReport report;
    const Map m = load_map(shared / "maps" / row.file, &report);
    const MapInfo info = map_info(m, report);
    EXPECT_NEAR(info.width, row.width, 1e-3);
    EXPECT_NEAR(info.height, row.height, 1e-3);
    EXPECT_EQ(info.holes, row.holes);
    EXPECT_EQ(info.raw_vertices, row.vertices);  // the table counts vertices as read
    EXPECT_EQ(info.vertices + report.removed_vertices, row.vertices);
    EXPECT_NEAR(info.free_area, row.area, 1e-3);
  }
}

TEST(MapShared, PotholesHasOneCollinearVertex) {
  VIGIL_REQUIRE_SHARED(shared);
  LoadReport report;
  const Map m = load_map(shared / "maps" / "potholes.txt", &report);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_EQ(report.warnings[0], (shared / "maps" / "potholes.txt").string() +
                                    ":51: removed collinear vertex (780, 1160) of obstacle 5");
  EXPECT_EQ(map_info(m).vertices, 153);
  LoadReport dense;
  load_map(shared / "maps" / "dense.txt", &dense);
  EXPECT_TRUE(dense.warnings.empty());
}

TEST(MapShared, RoundTripIsExact) {
  VIGIL_REQUIRE_SHARED(shared);
  for (const char* name : {"dense.txt", "potholes.txt", "ironharvest/rus06_smoothed.txt"}) {
    SCOPED_TRACE(name);
    const Map m = load_map(shared / "maps" / name);
    const Map back = parse_map(format_map(m), "rt");
    EXPECT_EQ(back.border, m.border);
    EXPECT_EQ(back.holes, m.holes);
  }
}

// Validation timing on the Iron Harvest maps is measured in experiments/bench/bm_map.cpp.

}  // namespace
}  // namespace vigil::geometry

namespace vigil::geometry {
namespace {

// A star ring of n vertices, alternating radii 100 and 90 (simple, no three collinear), as map text.
std::string star_map(int n, int swap_at = -1) {
  std::vector<Point> ring;
  for (int i = 0; i < n; ++i) {
    const double r = i % 2 == 0 ? 100 : 90, a = 2 * M_PI * i / n;
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  // Swapping two vertices a few apart makes the ring cross itself there.
  if (swap_at >= 0) std::swap(ring[swap_at], ring[swap_at + 3]);
  std::ostringstream text;
  text.precision(17);
  text << "[SCALE]\n1\n[BORDER]\n";  // lines 1-3; vertex i on line 4 + i
  for (Point p : ring) text << p.x << " " << p.y << "\n";
  return text.str();
}

// Issue 9 item 8: loading one large ring skips Clipper's quadratic strictly-simple pass, which is
// only sound for rings that validation has already found simple. A crossing in a 20,000-vertex
// ring is still refused with its file and line (no timing here: that is the benchmark's job).
TEST(MapParse, LargeNonSimpleRingIsStillRejectedWithItsLine) {
  EXPECT_NO_THROW(parse_map(star_map(20000), "t.txt"));
  try {
    parse_map(star_map(20000, 12000), "t.txt");
    ADD_FAILURE() << "accepted a self-intersecting ring";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "t.txt");
    // The crossing edges join the swapped vertices (lines 4 + 11999 .. 4 + 12004).
    EXPECT_GE(e.line(), 4 + 11999) << e.what();
    EXPECT_LE(e.line(), 4 + 12004) << e.what();
    EXPECT_NE(e.problem().find("border is self-intersecting"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vigil::geometry
