// End-to-end `vigil tour` (ALGORITHMS.md §7): other keys of the solution file survive, the tour is
// a permutation with a closed path inside W whose length is the reported one, and bad inputs give
// clear messages. Fails when the vigil executable is missing (it is a build dependency).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/random.hpp"
#include "distance/guard_distances.hpp"
#include "geometry/free_space/workspace.hpp"
#include "geometry/map/map_source.hpp"
#include "geometry/visibility/visibility.hpp"
#include "test_support.hpp"

namespace vigil::test {
namespace {

namespace fs = std::filesystem;
using geometry::Point;

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("vigil_tour_test_" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

const char* kMap = "generated:hall:1";

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::vector<Point> guards_in(const geometry::Workspace& w, int n) {
  Rng rng(9);
  const auto box = w.region.bbox();
  std::vector<Point> out;
  while (static_cast<int>(out.size()) < n) {
    const Point p{rng.uniform(box.xmin, box.xmax), rng.uniform(box.ymin, box.ymax)};
    if (w.region.locate(p) > 0) out.push_back(p);
  }
  return out;
}

TEST(TourCli, WritesTourAndKeepsOtherKeys) {
  VIGIL_REQUIRE_EXE();
  TempDir dir;
  const auto workspace = geometry::make_workspace(geometry::resolve_map(kMap));
  for (int n : {1, 2, 40}) {
    const auto guards = guards_in(workspace, n);
    nlohmann::json in{{"planner", "test"}, {"range", 5.0}, {"timing_s", {{"place", 1.25}}}};
    in["guards"] = nlohmann::json::array();
    for (const Point& g : guards) in["guards"].push_back({g.x, g.y});
    write(dir.path / "sol.json", in.dump());
    const auto run = run_vigil(std::string("tour ") + kMap + " --solution " + (dir.path / "sol.json").string() + " --tsp-seed 2 -o " +
                               (dir.path / "out.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto out = read_json(dir.path / "out.json");
    EXPECT_EQ(out["planner"], "test");
    EXPECT_EQ(out["range"], 5.0);
    EXPECT_EQ(out["timing_s"]["place"], 1.25);
    EXPECT_TRUE(out["timing_s"]["tour"].contains("dijkstra"));
    EXPECT_EQ(out["guards"], in["guards"]);
    const auto order = out["tour"]["order"].get<std::vector<int>>();
    EXPECT_TRUE(tsp::is_permutation_of(order, n));
    std::vector<Point> path;
    for (const auto& p : out["tour"]["path"]) path.push_back({p[0].get<double>(), p[1].get<double>()});
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), path.back());
    const geometry::VisibilityIndex index(workspace.polygons);
    const distance::SegmentWalker walker(index.mesh());
    for (std::size_t k = 1; k < path.size(); ++k) EXPECT_TRUE(walker.contains(path[k - 1], path[k]));
    const double length = out["tour"]["length"].get<double>();
    EXPECT_NEAR(length, distance::polyline_length(path), 1e-9 * (1 + length));
    EXPECT_LE(out["tour"]["lower_bound"].get<double>(), length + 1e-9);
    if (n == 1) {
      EXPECT_EQ(length, 0);
    }
    if (n == 2) {
      const distance::GuardDistances gd(index.mesh(), guards);
      EXPECT_NEAR(length, 2 * gd(0, 1), 1e-9);
    }
  }
}

// --sparse on forces the sparse tour on a small map: the same guards, a valid tour in W, the
// Euclidean bound below the dense tour's length; auto stays dense below the threshold; a bad
// mode is a command-line error.
TEST(TourCli, SparseModes) {
  VIGIL_REQUIRE_EXE();
  TempDir dir;
  const auto workspace = geometry::make_workspace(geometry::resolve_map(kMap));
  const auto guards = guards_in(workspace, 60);
  nlohmann::json in{{"guards", nlohmann::json::array()}};
  for (const Point& g : guards) in["guards"].push_back({g.x, g.y});
  write(dir.path / "sol.json", in.dump());
  nlohmann::json out[2];
  const char* modes[2] = {"auto", "on"};
  for (int m = 0; m < 2; ++m) {
    const auto run = run_vigil(std::string("tour ") + kMap + " --solution " + (dir.path / "sol.json").string() +
                               " --sparse " + modes[m] + " -o " + (dir.path / "out.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    out[m] = read_json(dir.path / "out.json");
    EXPECT_TRUE(tsp::is_permutation_of(out[m]["tour"]["order"].get<std::vector<int>>(), 60));
    std::vector<Point> path;
    for (const auto& p : out[m]["tour"]["path"]) path.push_back({p[0].get<double>(), p[1].get<double>()});
    const geometry::VisibilityIndex index(workspace.polygons);
    const distance::SegmentWalker walker(index.mesh());
    for (std::size_t k = 1; k < path.size(); ++k) EXPECT_TRUE(walker.contains(path[k - 1], path[k]));
    EXPECT_NEAR(out[m]["tour"]["length"].get<double>(), distance::polyline_length(path), 1e-9 * (1 + path.size()));
  }
  EXPECT_EQ(out[0]["tour"]["distances"], "dense");
  EXPECT_EQ(out[0]["tour"]["lower_bound_kind"], "shortest_path_one_tree");
  EXPECT_EQ(out[1]["tour"]["distances"], "sparse");
  EXPECT_EQ(out[1]["tour"]["lower_bound_kind"], "euclidean_one_tree");
  EXPECT_TRUE(out[1]["tour"].contains("sparse"));
  EXPECT_LE(out[1]["tour"]["lower_bound"].get<double>(), out[0]["tour"]["length"].get<double>());
  EXPECT_LE(out[1]["tour"]["lower_bound"].get<double>(), out[1]["tour"]["length"].get<double>());
  const auto bad = run_vigil(std::string("tour ") + kMap + " --solution " + (dir.path / "sol.json").string() + " --sparse maybe");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--sparse"), std::string::npos) << bad.output;
}

TEST(TourCli, ClearErrors) {
  VIGIL_REQUIRE_EXE();
  TempDir dir;
  const std::string prefix = std::string("tour ") + kMap + " --solution ";
  auto missing = run_vigil(prefix + (dir.path / "missing.json").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("missing.json: file not found"), std::string::npos) << missing.output;
  write(dir.path / "bad.json", "{\"guards\": [[1, 2],\n");
  auto bad = run_vigil(prefix + (dir.path / "bad.json").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("invalid JSON"), std::string::npos) << bad.output;
  write(dir.path / "outside.json", "{\"guards\": [[-100, -100]]}");
  auto outside = run_vigil(prefix + (dir.path / "outside.json").string());
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.output.find("guards[0] lies outside the workspace"), std::string::npos) << outside.output;
  auto usage = run_vigil("tour " + std::string(kMap));
  EXPECT_EQ(usage.exit_code, 2) << usage.output;
}

}  // namespace
}  // namespace vigil::test
