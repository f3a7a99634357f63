// Coincident nodes of a coordinate instance: nodes at the same point have cost 0 to each other and
// the same cost to every other node, so the search runs on one node per point and the copies are
// put back next to it. National TSPLIB instances have many (rw1621: 866 points; lu980: 634).
#pragma once

#include <vector>

#include "tsp/distance_matrix.hpp"

namespace vigil::tsp {

struct CoincidentNodes {
  // representative[v]: index in `points` of v's point (0..points.size()-1). Points are numbered
  // in the order of their smallest node, so an instance without coincident nodes maps to itself.
  std::vector<int> representative;
  // members[p]: the nodes at point p, ascending.
  std::vector<std::vector<int>> members;
  // The instance on the distinct points (same metric), valid when reduced() is true.
  std::vector<Point> points;
  bool reduced() const { return points.size() < representative.size(); }
};

// Groups the nodes of `cost` by point. Only for the metrics where equal coordinates give cost 0
// and equal rows (EUC_2D, CEIL_2D, ATT, Euclidean): coordinates compared with ==, so exactly equal
// doubles. GEO is excluded, as TSPLIB's formula gives 1 (not 0) between equal points; matrices and
// callbacks are left alone (no coordinates). In those cases, or without coincident nodes,
// reduced() is false.
CoincidentNodes coincident_nodes(const CostFunction& cost);

// A tour of the distinct points (a permutation of 0..points.size()-1) as a tour of the nodes: each
// point's members in a row, ascending. Its length under the original cost equals the reduced
// tour's length under the reduced cost exactly (the edges between members cost 0, the others are
// the same costs).
std::vector<int> expand_tour(const CoincidentNodes& groups, const std::vector<int>& reduced_order);

// A tour of the nodes as a tour of the distinct points: each point where its first member comes.
std::vector<int> reduce_tour(const CoincidentNodes& groups, const std::vector<int>& order);

}  // namespace vigil::tsp
