// Chained Lin-Kernighan for the symmetric TSP, after Applegate, Cook and Rohe, "Chained
// Lin-Kernighan for large traveling salesman problems" (2003), i.e. Concorde's linkern:
// LK moves (Lin and Kernighan 1973) repaired by double-bridge kicks placed near each other;
// started from, and searching over, the penalised costs of a short 1-tree ascent, as LKH does.
#pragma once

#include <cstdint>
#include <vector>

#include "tsp/distance_matrix.hpp"
#include "tsp/neighbours.hpp"
#include "tsp/one_tree.hpp"

namespace vigil::tsp {

// The level from which LK moves also grow from the t1 end by default: the first level without
// backtracking in linkern (LINKERN/linkern.c defines MAK_MORTON but not FULL_MAK_MORTON, so its
// Mak-Morton moves are in step_noback only: the levels past its BACKTRACK = 4 backtracking ones,
// breadth 4, 3, 3, 2; ours backtrack at levels 1-3, breadth 5, 3, 2). Measured at equal CPU
// budgets against never and against level 4 (README, "Mak-Morton moves past the backtracking
// levels").
inline constexpr int kMakMortonFrom = 5;

struct LkOptions {
  std::uint64_t seed = 1;
  long long kicks = -1;       // number of kicks; < 0 means n (linkern's default), the points' n where nodes coincide
  double time_limit = 0;      // seconds for the whole solve; <= 0 means no limit
  // The time limits (time_limit, bound_time_limit) count this process's CPU seconds, as linkern's
  // -t does, instead of wall seconds: for budgets compared on a loaded machine.
  bool cpu_clock = false;
  // The candidate lists of solve_tsp(cost, options): the `quadrant` nearest per quadrant (only
  // with coordinates) filled up to `neighbours` nearest, then closed under symmetry
  // (symmetric_closure, neighbours.hpp) as linkern's quadrant set is. Measured against the lists
  // of before (10, one-way): README, "Symmetric candidate lists".
  int neighbours = 8;
  int quadrant = 2;
  bool symmetric_candidates = true;
  int max_depth = 50;         // LK search depth (number of flips in one move)
  // From this level of an LK move on (1 = its first flip), the chain may also grow from its t1
  // end (Mak-Morton moves), both ends competing for the one alternative tried there; 0: never.
  // The default is linkern's rule (kMakMortonFrom). 2 starts at the second level, where both ends
  // also compete for the backtracking breadth of levels 2 and 3: better tours at the same number
  // of kicks (rat195 hits the optimum 7/10 seeds instead of 3/10) at about twice the time.
  int mak_morton_from = kMakMortonFrom;
  // Also try Or-opt moves (segments of 1-3 nodes moved elsewhere, tsp/or_opt.hpp) from a node
  // where LK found no improving move.
  bool or_opt = false;
  // Also compute the 1-tree bound (not part of `seconds`). Without a time limit it runs on a second
  // thread beside the kicks, steered by the first LK pass's tour; with one, after the search.
  bool lower_bound = true;
  double bound_time_limit = 0;  // <= 0: the bound's deterministic iteration budget only
  std::vector<int> initial_tour;  // optional start tour (a permutation); else the one below
  // Without initial_tour: start from the greedy tour over the penalised costs c(i,j) + pi_i + pi_j
  // of kStartIterations steps of the bound's subgradient ascent (start_penalties, one_tree.hpp),
  // as LKH's start tours follow its penalised alpha-nearness (Helsgaun 2000); false: the plain
  // greedy tour. With a time limit the ascent must end within kStartShare of it; cut short there,
  // its penalties are used if it got to kStartMinIterations steps, else the start is the plain
  // greedy tour (judged first at its second step). Measured: README, "Fourteenth round:
  // the penalised start".
  bool penalised_start = true;
  // Search over the penalised costs c(i,j) + pi_i + pi_j of that start's pi, as LKH searches
  // over its transformed costs (LKH's CreateCandidateSet adds Pi to every cost after the ascent;
  // Helsgaun 2000). Every tour's length moves by the same 2 sum(pi), so every move gains the same
  // and the kicks keep the same tours; what changes is which moves LK's gain criterion (every
  // partial sum positive) admits and the order in which the candidates are tried. Only with the
  // penalised start, and only when its ascent ran; false: the plain costs. Measured: README,
  // "Fifteenth round: the penalised search".
  bool penalised_search = true;
  // The tour is an array below this many nodes and a two-level list (tsp/two_level_tour.hpp) from
  // it on; <= 0 means kTwoLevelFrom, the measured crossing point.
  int two_level_from = 0;
};

// Where the two-level list starts to pay: CPU seconds of the search, median of seeds 1-5, n kicks,
// array / list, remeasured at 0951bae (the list with links across segments and a tour-wide bit;
// `bm_tsp --variants 5`, load 1.0): rat783 0.15 / 0.16, lu980 0.17 / 0.18, rw1621 0.29 / 0.30,
// u2000 0.77 / 0.72, c2000 0.93 / 0.96, fnl4461 1.87 / 1.59, u5000 2.27 / 1.96, c5000
// 3.03 / 2.84, u10000 6.35 / 4.41, c10000 8.26 / 6.24. The array is ahead below 2,000 nodes, the
// two level at 2,000, the list ahead from 4,461 on.
inline constexpr int kTwoLevelFrom = 2000;

// The share of a time limit the penalised start's ascent may spend (LkOptions::penalised_start).
inline constexpr double kStartShare = 0.1;
// The fewest ascent steps whose penalties a time-limited start uses when the share ends the ascent
// before its kStartIterations (150), a sixth of them. The first steps overshoot: after five the
// best 1-tree is often still the plain one (tests/tsp_start_test.cpp). Measured at 2 s of CPU
// (README, "Fifteenth round", the cut ascent): spending the share on the 6-7 steps that fit on
// u20000 and c20000 made their tours 0.04-0.07 % longer than the greedy start's; the penalties of
// u10000 (42 steps), c10000 (57), fnl4461, u5000 and c5000 (126-145) made them 0.05-0.15 % shorter.
inline constexpr int kStartMinIterations = kStartIterations / 6;

struct TspResult {
  std::vector<int> order;    // closed tour as a permutation of 0..n-1, starting at node 0
  double length = 0;         // recomputed from the costs
  // The length as the search tracked it (the start tour's, minus every move's claimed gain, plus
  // every kept kick's change): equal to `length` when every gain was claimed right; for tests.
  double search_length = 0;
  double lower_bound = 0;    // 1-tree bound, or the length itself when solved exactly; 0 if off
  double gap = 0;            // 100 * (length - lower_bound) / lower_bound, in percent
  double seconds = 0;        // wall time of the tour search (candidates, start tour, LK, kicks)
  double bound_seconds = 0;  // wall time of the lower bound (beside the search when it ran beside it)
  // Wall time the solve spent on the bound after the search ended: all of bound_seconds when it ran
  // after it, only the wait for its thread when it ran beside (0 when it finished first).
  double bound_wait_seconds = 0;
  long long kicks = 0;       // kicks performed
  bool exact = false;        // solved by Held-Karp (n <= 12): the tour is optimal
};

// Solves with Held-Karp for n <= 12 and chained LK otherwise. Deterministic for a given seed
// unless the time limit cuts the run short.
TspResult solve_tsp(const CostFunction& cost, const LkOptions& options = {});
TspResult solve_tsp(const DistanceMatrix& matrix, const LkOptions& options = {});
// The same with the caller's candidate lists (each sorted by cost, costs equal to cost(i, node),
// none empty for n > 12) instead of candidate_lists(): for a Callback cost, where finding the
// nearest neighbours would take n^2 costs. The 1-tree bound also evaluates all n^2 costs once,
// so with such a cost set lower_bound = false and bound the tour by other means.
TspResult solve_tsp(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& candidates,
                    const LkOptions& options = {});

}  // namespace vigil::tsp
