// Stage 2 of the pipeline: from a map to the workspace W that every algorithm works on
// (ALGORITHMS.md §1-2): optional polygon filter (relevance r), optional robot-radius shrink
// (W = map ⊖ disk(rho)), vertices snapped to the region grid so that W, its triangulation and
// its Region agree exactly.
#pragma once

#include <string>
#include <vector>

#include "geometry/map/map.hpp"
#include "geometry/region/region.hpp"

namespace vigil::geometry {

struct FreeSpaceOptions {
  double relevance = 0.0;     // r of Algorithm 1 in metres; 0 disables the filter
  double robot_radius = 0.0;  // rho; 0 treats the map as W itself
};

struct Workspace {
  std::string name;
  std::vector<PolygonWithHoles> polygons;  // W's connected parts (shrinking can split a map)
  Region region;                           // the same set on the integer grid
  double area = 0.0;                       // |W| in m^2
};

Workspace make_workspace(const Map& map, const FreeSpaceOptions& options = {});

}  // namespace vigil::geometry
