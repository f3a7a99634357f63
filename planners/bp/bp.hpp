// BP, boundary placement (Algorithm 3, ALGORITHMS.md §6): Part I covers the boundary δB of W
// shrunk by the boundary distance b, Part II the uncovered regions that do not touch the walls
// (interior), Part III the rest (exterior), each with the large/small region strategies chosen by
// the μ rule (Eq. 2). Part IV is the shared guard reduction (planners/reduce), on by default:
// BP with reduce = false is the paper's BP-notopt.
#pragma once

#include <memory>

#include "planners/guard_planner.hpp"

namespace vigil::planners {

// Parameters: boundary (b in metres; <= 0 means min(d, 1 m), §6.0), mu_interior and mu_exterior
// (0.66), length_tolerance (ε_L for δB, 1e-6 m), max_failures (consecutive iterations without a
// new guard before giving up), reduce (true).
std::unique_ptr<GuardPlanner> make_bp_planner();

}  // namespace vigil::planners
