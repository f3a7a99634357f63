// Greedy set cover over dual samples (issue 12 §2, not in the paper): a modern baseline beside CPP,
// RDS and BP. Points sampled in the uncovered region U stand for what is still to be seen; points of
// their d-visibility regions are the candidate guards (each sees its sample: the "dual" of a guard);
// the candidate that sees most of U is chosen, with lazy re-evaluation, until U is empty.
#pragma once

#include <memory>

#include "planners/guard_planner.hpp"

namespace vigil::planners {

// Parameters: samples (points drawn in U per round, 20), candidates (guard candidates drawn in each
// sample's visibility region, 10; the sample itself is one more), prune (drop guards whose whole
// view the others see, last-chosen first; true), max_rounds (a cap that turns a stuck run into an
// error, 100000).
std::unique_ptr<GuardPlanner> make_greedy_planner();

}  // namespace vigil::planners
