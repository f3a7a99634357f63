// The reproducers of the hardening issue (#9), run against the vigil executable: each hostile input
// must give a clear error with the documented exit code, or a correct result.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_support.hpp"

namespace vigil::test {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vigil_hardening_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A TSPLIB EUC_2D (or CEIL_2D, ATT) instance with n nodes at x = 1e160, 2e160, ...
std::string huge_coordinates(int n, const std::string& type) {
  std::ostringstream s;
  s << "NAME : huge\nTYPE : TSP\nDIMENSION : " << n << "\nEDGE_WEIGHT_TYPE : " << type << "\nNODE_COORD_SECTION\n";
  for (int i = 1; i <= n; ++i) s << i << " " << i << "e160 0\n";
  s << "EOF\n";
  return s.str();
}

// --- 1: distances that do not fit the solver's number type --------------------------------------

TEST(HardeningTsp, HugeCoordinatesAreAnInputErrorWithTheLine) {
  const fs::path dir = temp_dir("tsp_huge");
  for (const std::string type : {"EUC_2D", "CEIL_2D", "ATT"}) {
    for (const int n : {5, 12, 13, 40}) {
      const fs::path file = dir / ("huge_" + type + std::to_string(n) + ".tsp");
      write(file, huge_coordinates(n, type));
      const auto r = run_vigil("tsp " + file.string() + " -o " + (dir / "out.tour").string());
      EXPECT_EQ(r.exit_code, 1) << type << " n=" << n << ": " << r.output;
      // The node with the largest x is node n, on line 5 + n.
      EXPECT_NE(r.output.find(file.string() + ":" + std::to_string(5 + n) + ":"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("2^53"), std::string::npos) << r.output;
      EXPECT_FALSE(fs::exists(dir / "out.tour"));
    }
  }
}

TEST(HardeningTsp, HugeExplicitWeightsAreAnInputErrorWithTheLine) {
  const fs::path dir = temp_dir("tsp_explicit");
  const fs::path file = dir / "e.tsp";
  write(file,
        "NAME : e\nTYPE : TSP\nDIMENSION : 4\nEDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : UPPER_ROW\n"
        "EDGE_WEIGHT_SECTION\n1 2 3\n4 1e307\n6\nEOF\n");
  const auto r = run_vigil("tsp " + file.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":8: edge weight 1e+307 exceeds"), std::string::npos) << r.output;
  // 2^53 / 4 = 2251799813685248 is still accepted, one more is not.
  write(file,
        "NAME : e\nTYPE : TSP\nDIMENSION : 4\nEDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : UPPER_ROW\n"
        "EDGE_WEIGHT_SECTION\n1 2 3\n4 2251799813685248\n6\nEOF\n");
  EXPECT_EQ(run_vigil("tsp " + file.string()).exit_code, 0);
  write(file,
        "NAME : e\nTYPE : TSP\nDIMENSION : 4\nEDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : UPPER_ROW\n"
        "EDGE_WEIGHT_SECTION\n1 2 3\n4 2251799813685250\n6\nEOF\n");
  EXPECT_EQ(run_vigil("tsp " + file.string()).exit_code, 1);
}

TEST(HardeningTsp, LargeButFittingCoordinatesGiveAPermutation) {
  // 13 nodes on a line 1e9 apart: distances up to 1.2e10 fit (2^53 / 13 = 6.9e14); the optimal tour
  // goes out and back, length 2 * 12e9, and must visit every node once.
  const fs::path dir = temp_dir("tsp_large");
  const fs::path file = dir / "line.tsp";
  std::ostringstream s;
  s << "NAME : line\nTYPE : TSP\nDIMENSION : 13\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n";
  for (int i = 1; i <= 13; ++i) s << i << " " << (14 - i) << "e9 0\n";
  s << "EOF\n";
  write(file, s.str());
  const auto r = run_vigil("tsp " + file.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(j["length"].get<double>(), 24e9);
  std::vector<int> tour = j["tour"].get<std::vector<int>>();
  std::sort(tour.begin(), tour.end());
  for (int i = 0; i < 13; ++i) EXPECT_EQ(tour.at(static_cast<std::size_t>(i)), i);
}

}  // namespace
}  // namespace vigil::test
