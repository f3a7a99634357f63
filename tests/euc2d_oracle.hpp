// TSPLIB's EUC_2D written out in the tests (nint of the Euclidean distance), with tour lengths
// re-summed from it and integral uniform points: oracles that share no code with tsp/.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/random.hpp"
#include "tsp/distance_matrix.hpp"

namespace vigil::test {

// n points with integral coordinates drawn uniformly from [0, side).
inline std::vector<tsp::Point> uniform_points(int n, std::uint64_t seed, double side) {
  Rng rng(seed);
  std::vector<tsp::Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {std::floor(rng.uniform(0, side)), std::floor(rng.uniform(0, side))};
  return p;
}

inline double nint_distance(const std::vector<tsp::Point>& p, int i, int j) {
  const double dx = p[i].x - p[j].x, dy = p[i].y - p[j].y;
  return std::floor(std::sqrt(dx * dx + dy * dy) + 0.5);
}

// The closed tour's length, re-summed from nint_distance.
inline double resummed(const std::vector<tsp::Point>& p, const std::vector<int>& tour) {
  double L = 0;
  for (std::size_t k = 0; k < tour.size(); ++k) L += nint_distance(p, tour[k], tour[(k + 1) % tour.size()]);
  return L;
}

}  // namespace vigil::test
