#include "geometry/free_space/workspace.hpp"

#include <stdexcept>

#include "geometry/map/filter.hpp"

namespace vigil::geometry {

Workspace make_workspace(const Map& map, const FreeSpaceOptions& options) {
  if (options.relevance < 0) throw std::invalid_argument("relevance threshold must be non-negative");
  if (options.robot_radius < 0) throw std::invalid_argument("robot radius must be non-negative");
  Workspace w;
  w.name = map.name;
  // Filter, then shrink (ALGORITHMS.md §2 allows either order; filtering the raw map keeps the
  // shrink's arc vertices, which are then the only vertices closer than r). Both are optional.
  Map filtered;
  const Map* source = &map;
  if (options.relevance > 0) {
    FilterOptions filter;
    filter.threshold = options.relevance;
    filtered = filter_map(map, filter);
    source = &filtered;
  }
  // The Boolean rebuild of Algorithm 1 (border minus union of holes) happens here in any case.
  w.region = Region::from_polygon({source->border, source->holes});
  if (options.robot_radius > 0) w.region = w.region.eroded(options.robot_radius);
  w.polygons = w.region.components();
  w.area = w.region.area();
  if (w.polygons.empty()) throw std::invalid_argument("the free space of map '" + map.name + "' is empty");
  return w;
}

}  // namespace vigil::geometry
