#include "tsp/held_karp.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace vigil::tsp {

ExactTour held_karp(const CostFunction& cost) {
  const int n = cost.size();
  if (n > kHeldKarpMaxNodes) throw std::invalid_argument("held_karp: n > " + std::to_string(kHeldKarpMaxNodes));
  if (n == 0) return {};
  if (n == 1) return ExactTour{{0}, 0.0};
  if (n == 2) return ExactTour{{0, 1}, 2.0 * cost(0, 1)};
  // Node 0 is the fixed start; subsets range over nodes 1..n-1 (bit k-1 for node k).
  // best[S][k]: shortest path from 0 through exactly S ending at k (k in S).
  const int m = n - 1;
  const std::size_t full = (std::size_t{1} << m);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> best(full * m, kInf);
  std::vector<signed char> parent(full * m, -1);
  for (int k = 0; k < m; ++k) best[(std::size_t{1} << k) * m + k] = cost(0, k + 1);
  for (std::size_t s = 1; s < full; ++s) {
    for (int k = 0; k < m; ++k) {
      if (!(s & (std::size_t{1} << k))) continue;
      const double here = best[s * m + k];
      if (here == kInf) continue;
      for (int j = 0; j < m; ++j) {
        if (s & (std::size_t{1} << j)) continue;
        const std::size_t t = s | (std::size_t{1} << j);
        const double v = here + cost(k + 1, j + 1);
        if (v < best[t * m + j]) {
          best[t * m + j] = v;
          parent[t * m + j] = static_cast<signed char>(k);
        }
      }
    }
  }
  double length = kInf;
  int last = -1;
  for (int k = 0; k < m; ++k) {
    const double v = best[(full - 1) * m + k] + cost(k + 1, 0);
    if (v < length) {
      length = v;
      last = k;
    }
  }
  if (last < 0) throw std::invalid_argument("held_karp: no finite tour (a cost is infinite or NaN)");
  std::vector<int> reversed;
  std::size_t s = full - 1;
  for (int k = last; k >= 0;) {
    reversed.push_back(k + 1);
    const int p = parent[s * m + k];
    s &= ~(std::size_t{1} << k);
    k = p;
  }
  ExactTour result;
  result.order.push_back(0);
  result.order.insert(result.order.end(), reversed.rbegin(), reversed.rend());
  result.length = length;
  return result;
}

}  // namespace vigil::tsp
