// TSPLIB reading (all supported weight kinds, every reported error) and .tour round trips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"
#include "test_support.hpp"
#include "tsp/chained_lk.hpp"
#include "tsp/tsplib.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vigil::tsp;

class TsplibFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vigil_tsp_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // Expects read_tsplib to fail at `line` with a message containing `fragment`.
  void expect_error(const std::string& text, int line, const std::string& fragment) {
    const std::string path = write("bad.tsp", text);
    try {
      read_tsplib(path);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const vigil::InputError& e) {
      EXPECT_EQ(e.source(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.problem().find(fragment), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

const std::string kSquare =
    "NAME: square\nTYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n"
    "1 0 0\n2 10 0\n3 10 10\n4 0 10\nEOF\n";

TEST_F(TsplibFiles, ReadsEuc2D) {
  const TsplibInstance inst = read_tsplib(write("sq.tsp", kSquare));
  EXPECT_EQ(inst.name, "square");
  EXPECT_EQ(inst.cost.size(), 4);
  EXPECT_EQ(inst.cost(0, 2), 14.0);  // floor(14.142 + 0.5)
  EXPECT_EQ(solve_tsp(inst.cost).length, 40.0);
}

TEST_F(TsplibFiles, CeilAndAtt) {
  std::string text = kSquare;
  text.replace(text.find("EUC_2D"), 6, "CEIL_2D");
  EXPECT_EQ(read_tsplib(write("c.tsp", text)).cost(0, 2), 15.0);
  text.replace(text.find("CEIL_2D"), 7, "ATT");
  // sqrt(200/10) = 4.47 -> nint 4 < 4.47 -> 5
  EXPECT_EQ(read_tsplib(write("a.tsp", text)).cost(0, 2), 5.0);
}

TEST_F(TsplibFiles, Geo) {
  // Two points of TSPLIB's burma14 (nodes 1 and 2): d = 153 there.
  const TsplibInstance inst = read_tsplib(write(
      "g.tsp", "TYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: GEO\nNODE_COORD_SECTION\n1 16.47 96.10\n2 16.47 94.44\nEOF\n"));
  EXPECT_EQ(inst.cost(0, 1), 153.0);
  EXPECT_EQ(inst.name, "g");
}

TEST_F(TsplibFiles, ExplicitFormatsAgree) {
  // 4 nodes: d01=1 d02=2 d03=3 d12=4 d13=5 d23=6.
  const std::string head = "TYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\n";
  const std::vector<std::pair<std::string, std::string>> forms = {
      {"FULL_MATRIX", "0 1 2 3\n1 0 4 5\n2 4 0 6\n3 5 6 0\n"},
      {"UPPER_ROW", "1 2 3\n4 5\n6\n"},
      {"LOWER_DIAG_ROW", "0\n1 0\n2 4 0\n3 5 6 0\n"},
      {"UPPER_DIAG_ROW", "0 1 2 3 0 4 5 0 6 0\n"},  // wrapped freely, as TSPLIB allows
      {"LOWER_ROW", "1\n2 4\n3 5 6\n"},
  };
  for (const auto& [format, body] : forms) {
    const TsplibInstance inst =
        read_tsplib(write("e.tsp", head + "EDGE_WEIGHT_FORMAT: " + format + "\nEDGE_WEIGHT_SECTION\n" + body + "EOF\n"));
    EXPECT_EQ(inst.cost(0, 1), 1.0) << format;
    EXPECT_EQ(inst.cost(3, 2), 6.0) << format;
    EXPECT_EQ(inst.cost(1, 3), 5.0) << format;
    EXPECT_EQ(inst.cost(2, 2), 0.0) << format;
  }
}

TEST_F(TsplibFiles, FileNotFound) {
  try {
    read_tsplib((dir_ / "nope.tsp").string());
    FAIL();
  } catch (const vigil::InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.problem(), "file not found");
  }
}

TEST_F(TsplibFiles, HugeExplicitDimensionIsAShortSectionNotAnAllocation) {
  // Found with the fuzzer's ASan build (tests/data/fuzz/tsplib/): DIMENSION 1e6 with FULL_MATRIX
  // asked for 10^12 doubles up front (std::bad_alloc, exit 3) instead of reporting the 3 entries.
  const std::string text = vigil::test::read_text(fs::path(VIGIL_TEST_DATA) / "fuzz" / "tsplib" /
                                                  "allocation-size-too-big-full-matrix.tsp");
  ASSERT_FALSE(text.empty());
  expect_error(text, 6, "EDGE_WEIGHT_SECTION (FULL_MATRIX) has 3 entries, expected 1000000000000");
  try {
    parse_tsplib(text, "mem.tsp");
    ADD_FAILURE() << "no error";
  } catch (const vigil::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "mem.tsp:6: EDGE_WEIGHT_SECTION (FULL_MATRIX) has 3 entries, expected 1000000000000");
  }
}

TEST_F(TsplibFiles, SpecificationKeywordsOnceAndBeforeTheirSection) {
  // Found by the fuzz smoke in CI (tests/data/fuzz/tsplib/): a second DIMENSION after an
  // EDGE_WEIGHT_SECTION read for DIMENSION 1 made the matrix read 6 weights past an empty section
  // (UBSan in matrix_from_weights).
  const std::string text = vigil::test::read_text(fs::path(VIGIL_TEST_DATA) / "fuzz" / "tsplib" /
                                                  "second-dimension-after-the-weights.tsp");
  ASSERT_FALSE(text.empty());
  expect_error(text, 9, "second DIMENSION (the first is on line 3)");
  const std::string head = "NAME: t\nTYPE: TSP\n";
  expect_error(head + "DIMENSION: 3\nDIMENSION: 3\n", 4, "second DIMENSION (the first is on line 3)");
  expect_error(head + "EDGE_WEIGHT_TYPE: EUC_2D\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\n", 5,
               "second EDGE_WEIGHT_TYPE (the first is on line 3)");
  expect_error(head + "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\n"
                      "EDGE_WEIGHT_FORMAT: FULL_MATRIX\n",
               6, "second EDGE_WEIGHT_FORMAT (the first is on line 5)");
  // The section without a format is read as LOWER_DIAG_ROW (6 weights for 3 nodes); a format
  // after it would read them as another.
  expect_error(head + "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_SECTION\n0 1 0 2 3 0\n"
                      "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEOF\n",
               7, "EDGE_WEIGHT_FORMAT after the EDGE_WEIGHT_SECTION of line 5, which was read as LOWER_DIAG_ROW");
  // The same file with the format first is an instance.
  const auto good = parse_tsplib(head + "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: LOWER_DIAG_ROW\n"
                                        "EDGE_WEIGHT_SECTION\n0 1 0 2 3 0\nEOF\n",
                                 "good.tsp");
  EXPECT_EQ(good.cost.size(), 3);
  EXPECT_EQ(good.cost(2, 1), 3.0);
}

TEST_F(TsplibFiles, DataSectionsOnce) {
  // A second section would replace the first's data (its count is checked, so it could not
  // misread, but the file says two different things).
  const std::string head = "NAME: t\nTYPE: TSP\n";
  expect_error(head + "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_SECTION\n0 1 0 2 3 0\n"
                      "EDGE_WEIGHT_SECTION\n0 4 0 5 6 0\nEOF\n",
               7, "second EDGE_WEIGHT_SECTION (the first is on line 5)");
  expect_error(head + "DIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n2 1 0\n3 0 1\n"
                      "NODE_COORD_SECTION\n1 0 0\n2 2 0\n3 0 2\nEOF\n",
               9, "second NODE_COORD_SECTION (the first is on line 5)");
}

TEST_F(TsplibFiles, MissingDimension) {
  expect_error("TYPE: TSP\nEDGE_WEIGHT_TYPE: EUC_2D\nEOF\n", 0, "missing DIMENSION");
}

TEST_F(TsplibFiles, SpecificErrors) {
  expect_error("TYPE: TSP\nNODE_COORD_SECTION\n1 0 0\nEOF\n", 2, "NODE_COORD_SECTION before DIMENSION");
  expect_error("TYPE: ATSP\nDIMENSION: 3\n", 1, "only symmetric TSP");
  expect_error("TYPE: TSP\nDIMENSION: -3\n", 2, "DIMENSION must be a positive integer");
  expect_error("TYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: MAN_3D\n", 3, "unsupported EDGE_WEIGHT_TYPE");
  expect_error("TYPE: TSP\nDIMENSION: 4\nNODE_COORD_SECTION\n1 0 0\n2 1 1\n3 2 2\n4 3 3\nEOF\n", 0,
               "missing EDGE_WEIGHT_TYPE");
  expect_error("TYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EUC_2D\nEOF\n", 0, "missing NODE_COORD_SECTION");
  std::string bad = kSquare;
  bad.replace(bad.find("10 10"), 5, "10 x1");
  expect_error(bad, 8, "non-numeric coordinate 'x1'");
  bad = kSquare;
  bad.replace(bad.find("3 10 10"), 7, "2 10 10");
  expect_error(bad, 8, "duplicate node id 2 (first on line 7)");
  bad = kSquare;
  bad.replace(bad.find("4 0 10"), 6, "5 0 10");
  expect_error(bad, 9, "node id 5 out of range 1..4");
  bad = kSquare;
  bad.replace(bad.find("4 0 10\n"), 7, "");
  expect_error(bad, 9, "NODE_COORD_SECTION has 3 nodes, DIMENSION says 4");
  bad = kSquare;
  bad.replace(bad.find("EOF"), 3, "5 1 1\nEOF");
  expect_error(bad, 10, "more entries than DIMENSION");
  bad = kSquare;
  bad.replace(bad.find("2 10 0"), 6, "2 10");
  expect_error(bad, 7, "expected 'id x y'");
  expect_error("TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\nEOF\n", 0,
               "missing EDGE_WEIGHT_SECTION");
  expect_error(
      "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2\nEOF\n",
      7, "has 2 entries, expected 3");
  expect_error(
      "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2 3 4\nEOF\n",
      6, "more than the expected 3");
  expect_error(
      "TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 z 3\nEOF\n",
      6, "non-numeric entry 'z'");
  expect_error(
      "TYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n2 0\nEOF\n",
      5, "not symmetric");
  expect_error("TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: FUNCTION\n", 4,
               "unsupported EDGE_WEIGHT_FORMAT");
  expect_error("TYPE: TSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nFOO: 1\n", 4, "unknown keyword 'FOO'");
}

TEST_F(TsplibFiles, TourRoundTrip) {
  const std::vector<int> order = {0, 3, 1, 2, 4};
  const std::string path = (dir_ / "t.tour").string();
  write_tour(path, "t.tour", order, "a comment");
  EXPECT_EQ(read_tour(path), order);
  EXPECT_EQ(read_tour(path, 5), order);
  EXPECT_THROW(read_tour(path, 6), vigil::InputError);
}

TEST_F(TsplibFiles, TourErrors) {
  const auto bad_tour = [&](const std::string& text, int line, const std::string& fragment) {
    const std::string path = write("bad.tour", text);
    try {
      read_tour(path);
      ADD_FAILURE() << text;
    } catch (const vigil::InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.problem().find(fragment), std::string::npos) << e.what();
    }
  };
  bad_tour("TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n2\n-1\nEOF\n", 6, "appears twice");
  bad_tour("TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n4\n-1\nEOF\n", 6, "out of range");
  bad_tour("TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n-1\nEOF\n", 6, "tour has 2 nodes");
  bad_tour("TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n3\nEOF\n", 7, "non-integer node id 'EOF'");
  bad_tour("TYPE: TOUR\nDIMENSION: 3\n", 0, "missing TOUR_SECTION");
  bad_tour("TYPE: TOUR\nDIMENSION: 3\nDIMENSION: 3\n", 3, "second DIMENSION (the first is on line 2)");
  bad_tour("TYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n3\n-1\nTOUR_SECTION\n3\n2\n1\n-1\nEOF\n", 8,
           "second TOUR_SECTION (the first is on line 3)");
  // Without DIMENSION the caller's n sizes the section; a DIMENSION after it is refused.
  const std::string late = write("late.tour", "TYPE: TOUR\nTOUR_SECTION\n1\n2\n3\n-1\nDIMENSION: 5\nEOF\n");
  try {
    read_tour(late, 3);
    ADD_FAILURE() << "no error for a DIMENSION after the section";
  } catch (const vigil::InputError& e) {
    EXPECT_EQ(e.line(), 7) << e.what();
    EXPECT_EQ(e.problem(), "DIMENSION after the TOUR_SECTION of line 2");
  }
}

TEST(TsplibShared, SolvedTourRoundTripsWithLength) {
  VIGIL_REQUIRE_SHARED(shared);
  const TsplibInstance inst = read_tsplib((shared / "tsplib" / "eil51.tsp").string());
  EXPECT_EQ(inst.cost.size(), 51);
  const TspResult r = solve_tsp(inst.cost);
  const fs::path path = fs::temp_directory_path() / ("vigil_eil51_" + std::to_string(::getpid()) + ".tour");
  write_tour(path.string(), "eil51.tour", r.order);
  const std::vector<int> back = read_tour(path.string(), 51);
  fs::remove(path);
  EXPECT_EQ(back, r.order);
  EXPECT_EQ(tour_length(inst.cost, back), r.length);
}

TEST(TsplibShared, CliReportsInputErrors) {
  const auto r = vigil::test::run_vigil("tsp /nonexistent/x.tsp");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("vigil tsp: /nonexistent/x.tsp: file not found"), std::string::npos) << r.output;
}

TEST(TsplibShared, CliRefusesANegativeMakMortonLevel) {
  const auto r = vigil::test::run_vigil("tsp /nonexistent/x.tsp --mak-morton-from -1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--mak-morton-from: must be >= 0"), std::string::npos) << r.output;
}

TEST(TsplibShared, CliRefusesBothMakMortonOptions) {
  const auto r = vigil::test::run_vigil("tsp /nonexistent/x.tsp --mak-morton --mak-morton-from 5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--mak-morton and --mak-morton-from: give one of the two"), std::string::npos) << r.output;
}

TEST(TsplibShared, CliJson) {
  VIGIL_REQUIRE_SHARED(shared);
  const auto r = vigil::test::run_vigil("tsp " + (shared / "tsplib" / "berlin52.tsp").string() + " --seed 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"length\": 7542"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"tour\""), std::string::npos);
}

}  // namespace
