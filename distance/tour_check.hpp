// Does an inspection tour stay in a workspace? Used to check a tour computed in the filtered W
// against the raw W of the map as given (issue 10 §1): which legs leave it, and by how much.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/triangulation/triangle_mesh.hpp"

namespace vigil::distance {

struct TourCheck {
  std::size_t legs = 0;           // guard-to-guard paths of the closed tour
  std::size_t legs_outside = 0;   // legs with a segment not contained in the closed W
  double length_outside = 0;      // metres of the path outside W, summed over all legs
  double longest_outside = 0;     // metres, the worst single leg
  bool valid() const { return legs_outside == 0; }
  nlohmann::json to_json() const;
};

// `path` is a closed tour polyline through `guards` in `order` (InspectionTour::path: first point
// == last point == guards[order[0]]), `w` and `mesh` the workspace to check against. Whether a
// segment lies in W is decided exactly (SegmentWalker); the length outside is measured by
// clipping the leg against W's region on the 1 nm grid (PolylineSet), so it is exact to ~1 nm.
TourCheck check_tour_in(const geometry::Workspace& w, const geometry::TriangleMesh& mesh,
                        const std::vector<geometry::Point>& path, const std::vector<geometry::Point>& guards,
                        const std::vector<int>& order);

}  // namespace vigil::distance
