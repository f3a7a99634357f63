// The inspection tour of ALGORITHMS.md §7 step 3: the closed TSP tour over the guards under the
// shortest-path distances of W, solved by the in-tree solver, expanded into the real path.
#pragma once

#include <vector>

#include "distance/guard_distances.hpp"
#include "tsp/chained_lk.hpp"

namespace vigil::distance {

struct InspectionTour {
  std::vector<int> order;   // indices into the guards, each once
  double length = 0;        // metres, summed in floating point along `path`
  double lower_bound = 0;   // metres; a valid bound on the optimal tour length
  std::vector<Point> path;  // closed polyline in W: first point == last point == guards[order[0]]
  double solve_seconds = 0;
  bool exact = false;       // the order is optimal for the millimetre costs (Held-Karp or n <= 3)
};

// 0 guards: empty; 1 guard: length 0; 2 guards: there and back (twice the path, §7). Otherwise the
// solver sees edge lengths rounded to integer millimetres (§7 "Integer edge costs"); the reported
// length is recomputed from the real paths, and the solver's bound is lowered by n/2 mm so that
// it stays a bound for the unrounded lengths. Throws std::invalid_argument when two guards lie in
// different connected parts of W.
InspectionTour inspection_tour(const GuardDistances& distances, const tsp::LkOptions& options = {});

}  // namespace vigil::distance
