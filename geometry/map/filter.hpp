// The polygon filter of Algorithm 1 (ALGORITHMS.md §2): drops vertices whose detour
// K(v) = |v-1 v| + |v v+1| - |v-1 v+1| is below a threshold r, ring by ring, while keeping the
// map valid (a removal that would make any ring cross or touch another ring is skipped).
#pragma once

#include <limits>

#include "geometry/map/map.hpp"

namespace vigil::geometry {

struct FilterOptions {
  double threshold = 0.05;  // r in metres; the paper uses 5 cm in all experiments
  // Optional cap (ALGORITHMS.md §2, last note): refuse a removal that would move the boundary
  // farther than this from any original vertex it replaces.
  double max_displacement = std::numeric_limits<double>::infinity();
  // The inside variant (issue 10 §1, not in the paper): a removal is allowed only when it cuts
  // free space off (the removed vertex turns left along its ring, which has the free space on
  // its left), so the filtered free space is a subset of the original one; with
  // max_displacement = threshold the boundary also stays within r of the original (Hausdorff).
  bool inside = false;
};

struct FilterReport {
  int vertices_before = 0, vertices_after = 0;
  double area_before = 0, area_after = 0;  // free area
  // Largest distance of a removed vertex from the chord that replaced it, over all rings. This is
  // the Hausdorff distance between each original chain and its chord (the chord's points are
  // never farther from the chain), so it bounds how far the boundary moved.
  double max_displacement = 0;
  int skipped = 0;  // candidate removals refused because they would break validity or the cap
};

// Filters the border and every hole. Ties in K go to the lowest vertex index; a ring never drops
// below 3 vertices. The input must be valid (validate_map); so is the result.
Map filter_map(const Map& map, const FilterOptions& options = {}, FilterReport* report = nullptr);

}  // namespace vigil::geometry
