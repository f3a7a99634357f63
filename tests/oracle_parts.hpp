// The one bridge from vigil's workspace to the independent coverage oracle's rings
// (tests/coverage_oracle.hpp): the tests hand the oracle the W that vigil planned in, vertex for
// vertex; the oracle's own geometry then shares nothing with vigil's.
#pragma once

#include <utility>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "tests/coverage_oracle.hpp"

namespace vigil::oracle {

inline std::vector<Part> parts_of(const geometry::Workspace& w) {
  std::vector<Part> parts;
  for (const auto& poly : w.polygons) {
    Part part;
    for (const auto& v : poly.outer) part.outer.push_back({v.x, v.y});
    for (const auto& hole : poly.holes) {
      part.holes.emplace_back();
      for (const auto& v : hole) part.holes.back().push_back({v.x, v.y});
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace vigil::oracle
