// Region helpers the planners share. drop_slivers_by_subtraction removes the components of U no
// larger than ε_A (ALGORITHMS.md §1 sliver tolerance) by subtracting them, so that the result is
// a subset of the input by construction. Region::drop_slivers, which rebuilds U from the kept
// components, gives the same set (its hole-filling bug was fixed in ad211d7) but other rings, in
// another order, and the border and interior samplers walk U's rings in order.
#pragma once

#include <vector>

#include "geometry/region/region.hpp"

namespace vigil::planners {

// Returns what was dropped (empty when nothing was), for callers that log what left U.
inline geometry::Region drop_slivers_by_subtraction(geometry::Region& region, double max_area) {
  // The slivers are components, so their interiors are disjoint: kept as one piece each, a tile of
  // U is clipped only by the slivers that meet it. Uniting them one by one copied the growing
  // union every time (quadratic: most of the raw-map repair's time on rus02, d = 5), and one union
  // as a single piece made every tile of U clip against all of them.
  std::vector<geometry::PolygonWithHoles> slivers;
  for (auto& component : region.components())
    if (geometry::area(component) <= max_area) slivers.push_back(std::move(component));
  if (slivers.empty()) return {};
  geometry::Region dropped = geometry::Region::disjoint_union(slivers);
  region.subtract(dropped);
  return dropped;
}

}  // namespace vigil::planners
