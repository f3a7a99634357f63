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
  // The filter's inside variant (geometry/map/filter.hpp FilterOptions::inside, not in the
  // paper): W after the filter is a subset of the map's free space and within r of it.
  bool inside_filter = false;
};

struct Workspace {
  std::string name;
  std::vector<PolygonWithHoles> polygons;  // W's connected parts (shrinking can split a map)
  Region region;                           // the same set on the integer grid
  double area = 0.0;                       // |W| in m^2
  double diagonal = 0.0;                   // D: the map's bounding-box diagonal (m), see below
};

// Bounds on every length parameter, relative to the map's size D = the diagonal of the map
// border's bounding box (README, "Command line"). Values outside them are refused with a
// vigil::ParameterError naming the option, before any work: a single number must not buy
// unbounded time or memory (a huge boundary b or robot radius ρ, a range below the grid) nor a
// silently wrong result (a range so small or large that double rounding decides the answer).
//   relevance r        [0, D]
//   robot radius ρ     [0, D/2]    (a larger ρ leaves no free space)
//   BP boundary b      (0, D/2]    (<= 0 selects the default min(d, 1 m))
//   range d            inf, or [1e-6 D, 1e3 D] for a query (visibility, coverage) and
//                      [1e-3 D, 1e3 D] for a placement (a guard count ~ |W| / d^2 must stay finite)
//   area tolerance ε_A [0, max(1e-6 m², 1e-4 |W|)]  (a larger one could call an uncovered W "complete")
inline constexpr double kMinQueryRange = 1e-6;      // times D
inline constexpr double kMinPlacementRange = 1e-3;  // times D
inline constexpr double kMaxRange = 1e3;            // times D; beyond it use "inf"

double map_diagonal(const Map& map);
// Throws ParameterError(option, ...) unless `value` is finite and in [lo, hi]; `bounds` is how the
// bounds read in terms of D (e.g. "[0, D/2]"), `diagonal` is D.
void check_length(const std::string& option, double value, double lo, double hi, const std::string& bounds,
                  double diagonal);
// The range bound above for `range` (inf passes) on a map of diagonal D.
void check_range(const std::string& option, double range, double diagonal, bool placement);

// The ε_A bound above for a workspace of area `area`.
void check_area_tolerance(const std::string& option, double tolerance, double area);

// Checks options against the bounds above (ParameterError naming --relevance / --robot-radius),
// filters, rebuilds and shrinks. An empty result is an InputError naming the map.
Workspace make_workspace(const Map& map, const FreeSpaceOptions& options = {});

}  // namespace vigil::geometry
