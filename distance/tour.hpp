// The inspection tour of ALGORITHMS.md §7 step 3: the closed TSP tour over the guards under the
// shortest-path distances of W, solved by the in-tree solver, expanded into the real path. Over a
// dense matrix, or (many guards) over sparse candidate lists with distances computed on demand.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "distance/guard_distances.hpp"
#include "tsp/chained_lk.hpp"

namespace vigil::distance {

// Candidate lists of the sparse tour (GuardDistances without a matrix).
// Guards in different connected parts of W: no closed tour exists (a user's input, e.g. a robot
// radius that closes a corridor).
struct DisconnectedWorkspace : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct SparseTourOptions {
  int neighbours = 10;           // k: candidates per guard, nearest by shortest-path length
  int euclidean_neighbours = 20;  // guards examined per guard: this many nearest in the plane ...
  int quadrant = 2;               // ... plus this many nearest per quadrant (kept as candidates)
};

struct SparseTourStats {
  std::size_t candidate_edges = 0;     // sum of the list lengths
  std::size_t certified_lists = 0;     // lists proven to hold the k nearest by shortest path
  std::size_t distance_evaluations = 0;  // shortest-path lengths computed (candidates + solver misses)
  std::size_t cache_hits = 0;           // solver costs answered from the candidate lists or the cache
  double candidates_s = 0;              // connectivity check + candidate lists
  double bound_s = 0;                   // the Euclidean Held-Karp bound
};

struct InspectionTour {
  std::vector<int> order;   // indices into the guards, each once
  double length = 0;        // metres, summed in floating point along `path`
  double lower_bound = 0;   // metres; a valid bound on the optimal tour length
  // Which bound: "shortest_path_one_tree" (dense: Held-Karp on the millimetre shortest-path
  // costs, less n/2 mm), "euclidean_one_tree" (sparse: Held-Karp on straight-line distances),
  // "exact" (n <= 3 or Held-Karp's optimum: the bound is the length).
  std::string lower_bound_kind;
  std::vector<Point> path;  // closed polyline in W: first point == last point == guards[order[0]]
  double solve_seconds = 0;
  bool exact = false;       // the order is optimal for the millimetre costs (Held-Karp or n <= 3)
  SparseTourStats sparse;   // sparse mode only
};

// 0 guards: empty; 1 guard: length 0; 2 guards: there and back (twice the path, §7). Otherwise the
// solver sees edge lengths rounded to integer millimetres (§7 "Integer edge costs"); the reported
// length is recomputed from the real paths. Throws std::invalid_argument when two guards lie in
// different connected parts of W (the same message in both storages).
// Dense storage: the matrix is rounded and solved as it is; the solver's 1-tree bound is lowered by
// n/2 mm so that it stays a bound for the unrounded lengths.
// On-demand storage (GuardDistances without a matrix): candidate lists of the k guards nearest by
// shortest path (`sparse`), costs computed on demand and cached, memory O(n k); the bound is the
// Held-Karp 1-tree bound of the Euclidean distances between the guards (see tour.cpp for why it
// bounds the shortest-path tour).
InspectionTour inspection_tour(const GuardDistances& distances, const tsp::LkOptions& options = {},
                               const SparseTourOptions& sparse = {});

// The tour checked against W and the guards, as the pipeline does after every solve: the order
// visits each guard once, the path is closed, every segment of it lies in W (SegmentWalker), the
// guards appear along it in tour order, and its length re-summed equals tour.length. Returns
// the first violation, or "" when there is none.
std::string check_tour(const GuardDistances& distances, const InspectionTour& tour);

}  // namespace vigil::distance
