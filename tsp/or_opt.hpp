// Or-opt (Or 1976): move a segment of one to three nodes elsewhere in the tour, reversed or not,
// between two tour neighbours x, next(x) where x is a candidate of one of its ends. Written over
// any tour with next/prev/between and a flip callback, so that the solver logs the flips (to
// undo a kick) and the tests can run it on a bare tour.
#pragma once

#include <algorithm>
#include <vector>

#include "tsp/distance_matrix.hpp"
#include "tsp/neighbours.hpp"

namespace vigil::tsp {

// Finds the best improving Or-opt move of a segment that has t1 as one end (at most `max_len`
// nodes, extending forward or backward from t1) and applies it with at most three calls
// flip(a, b), each meaning tour.reverse_path(a, b). Returns the gain (the tour got shorter by
// exactly this much under `cost`, a CostFunction or any cost(i, j) callable such as the solver's
// penalised costs), 0 when no move gains more than eps; `ends` receives the nodes whose tour
// edges changed.
template <class Tour, class Cost, class Flip>
double or_opt_move(const Tour& tour, const Cost& cost, const std::vector<std::vector<Neighbour>>& cand, int t1,
                   int max_len, double eps, Flip&& flip, std::vector<int>& ends) {
  const int n = tour.size();
  if (n < 8) return 0;
  struct Best {
    double gain = 0;
    int s1 = -1, s2 = -1, x = -1, y = -1;
    bool reversed = false;  // x joins s2 (and s1 joins y) instead of x - s1 ... s2 - y
  } best;
  best.gain = eps;
  for (int dir = 0; dir < 2; ++dir) {
    int s1 = t1, s2 = t1;  // the segment s1..s2 along the tour
    for (int len = 1; len <= max_len; ++len) {
      if (len > 1) {
        if (dir == 0) s2 = tour.next(s2);
        else s1 = tour.prev(s1);
      }
      if (dir == 1 && len == 1) continue;  // the one-node segment was tried forward
      const int p = tour.prev(s1), q = tour.next(s2);
      if (p == q || q == s1) break;
      const double removed = cost(p, s1) + cost(s2, q) - cost(p, q);
      if (removed <= eps) continue;
      for (int end = 0; end < 2; ++end) {
        const int e = end == 0 ? s1 : s2;
        for (const Neighbour& nb : cand[e]) {
          if (nb.cost >= removed) break;  // the insertion costs at least d(e, x) - ... > removed
          const int x = nb.node;
          if (tour.between(s1, x, s2)) continue;
          // Both tour edges at x: (x, next(x)) and (prev(x), x).
          for (int side = 0; side < 2; ++side) {
            const int a = side == 0 ? x : tour.prev(x), b = side == 0 ? tour.next(x) : x;
            if (a == p && b == s1) continue;
            if (a == s2 && b == q) continue;
            if (tour.between(s1, b, s2) || tour.between(s1, a, s2)) continue;
            // a - s1..s2 - b, or a - s2..s1 - b.
            const double plain = cost(a, s1) + cost(s2, b) - cost(a, b);
            const double flipped = cost(a, s2) + cost(s1, b) - cost(a, b);
            const double g = removed - std::min(plain, flipped);
            if (g > best.gain) best = {g, s1, s2, a, b, flipped < plain};
          }
        }
      }
    }
  }
  if (best.s1 < 0) return 0;
  const int s1 = best.s1, s2 = best.s2, x = best.x, y = best.y;
  const int p = tour.prev(s1), q = tour.next(s2);
  // p [S] [A = q..x] y  ->  p [A^r S^r] y  ->  p [A S^r] y  (x - s2 ... s1 - y)  [-> p A S y].
  ends.assign({p, q, s1, s2, x, y});
  flip(s1, x);
  if (q != x) {
    // A now reads x..q forward, or q..x when the first flip reversed the other side.
    if (tour.between(x, q, s2)) flip(x, q);
    else flip(q, x);
  }
  if (!best.reversed && s1 != s2) {
    if (tour.between(s2, s1, y)) flip(s2, s1);
    else flip(s1, s2);
  }
  return best.gain;
}

}  // namespace vigil::tsp
