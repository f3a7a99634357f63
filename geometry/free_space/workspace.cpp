#include "geometry/free_space/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/input_error.hpp"
#include "common/parameter_error.hpp"
#include "geometry/map/filter.hpp"

namespace vigil::geometry {

namespace {
std::string shortest(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}
}  // namespace

double map_diagonal(const Map& map) {
  const BBox box = bbox(map.border);
  return box.empty() ? 0.0 : std::hypot(box.width(), box.height());
}

void check_length(const std::string& option, double value, double lo, double hi, const std::string& bounds,
                  double diagonal) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  throw ParameterError(option, "got " + shortest(value) + " m, outside " + bounds + " = [" + shortest(lo) + ", " +
                                   shortest(hi) + "] m, where D = " + shortest(diagonal) +
                                   " m is the map's bounding-box diagonal (README: \"Command line\")");
}

void check_range(const std::string& option, double range, double diagonal, bool placement) {
  if (std::isinf(range) && range > 0) return;
  const double lo = (placement ? kMinPlacementRange : kMinQueryRange) * diagonal;
  check_length(option, range, lo, kMaxRange * diagonal,
               std::string(placement ? "[1e-3 D, 1e3 D] (a placement)" : "[1e-6 D, 1e3 D]") + " or inf", diagonal);
}

void check_area_tolerance(const std::string& option, double tolerance, double area) {
  const double hi = std::max(1e-6, 1e-4 * area);
  if (std::isfinite(tolerance) && tolerance >= 0 && tolerance <= hi) return;
  throw ParameterError(option, "got " + shortest(tolerance) + " m^2, outside [0, max(1e-6 m^2, 1e-4 |W|)] = [0, " +
                                   shortest(hi) + "] m^2 for |W| = " + shortest(area) +
                                   " m^2 (a larger sliver tolerance could call an uncovered workspace complete)");
}

Workspace make_workspace(const Map& map, const FreeSpaceOptions& options) {
  Workspace w;
  w.name = map.name;
  w.diagonal = map_diagonal(map);
  check_length("--relevance", options.relevance, 0.0, w.diagonal, "[0, D]", w.diagonal);
  check_length("--robot-radius", options.robot_radius, 0.0, w.diagonal / 2, "[0, D/2]", w.diagonal);
  // Filter, then shrink (ALGORITHMS.md §2 allows either order; filtering the raw map keeps the
  // shrink's arc vertices, which are then the only vertices closer than r). Both are optional.
  Map filtered;
  const Map* source = &map;
  if (options.relevance > 0) {
    FilterOptions filter;
    filter.threshold = options.relevance;
    if (options.inside_filter) filter.inside = true, filter.max_displacement = options.relevance;
    filtered = filter_map(map, filter);
    source = &filtered;
  }
  // The Boolean rebuild of Algorithm 1 (border minus union of holes) happens here in any case.
  // A map that passed validation can still defeat it on the 1 nm grid (a feature thinner than the
  // grid, such as a 1e-10 m spike, collapses); that is a problem of the input, reported as such.
  const std::string where = map.source.empty() ? map.name : map.source;
  try {
    w.region = Region::from_polygon({source->border, source->holes});
    if (options.robot_radius > 0) w.region = w.region.eroded(options.robot_radius);
    w.polygons = w.region.components();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(where, 0,
                     std::string("the free space cannot be built on the 1 nm grid (a feature thinner than 1 nm, "
                                 "such as a spike?): ") + e.what());
  }
  w.area = w.region.area();
  if (w.polygons.empty())
    throw InputError(where, 0,
                     options.robot_radius > 0
                         ? "the free space is empty after the robot-radius shrink by " + shortest(options.robot_radius) + " m"
                         : "the free space is empty");
  return w;
}

}  // namespace vigil::geometry
