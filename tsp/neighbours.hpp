// Candidate neighbour lists and the greedy-edge start tour shared by chained Lin-Kernighan and
// the 1-tree bound. Restricting moves to a few near neighbours per node is what makes LK fast
// (Lin and Kernighan 1973; Applegate, Cook and Rohe 2003 use quadrant neighbours for geometry).
#pragma once

#include <vector>

#include "tsp/distance_matrix.hpp"

namespace vigil::tsp {

struct Neighbour {
  int node;
  double cost;
};

// For every node, up to `k` candidates sorted by cost: with coordinates, the `quadrant` nearest
// in each of the four quadrants around the node first, filled up with the nearest overall;
// without coordinates, the k nearest. (j in list(i) does not imply i in list(j).) With coordinates a bucket grid searched in rings, O(n k) on
// well-spread points (tsp/planar_grid.hpp); otherwise O(n^2).
std::vector<std::vector<Neighbour>> candidate_lists(const CostFunction& cost, int k, int quadrant);

// The lists closed under symmetry: i joins list(j) wherever j is in list(i), with the same cost
// (costs are symmetric), each list then sorted by (cost, node) and free of repeats. linkern's
// candidate set is of this kind (`LINKERN/lk_main.c`: the quadrant neighbours taken as undirected
// edges); an edge of the tour that only one of its ends lists is then a move from both ends.
std::vector<std::vector<Neighbour>> symmetric_closure(std::vector<std::vector<Neighbour>> lists);

// Greedy edge tour (shortest feasible edges first among the candidate edges, then fragments
// joined end to end by nearest free endpoint). Returns a node order.
std::vector<int> greedy_tour(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& candidates);

// The greedy edge tour over the penalised costs c(i,j) + pi_i + pi_j of the candidate edges (node
// penalties of a 1-tree ascent, tsp/one_tree.hpp: start_penalties); the fragments are then joined
// as greedy_tour joins them (by plain costs; for callback costs through the lists, by their
// penalised costs). The start tour of chained LK (LkOptions::penalised_start).
std::vector<int> penalised_greedy_tour(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& candidates,
                                       const std::vector<double>& pi);

}  // namespace vigil::tsp
