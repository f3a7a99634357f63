#include "distance/tour_check.hpp"

#include <algorithm>

#include "distance/segment_walk.hpp"
#include "geometry/region/region.hpp"

namespace vigil::distance {

nlohmann::json TourCheck::to_json() const {
  return {{"legs", legs},
          {"legs_outside", legs_outside},
          {"length_outside", length_outside},
          {"longest_outside", longest_outside},
          {"valid", valid()}};
}

TourCheck check_tour_in(const geometry::Workspace& w, const geometry::TriangleMesh& mesh,
                        const std::vector<geometry::Point>& path, const std::vector<geometry::Point>& guards,
                        const std::vector<int>& order) {
  TourCheck check;
  if (order.size() < 2 || path.size() < 2) return check;
  const SegmentWalker walker(mesh);
  // Cut the path into legs at the guards in tour order: leg k runs from guards[order[k]] to
  // guards[order[k + 1]] (the last one back to guards[order[0]]). Paths repeat guard positions
  // exactly, so the cut is an exact comparison.
  // Guards at the same position (CPP places some: 119 of 59,813 on 2p04 at d = 1 m) make legs of
  // length 0 that the path does not repeat a point for; they are counted and skipped, else the
  // cut would wait for a point that never comes and the rest of the path would be one leg.
  std::vector<std::vector<geometry::Point>> legs;
  std::size_t empty_legs = 0;
  std::size_t next = 1;  // leg next - 1 ends at guards[order[next % n]]
  auto skip_empty_legs = [&](geometry::Point at) {
    while (next <= order.size() && guards[order[next % order.size()]] == at) ++empty_legs, ++next;
  };
  std::vector<geometry::Point> leg{path.front()};
  skip_empty_legs(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    leg.push_back(path[i]);
    const geometry::Point target = guards[order[next % order.size()]];
    if (next <= order.size() && path[i] == target && leg.size() >= 2) {
      legs.push_back(std::move(leg));
      leg = {path[i]};
      ++next;
      skip_empty_legs(path[i]);
    }
  }
  check.legs = legs.size() + empty_legs;
  // What follows the last guard's cut is checked too: a path that misses a guard ends here as one
  // more leg; after the last leg only the repeated closing point can follow.
  if (leg.size() >= 2) {
    if (next <= order.size()) ++check.legs;
    legs.push_back(std::move(leg));
  }
  for (const auto& l : legs) {
    bool inside = true;
    for (std::size_t i = 0; i + 1 < l.size() && inside; ++i) inside = walker.contains(l[i], l[i + 1]);
    if (inside) continue;
    ++check.legs_outside;
    const double outside = geometry::PolylineSet::from_polylines({l}).subtract(w.region).length();
    check.length_outside += outside;
    check.longest_outside = std::max(check.longest_outside, outside);
  }
  return check;
}

}  // namespace vigil::distance
