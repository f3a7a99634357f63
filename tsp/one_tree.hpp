// Held-Karp 1-tree lower bound (Held and Karp 1970, 1971) with subgradient optimisation of node
// penalties, step sizes after Volgenant and Jonker (1982). Any penalty vector gives a valid
// bound; the subgradient search only makes it tighter (typically within 1 % of the optimum).
#pragma once

#include <functional>
#include <vector>

#include "tsp/distance_matrix.hpp"
#include "tsp/neighbours.hpp"

namespace vigil::tsp {

struct OneTreeOptions {
  // Length of a known tour; steers the step size. <= 0: a greedy tour is computed.
  double upper_bound = 0;
  // A known tour (optional): its edges join the sparse graph used for large n (keeps it connected).
  std::vector<int> tour;
  // Subgradient iterations; <= 0 picks clamp(3e6 / n, 100, 3000) for n <= 150 and 300 above (a
  // measured cap, one_tree.cpp), which bounds the work by the instance size rather than by the
  // clock, so the same input always gives the same bound.
  int max_iterations = 0;
  double time_limit = 0;  // optional wall-clock cap in seconds (<= 0: none); makes the bound machine-dependent
  bool cpu_clock = false;  // time_limit counts this process's CPU seconds instead
};

struct OneTreeBound {
  double bound = 0;         // valid lower bound on the optimal tour (rounded up for integral costs)
  std::vector<double> pi;   // penalties that attained it
  int iterations = 0;
  double seconds = 0;
  bool tour_found = false;  // the best 1-tree was a tour: the bound is the optimum
  // How the final exact 1-tree was found for n > 150: over the grid-searched edges of planar costs
  // (one_tree.cpp, planar_one_tree) or by Prim over all n^2 pairs.
  bool planar_final = false;
};

// For n <= 150 every iteration builds the exact 1-tree in O(n^2). For larger n the iterations
// use a sparse candidate graph (O(m log n) each) and the returned bound is re-evaluated once
// exactly with the best penalties, so it stays a true lower bound: over all pairs within a radius
// that provably holds every edge of the complete graph's minimum tree (planar costs), or by Prim
// over all pairs.
OneTreeBound one_tree_bound(const CostFunction& cost, const OneTreeOptions& options = {});

// The penalised start tour's iterations (LkOptions::penalised_start): half the bound's 300 on the
// sparse graph, with half its period (the step halves after 8 iterations without a better value
// instead of 15). Measured against the bound's full ascent and against 50 and 100 steps in
// README, "Fourteenth round: the penalised start".
inline constexpr int kStartIterations = 150;

// Node penalties pi for a start tour and for the search's costs (LkOptions::penalised_start,
// penalised_search): kStartIterations steps of the bound's subgradient ascent
// over `graph` (closed under symmetry here, with the edges of `tour` added), steered by `tour`'s
// length. Only the iterations: no exact 1-tree follows, so its value is no bound, and the
// penalties are those of the best 1-tree met on that graph. `graph` may be any candidate lists,
// so that callback costs are asked for those edges and the tour's only. `stop` is asked after
// every 1-tree (the k-th ask follows the k-th); once it says yes the ascent ends, with the
// penalties of the best 1-tree met so far (the caller decides whether so few steps are worth
// using: LkOptions::penalised_start).
std::vector<double> start_penalties(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& graph,
                                    const std::vector<int>& tour, const std::function<bool()>& stop = {});

}  // namespace vigil::tsp
