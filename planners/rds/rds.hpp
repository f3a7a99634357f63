// RDS, randomized dual sampling, area version (Algorithm 2, ALGORITHMS.md §5): repeatedly draw a
// point p_b on the border of the uncovered region U, draw m samples in visible(W, d, p_b), and
// place the guard at the sample that sees most of U.
#pragma once

#include <memory>

#include "planners/guard_planner.hpp"

namespace vigil::planners {

// Parameters: samples (m = 25), max_retries (consecutive failed iterations before giving up).
std::unique_ptr<GuardPlanner> make_rds_planner();

}  // namespace vigil::planners
