// CPP, convex polygon partitioning (ALGORITHMS.md §3): split W into convex pieces (the "primal
// convex partition", partition.hpp), split every piece that one guard cannot cover within range,
// and put one guard in each piece.
#pragma once

#include <memory>
#include <vector>

#include "geometry/polygon.hpp"
#include "planners/cpp/partition.hpp"
#include "planners/guard_planner.hpp"

namespace vigil::planners {

// Parameters: partition ("hertel_mehlhorn" | "triangles" | "trapezoids" | "trapezoids_merged",
// partition.hpp), guard_position ("mec" | "centroid"),
// feasibility ("inradius": distance <= d cos(pi/k), default; "range": <= d, the paper's literal
// test, which the 24-gon does not always honour), max_depth (64), grid fallback always on.
std::unique_ptr<GuardPlanner> make_cpp_planner();

// Minimum enclosing circle of a point set (centre, radius).
struct Circle {
  geometry::Point centre;
  double radius = 0;
};
Circle min_enclosing_circle(const std::vector<geometry::Point>& points);

}  // namespace vigil::planners
