// The reproducers of the hardening issue (#9), run against the vigil executable: each hostile input
// must give a clear error with the documented exit code, or a correct result.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <vector>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>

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

// --- 3: no exit 0 with a wrong result; every length parameter bounded by the map ---------------

// A 10 m x 10 m room with a 2 m x 2 m pillar in the middle: D = sqrt(200) = 14.14 m.
const char* kRoom = "[SCALE]\n1\n[BORDER]\n0 0\n10 0\n10 10\n0 10\n[OBSTACLE]\n4 4\n4 6\n6 6\n6 4\n";

fs::path room(const fs::path& dir) {
  write(dir / "room.txt", kRoom);
  write(dir / "guards.json", R"({"guards": [[1, 1]]})");
  return dir / "room.txt";
}

void expect_usage_error(const std::string& args, const std::string& option) {
  const auto r = run_vigil(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(option), std::string::npos) << args << "\n" << r.output;
}

TEST(HardeningBounds, RangesOutsideTheMapsScaleAreRefused) {
  const fs::path map = room(temp_dir("ranges"));
  const std::string m = map.string();
  for (const std::string d : {"1e-17", "1e-9", "1e180", "2e4"})
    expect_usage_error("visibility " + m + " --at 1 1 --range " + d, "--range: got");
  expect_usage_error("coverage " + m + " --guards " + (map.parent_path() / "guards.json").string() + " --range 1e-9",
                     "--range: got");
  // A placement needs d >= 1e-3 D = 0.0141 m.
  expect_usage_error("place " + m + " -a cpp --range 0.01", "--range: got 0.01 m, outside [1e-3 D, 1e3 D]");
  expect_usage_error("place " + m + " -a rds --range 1e-9", "--range");
  // In bounds: the 24-gon of radius d = 1e-4 m, area 12 d^2 sin(pi/12) (nothing in the way).
  const auto r = run_vigil("visibility " + m + " --at 1 1 --range 1e-4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double area = nlohmann::json::parse(r.output.substr(r.output.find('{')))["area"].get<double>();
  EXPECT_NEAR(area, 12 * 1e-8 * std::sin(M_PI / 12), 1e-6 * area);
  // The upper bound, 1e3 D = 14142 m, is still a valid range: the whole room but the pillar's shadow.
  EXPECT_EQ(run_vigil("visibility " + m + " --at 1 5 --range 14000").exit_code, 0);
}

TEST(HardeningBounds, BoundaryRobotRadiusRelevanceAndToleranceAreBounded) {
  const fs::path dir = temp_dir("lengths");
  const std::string m = room(dir).string();
  expect_usage_error("place " + m + " -a bp --range 4 --boundary 1e9", "--boundary: got 1e+09 m, outside (0, D/2]");
  expect_usage_error("place " + m + " -a bp --range 4 --robot-radius 1e10", "--robot-radius: got 1e+10 m, outside [0, D/2]");
  expect_usage_error("place " + m + " -a cpp --range 4 --relevance 100", "--relevance: got 100 m, outside [0, D]");
  expect_usage_error("map filter " + m + " --relevance 100 -o " + (dir / "f.txt").string(), "--relevance: got 100 m");
  EXPECT_FALSE(fs::exists(dir / "f.txt"));
  expect_usage_error("place " + m + " -a cpp --range 4 --param area_tolerance=1e9", "area_tolerance: got 1e+09 m^2");
  expect_usage_error("coverage " + m + " --guards " + (dir / "guards.json").string() + " --tolerance 1e9 --require-complete",
                     "--tolerance: got");
  // NaN never reaches a planner (it used to be written as null).
  expect_usage_error("place " + m + " -a bp --range 4 --boundary nan", "'boundary' of 'bp' must be a finite number");
  expect_usage_error("place " + m + " -a bp --range 4 --mu-interior nan", "'mu_interior' of 'bp' must be a finite number");
  expect_usage_error("place " + m + " -a bp --range 4 --mu-exterior nan", "'mu_exterior' of 'bp' must be a finite number");
  // The largest allowed values still run: b = D/2 - 0.01 and rho = 1 m.
  EXPECT_EQ(run_vigil("place " + m + " -a bp --range 4 --boundary 7 -o " + (dir / "b.json").string()).exit_code, 0);
  EXPECT_EQ(run_vigil("place " + m + " -a cpp --range 4 --robot-radius 1 -o " + (dir / "rho.json").string()).exit_code, 0);
}

TEST(HardeningBounds, NegativeSeedsAreRefused) {
  const fs::path dir = temp_dir("seeds");
  const std::string m = room(dir).string();
  const fs::path tsp = dir / "t.tsp";
  write(tsp, huge_coordinates(1, "EUC_2D"));
  for (const std::string& args : {"place " + m + " -a rds --range 4 --seed -1", "visibility " + m + " --random 3 --seed -1",
                                 "map generate office --seed -1 -o " + (dir / "g.txt").string(),
                                 "tsp " + tsp.string() + " --seed -1", "place " + m + " -a rds --range 4 --seed 1.5",
                                 "place " + m + " -a rds --range 4 --seed 18446744073709551616"})
    expect_usage_error(args, "a seed is an integer in [0, 2^64 - 1]");
  EXPECT_EQ(run_vigil("map generate office --seed 18446744073709551615 -o " + (dir / "g.txt").string()).exit_code, 0);
}

TEST(HardeningBounds, AHugeAreaToleranceInASweepIsAFailedJobNotAnOkOne) {
  const fs::path dir = temp_dir("sweep_tolerance");
  write(dir / "c.json", R"({"maps": ["generated:office:1"], "ranges": [5],
    "algorithms": [{"label": "CPP", "planner": "cpp", "params": {"area_tolerance": 1e9}, "seeds": [1]}], "seeds": 1})");
  const auto r = run_vigil("sweep " + (dir / "c.json").string() + " --out " + (dir / "out").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "out" / "runs.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto record = nlohmann::json::parse(line);
  EXPECT_EQ(record["status"], "failed") << line;
  EXPECT_NE(record["error"].get<std::string>().find("area_tolerance"), std::string::npos) << line;
}

TEST(HardeningBounds, TourRecomputesTheCoverageInsteadOfCopyingIt) {
  const fs::path dir = temp_dir("tour_coverage");
  const std::string m = room(dir).string();
  const fs::path placed = dir / "placed.json", edited = dir / "edited.json", toured = dir / "toured.json";
  ASSERT_EQ(run_vigil("place " + m + " -a cpp --range inf -o " + placed.string()).exit_code, 0);
  auto solution = nlohmann::json::parse(std::ifstream(placed));
  ASSERT_GE(solution["guards"].size(), 2u);
  // One guard at (1, 1) cannot see behind the pillar; the file still claims full coverage.
  solution["guards"] = nlohmann::json::array({{1.0, 1.0}, {1.5, 1.0}});
  solution["coverage"]["covered_fraction"] = 1.0;
  solution["coverage"]["uncovered_area"] = 0.0;
  write(edited, solution.dump());
  const auto r = run_vigil("tour " + m + " --solution " + edited.string() + " -o " + toured.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning"), std::string::npos) << r.output;
  const auto out = nlohmann::json::parse(std::ifstream(toured));
  // From (1, 1) the pillar [4,6]^2 hides at least the triangle behind its far corner (6, 6):
  // everything in [6,10]^2 above the line through (1,1) and (4,6) ... a lower bound of 4 m^2 is safe.
  EXPECT_GT(out["coverage"]["uncovered_area"].get<double>(), 4.0);
  EXPECT_LT(out["coverage"]["covered_fraction"].get<double>(), 1.0 - 4.0 / 96);
}

// --- 5: outputs are written to a temporary file and renamed, stdout errors are seen ---------------

// Runs vigil with every regular-file write failing (RLIMIT_FSIZE 0, SIGXFSZ ignored: write()
// returns EFBIG), as on a full disk.
CommandResult run_vigil_without_disk_space(const std::string& args) {
  return run_vigil_in_shell("ulimit -f 0; trap '' XFSZ; exec " + std::string(VIGIL_EXE) + " " + args + " 2>&1");
}

// The names in `dir` that are not in `expected` (leftover temporary files).
std::vector<std::string> extra_files(const fs::path& dir, const std::set<std::string>& expected) {
  std::vector<std::string> extra;
  for (const auto& e : fs::directory_iterator(dir))
    if (!expected.count(e.path().filename().string())) extra.push_back(e.path().filename().string());
  return extra;
}

TEST(HardeningOutputs, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = temp_dir("full_disk");
  const std::string m = room(dir).string();
  const fs::path eil = dir / "t.tsp";
  write(eil, "NAME : t\nTYPE : TSP\nDIMENSION : 5\nEDGE_WEIGHT_TYPE : EUC_2D\nNODE_COORD_SECTION\n"
             "1 0 0\n2 3 0\n3 3 4\n4 0 4\n5 1 1\nEOF\n");
  ASSERT_EQ(run_vigil("place " + m + " -a cpp --range 4 -o " + (dir / "good.json").string()).exit_code, 0);
  const std::string out = (dir / "out").string();
  const std::vector<std::string> writers = {
      "place " + m + " -a cpp --range 4 -o " + out,
      "plan " + m + " -a cpp --range 4 -o " + out,
      "tour " + m + " --solution " + (dir / "good.json").string() + " -o " + out,
      "draw " + m + " --solution " + (dir / "good.json").string() + " -o " + out + ".svg",
      "draw " + m + " -o " + out + ".png",
      "map filter " + m + " --relevance 0.05 -o " + out,
      "map generate office --seed 1 -o " + out,
      "tsp " + eil.string() + " -o " + out,
  };
  for (const auto& args : writers) {
    const std::string target = args.find(".svg") != std::string::npos   ? out + ".svg"
                               : args.find(".png") != std::string::npos ? out + ".png"
                                                                         : out;
    write(target, "old\n");
    const auto r = run_vigil_without_disk_space(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(target + ": cannot write (write): File too large"), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(read_text(target), "old\n") << args;
    fs::remove(target);
  }
  EXPECT_EQ(extra_files(dir, {"room.txt", "guards.json", "good.json", "t.tsp"}), std::vector<std::string>{});
  // With space, the same writers succeed and leave only their output.
  for (const auto& args : {writers[0], writers[7]}) {
    const auto r = run_vigil(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_NE(read_text(out), "old\n");
    fs::remove(out);
  }
  EXPECT_EQ(extra_files(dir, {"room.txt", "guards.json", "good.json", "t.tsp"}), std::vector<std::string>{});
}

TEST(HardeningOutputs, TablesFailCleanlyWithoutDiskSpace) {
  const fs::path dir = temp_dir("tables_full");
  write(dir / "c.json", R"({"maps": ["generated:office:1"], "ranges": [5],
    "algorithms": [{"label": "CPP", "planner": "cpp", "seeds": [1]}], "seeds": 1})");
  ASSERT_EQ(run_vigil("sweep " + (dir / "c.json").string() + " --out " + (dir / "out").string() + " -q").exit_code, 0);
  const auto r = run_vigil_without_disk_space("tables " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write (write): File too large"), std::string::npos) << r.output;
  if (fs::exists(dir / "out" / "tables")) {
    for (const auto& e : fs::directory_iterator(dir / "out" / "tables")) {
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
    }
  }
}

TEST(HardeningOutputs, StandardOutputErrorsAreNotSuccess) {
  const fs::path dir = temp_dir("stdout_full");
  const std::string m = room(dir).string();
  for (const std::string& args : {"map info " + m, "map info " + m + " --json", "visibility " + m + " --at 1 1",
                                 "place " + m + " -a cpp --range 4"}) {
    const auto r = run_vigil_in_shell("exec " + std::string(VIGIL_EXE) + " " + args + " 2>" + (dir / "err").string() +
                                      " >/dev/full");
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_NE(read_text(dir / "err").find("cannot write standard output: No space left on device"), std::string::npos)
        << args << ": " << read_text(dir / "err");
  }
}

// --- 6: the exit-code contract: a user's bad input is exit 1 with the file and the problem --------

void expect_input_error(const std::string& args, const std::string& message) {
  const auto r = run_vigil(args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find("json.exception"), std::string::npos) << args << "\n" << r.output;
}

TEST(HardeningInputs, NumbersOverflowingADoubleInJsonInputsAreInputErrors) {
  const fs::path dir = temp_dir("json_overflow");
  const std::string m = room(dir).string();
  const fs::path guards = dir / "g.json";
  write(guards, "{\n  \"guards\": [[1, 1],\n    [1e400, 2]]\n}\n");  // the number is on line 3
  expect_input_error("coverage " + m + " --guards " + guards.string(), guards.string() + ":3: invalid JSON: number overflow");
  expect_input_error("tour " + m + " --solution " + guards.string(), guards.string() + ":3: invalid JSON");
  expect_input_error("draw " + m + " --solution " + guards.string() + " -o " + (dir / "d.svg").string(),
                     guards.string() + ":3: invalid JSON");
  const fs::path config = dir / "c.json";
  write(config, R"({"maps": ["generated:office:1"], "ranges": [1e400], "algorithms": [{"label": "CPP", "planner": "cpp"}]})");
  expect_input_error("sweep " + config.string() + " --out " + (dir / "out").string(), config.string() + ":1: invalid JSON");
  // A sweep folder whose runs.jsonl holds such a number on its second line.
  write(config, R"({"maps": ["generated:office:1"], "ranges": [5],
    "algorithms": [{"label": "CPP", "planner": "cpp", "seeds": [1]}], "seeds": 1})");
  ASSERT_EQ(run_vigil("sweep " + config.string() + " --out " + (dir / "out").string() + " -q").exit_code, 0);
  const std::string first = read_text(dir / "out" / "runs.jsonl");
  write(dir / "out" / "runs.jsonl", first + "{\"job\": \"x\", \"guards\": 1e400}\n");
  expect_input_error("tables " + (dir / "out").string(), "runs.jsonl:2: invalid JSON");
}

TEST(HardeningInputs, EmptyOrDisconnectedFreeSpaceIsAnInputError) {
  const fs::path dir = temp_dir("free_space");
  const std::string m = room(dir).string();
  // The room shrunk by 4.9 m: nothing is left between the walls and the pillar.
  expect_input_error("place " + m + " -a cpp --range 4 --robot-radius 4.9",
                     m + ": the free space is empty after the robot-radius shrink by 4.9 m");
  // Two 4 m rooms joined by a 0.5 m corridor: a 0.3 m robot radius closes it, W has two parts.
  const fs::path dumbbell = dir / "dumbbell.txt";
  write(dumbbell, "[SCALE]\n1\n[BORDER]\n0 0\n4 0\n4 1.75\n6 1.75\n6 0\n10 0\n10 4\n6 4\n6 2.25\n4 2.25\n4 4\n0 4\n");
  expect_input_error("plan " + dumbbell.string() + " -a cpp --range 4 --robot-radius 0.3",
                     dumbbell.string() + ": guards[");
  expect_input_error("plan " + dumbbell.string() + " -a cpp --range 4 --robot-radius 0.3", "different connected parts");
  const fs::path placed = dir / "placed.json";
  ASSERT_EQ(run_vigil("place " + dumbbell.string() + " -a cpp --range 4 --robot-radius 0.3 -o " + placed.string()).exit_code, 0);
  expect_input_error("tour " + dumbbell.string() + " --solution " + placed.string(), "different connected parts");
}

TEST(HardeningInputs, DirectoriesAndEndlessFilesAreClearErrors) {
  const fs::path dir = temp_dir("not_files");
  const std::string m = room(dir).string();
  const std::string d = dir.string();
  expect_input_error("coverage " + m + " --guards " + d, d + ": is a directory");
  expect_input_error("tour " + m + " --solution " + d, d + ": is a directory");
  expect_input_error("sweep " + d + " --dry-run", d + ": is a directory");
  expect_input_error("tsp " + d, d + ": is a directory");
  expect_input_error("map info " + d, d + ": is a directory");
  expect_input_error("map info /dev/zero", "/dev/zero: larger than 256 MiB");
  expect_input_error("tsp /dev/zero", "/dev/zero: larger than 256 MiB");
}

// --- 7: points within the 1 nm snapping tolerance of W belong to W ------------------------------

TEST(HardeningSnapping, AMapVertexIsAValidQueryPoint) {
  VIGIL_REQUIRE_SHARED(shared);
  const std::string dense = (shared / "maps" / "dense.txt").string();
  const std::string potholes = (shared / "maps" / "potholes.txt").string();
  // The issue's reproducers: a vertex of dense.txt and one of potholes.txt, as printed by the map.
  for (const auto& [map, x, y] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {dense, "13.679100000000002", "0.21128900000000003"}, {potholes, "12.8", "10.2"}}) {
    const auto r = run_vigil("visibility " + map + " --at " + x + " " + y + " --range 2 --json");
    ASSERT_EQ(r.exit_code, 0) << map << " " << x << " " << y << "\n" << r.output;
    const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    // The point used is within 1 nm of the one given, and it sees something.
    EXPECT_LE(std::hypot(j["at"][0].get<double>() - std::stod(x), j["at"][1].get<double>() - std::stod(y)), 1e-9);
    EXPECT_GT(j["area"].get<double>(), 0.0);
  }
  // A point 0.5 m outside the border (at -0.5 m) is still outside.
  const auto far = run_vigil("visibility " + dense + " --at -1 -1");
  EXPECT_EQ(far.exit_code, 2) << far.output;
}

}  // namespace
}  // namespace vigil::test
