// Region helpers the planners share. drop_slivers_by_subtraction removes the components of U no
// larger than ε_A (ALGORITHMS.md §1 sliver tolerance) by subtracting them, so that the result is
// always a subset of the input; Region::drop_slivers rebuilds the region from component rings and
// was seen to turn a hole of W into filled area (dense.txt, r = 5 cm, first RDS guard at d = 4).
#pragma once

#include "geometry/region/region.hpp"

namespace vigil::planners {

inline geometry::Region& drop_slivers_by_subtraction(geometry::Region& region, double max_area) {
  geometry::Region slivers;
  for (const auto& component : region.components())
    if (geometry::area(component) <= max_area) slivers.unite(geometry::Region::from_polygon(component));
  if (!slivers.empty()) region.subtract(slivers);
  return region;
}

}  // namespace vigil::planners
