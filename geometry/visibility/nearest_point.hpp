// The nearest point of the workspace W to a point that may lie outside it: Table 7's procedure
// moves a perturbed guard outside W there (ALGORITHMS.md §8.1, policy "nearest"), and robust
// placement (planners/robust) moves its ring points there the same way.
#pragma once

#include "geometry/free_space/workspace.hpp"
#include "geometry/visibility/visibility.hpp"

namespace vigil::geometry {

// The nearest point of W to p, a point of W (index.contains is true for it). p in W is returned
// unchanged; otherwise p is projected onto the closest boundary edge of the workspace polygons
// and the rounded projection is nudged into W. Throws std::runtime_error when even that fails.
Point nearest_point_in(const Workspace& workspace, const VisibilityIndex& index, Point p);

}  // namespace vigil::geometry
