// The 1-tree lower bound: never above the optimum, and close to it on the TSPLIB set.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "common/random.hpp"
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
