// The union of grid rings in Clipper's strictly-simple form, two ways, for the test that they agree:
// as Region::components computes it (the quadratic strictly-simple pass skipped when no ring of the
// union repeats a vertex, issue 9 item 8) and as Clipper's own StrictlySimple mode gives it.
#pragma once

#include <vector>

#include "geometry/region/region.hpp"

namespace vigil::geometry::detail {

std::vector<Region::GridRing> strictly_simple_union(const std::vector<Region::GridRing>& rings);
std::vector<Region::GridRing> clipper_strictly_simple_union(const std::vector<Region::GridRing>& rings);

}  // namespace vigil::geometry::detail
