// BP, boundary placement (Algorithm 3, ALGORITHMS.md §6): Part I covers the boundary δB of W
// shrunk by the boundary distance b, Part II the uncovered regions that do not touch the walls
// (interior), Part III the rest (exterior), each with the large/small region strategies chosen by
// the μ rule (Eq. 2). Part IV is the shared guard reduction (planners/reduce), on by default:
// BP with reduce = false is the paper's BP-notopt.
#pragma once

#include <memory>
#include <optional>

#include "geometry/region/region.hpp"
#include "planners/guard_planner.hpp"

namespace vigil::planners {

// Parameters: boundary (b in metres; <= 0 means min(d, 1 m), §6.0), mu_interior and mu_exterior
// (0.66), length_tolerance (ε_L for δB, 1e-6 m), max_failures (consecutive iterations without a
// new guard before giving up), reduce (true); samples (m of Parts II-III, 1), large_region_circle
// ("vertices" | "arc"), small_region_target ("component" | "part").
std::unique_ptr<GuardPlanner> make_bp_planner();

// §6.6, exact: "the midpoint c of the longest part of the circle (with the radius 2d ...) lying
// inside the uncovered region". The circle of `radius` around p is cut where it crosses the
// region's rings (angles in floating point: they only choose where a candidate guard goes; coverage
// is decided by exact Boolean operations); an arc is inside when its midpoint is (exact location on
// the grid), and neighbouring inside arcs join. Returns the angle (radians, [0, 2π)) of the middle
// of the longest run; 0 when the whole circle is inside; nothing when no arc is.
std::optional<double> longest_arc_inside(const geometry::Region& region, geometry::Point p, double radius);

}  // namespace vigil::planners
