#include "geometry/free_space/workspace.hpp"

#include <stdexcept>

namespace vigil::geometry {

Workspace make_workspace(const Map& map, const FreeSpaceOptions& options) {
  if (options.relevance < 0) throw std::invalid_argument("relevance threshold must be non-negative");
  if (options.robot_radius < 0) throw std::invalid_argument("robot radius must be non-negative");
  Workspace w;
  w.name = map.name;
  const Map* source = &map;
  // Filter first, then shrink: both are optional, and the filter's output is already valid.
  w.region = Region::from_polygon({source->border, source->holes});
  if (options.robot_radius > 0) w.region = w.region.eroded(options.robot_radius);
  w.polygons = w.region.components();
  w.area = w.region.area();
  if (w.polygons.empty()) throw std::invalid_argument("the free space of map '" + map.name + "' is empty");
  return w;
}

}  // namespace vigil::geometry
