// The minimum 1-tree of the complete graph under c(i,j) + pi_i + pi_j, minus 2 sum(pi), by Prim
// over all pairs written here (O(n^2), node 0 special): a lower bound on every tour for any pi,
// and the oracle of the tests of the 1-tree bound and of the penalised start's ascent.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace vigil::test {

// `cost(i, j)` for 0 <= i, j < n; needs n >= 3.
template <class Cost>
double all_pairs_one_tree(int n, const Cost& cost, const std::vector<double>& pi) {
  std::vector<double> key(static_cast<std::size_t>(n), INFINITY);
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  double total = 0;
  key[1] = 0;
  for (int step = 0; step < n - 1; ++step) {
    int u = -1;
    for (int v = 1; v < n; ++v)
      if (!done[v] && (u < 0 || key[v] < key[u])) u = v;
    done[u] = 1;
    total += key[u];
    for (int v = 1; v < n; ++v)
      if (!done[v]) key[v] = std::min(key[v], cost(u, v) + pi[u] + pi[v]);
  }
  std::vector<double> at0;
  for (int v = 1; v < n; ++v) at0.push_back(cost(0, v) + pi[0] + pi[v]);
  std::sort(at0.begin(), at0.end());
  double sum_pi = 0;
  for (double p : pi) sum_pi += p;
  return total + at0[0] + at0[1] - 2 * sum_pi;
}

}  // namespace vigil::test
