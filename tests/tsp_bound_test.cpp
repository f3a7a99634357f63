// The 1-tree lower bound: never above the optimum, and close to it on the TSPLIB set.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "common/random.hpp"
#include "tests/one_tree_oracle.hpp"
#include "test_support.hpp"
#include "tsp/held_karp.hpp"
#include "tsp/one_tree.hpp"
#include "tsp/tsplib.hpp"

namespace {

using namespace vigil::tsp;

TEST(OneTree, BelowHeldKarpOptimumOnRandomInstances) {
  vigil::Rng rng(17);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 4 + trial % 9;
    DistanceMatrix m(n);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) m.set(i, j, trial % 2 ? double(1 + rng.below(50)) : rng.uniform(1, 50));
    const CostFunction c(m);
    const double opt = held_karp(c).length;
    const OneTreeBound b = one_tree_bound(c);
    EXPECT_LE(b.bound, opt + 1e-9) << "trial " << trial;
    EXPECT_GT(b.bound, 0.5 * opt);
  }
}

TEST(OneTree, TsplibBoundsWithinTenPercent) {
  VIGIL_REQUIRE_SHARED(shared);
  std::ifstream in(shared / "tsplib" / "optima.csv");
  ASSERT_TRUE(in) << "optima.csv";
  std::string line;
  std::getline(in, line);
  int count = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string name, n, opt;
    std::getline(ss, name, ',');
    std::getline(ss, n, ',');
    std::getline(ss, opt, ',');
    const double optimum = std::stod(opt);
    const TsplibInstance inst = read_tsplib((shared / "tsplib" / (name + ".tsp")).string());
    const auto t0 = std::chrono::steady_clock::now();
    OneTreeOptions o;
    const OneTreeBound b = one_tree_bound(inst.cost, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(b.bound, optimum) << name;
    EXPECT_GE(b.bound, 0.90 * optimum) << name;
    std::printf("%-10s bound %.0f = %.2f %% of %.0f (%d iterations, %.2f s)\n", name.c_str(), b.bound,
                100 * b.bound / optimum, optimum, b.iterations, s);
    ++count;
  }
  EXPECT_EQ(count, 21);
}

}  // namespace

namespace {

// The minimum 1-tree under c + pi over ALL pairs (tests/one_tree_oracle.hpp): the oracle for the
// bound's final exact evaluation, which for planar costs searches a grid instead of all pairs.
double all_pairs_one_tree(const CostFunction& c, const std::vector<double>& pi) {
  return vigil::test::all_pairs_one_tree(c.size(), [&c](int i, int j) { return c(i, j); }, pi);
}

void expect_exact_final_tree(Metric metric, const std::vector<Point>& p, const std::string& what, bool planar = true) {
  const CostFunction c(metric, p);
  OneTreeOptions o;
  o.max_iterations = 60;  // a few penalty updates, so that pi is far from zero
  const OneTreeBound b = one_tree_bound(c, o);
  const double w = all_pairs_one_tree(c, b.pi);
  const double expected = c.integral() ? std::ceil(w - 1e-6) : w;
  EXPECT_NEAR(b.bound, expected, 1e-7 * std::abs(expected)) << what;
  if (planar) {
    EXPECT_TRUE(b.planar_final) << what << ": the grid search fell back to all pairs";
  }
}

}  // namespace

TEST(OneTree, FinalTreeIsTheAllPairsMinimumOnPlanarInstances) {
  vigil::Rng rng(23);
  for (int n : {200, 700}) {
    std::vector<Point> uniform, clustered;
    for (int i = 0; i < n; ++i) uniform.push_back({rng.uniform(0, 1e5), rng.uniform(0, 1e5)});
    for (int i = 0; i < n; ++i) {
      const int cluster = i % 4;
      clustered.push_back({cluster * 1e6 + rng.uniform(0, 300), (cluster % 2) * 5e5 + rng.uniform(0, 300)});
    }
    const std::string size = " n=" + std::to_string(n);
    expect_exact_final_tree(Metric::Euclidean, uniform, "uniform" + size);
    expect_exact_final_tree(Metric::Euc2D, uniform, "uniform EUC_2D" + size);
    expect_exact_final_tree(Metric::Att, uniform, "uniform ATT" + size);
    // Tight clusters far apart: the largest tree edge spans the gap, so the radius holds whole
    // clusters and the search may give way to Prim over all pairs; the value must agree either way.
    expect_exact_final_tree(Metric::Ceil2D, clustered, "clusters CEIL_2D" + size, false);
  }
  std::vector<Point> line;
  for (int i = 0; i < 300; ++i) line.push_back({static_cast<double>((i * 101) % 300), 0.0});
  expect_exact_final_tree(Metric::Euc2D, line, "collinear");
}
