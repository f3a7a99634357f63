// The tour-aware planner (issue 12 §3, not in the paper): minimises the inspection tour itself at
// exact coverage. From a start set (greedy or BP) and its tour, rounds move each guard toward its
// tour neighbours within the region where it still sees its private part, drop guards the others
// now cover, and re-optimise the tour by chained LK from the current order.
//
// The paper names the gap it leaves (Abstract): "However the decoupled approach provides a
// feasible solution, its overall quality can be poor, because the sub-problems are solved
// independently." Its BP only guides sampling toward short paths; this planner optimises the
// quantity the paper measures, "the length of the inspection path", with the tour in the loop.
#pragma once

#include <memory>

#include "planners/guard_planner.hpp"

namespace vigil::planners {

// Parameters: start ("greedy" | "bp": the planner whose verified set, with its own defaults and
// the same seed, is the start), rounds (at most this many move/remove/re-tour rounds, 4), steps
// (candidate positions per guard and round, 5: the fractions 1, 1/2, ..., 1/16 of the way to the
// shortest path between its tour neighbours), tsp_seed and tsp_kicks (the chained-LK budget of
// every internal tour; keep them equal to the sweep's `tsp` so that the start and final tours are
// the ones the pipeline computes: 1 and -1), boundary (BP's b for start = "bp", the sweep's
// per-map table fills it in as for BP; <= 0: BP's default). Part IV is off by default (it would move guards after
// the tour was optimised).
std::unique_ptr<GuardPlanner> make_tour_planner();

}  // namespace vigil::planners
