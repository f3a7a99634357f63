// Region helpers the planners share. drop_slivers_by_subtraction removes the components of U no
// larger than ε_A (ALGORITHMS.md §1 sliver tolerance) by subtracting them, so that the result is
// always a subset of the input; Region::drop_slivers rebuilds the region from component rings and
// was seen to turn a hole of W into filled area (dense.txt, r = 5 cm, first RDS guard at d = 4).
#pragma once

#include <vector>

#include "geometry/region/region.hpp"

namespace vigil::planners {

inline geometry::Region& drop_slivers_by_subtraction(geometry::Region& region, double max_area) {
  // The slivers are components, so their interiors are disjoint: kept as one piece each, a tile of
  // U is clipped only by the slivers that meet it. Uniting them one by one copied the growing
  // union every time (quadratic: most of the raw-map repair's time on rus02, d = 5), and one union
  // as a single piece made every tile of U clip against all of them.
  std::vector<geometry::PolygonWithHoles> slivers;
  for (auto& component : region.components())
    if (geometry::area(component) <= max_area) slivers.push_back(std::move(component));
  if (!slivers.empty()) region.subtract(geometry::Region::disjoint_union(slivers));
  return region;
}

}  // namespace vigil::planners
