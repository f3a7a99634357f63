// Exact TSP by the Held-Karp dynamic programme (Held and Karp 1962) over subsets, O(2^n n^2)
// time: the test oracle for the heuristics and the solver's own method for tiny instances.
#pragma once

#include <vector>

#include "tsp/distance_matrix.hpp"

namespace vigil::tsp {

// Largest n accepted: 2^16 * 16 states of doubles is 8 MB and well under a second.
inline constexpr int kHeldKarpMaxNodes = 16;

struct ExactTour {
  std::vector<int> order;  // starts at node 0
  double length = 0;
};

// Optimal closed tour for 1 <= n <= kHeldKarpMaxNodes (n = 0 gives an empty tour). Throws
// std::invalid_argument for larger n.
ExactTour held_karp(const CostFunction& cost);

}  // namespace vigil::tsp
