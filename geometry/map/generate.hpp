// Seeded synthetic maps for experiments and tests: office floors, open halls with obstacles and
// grid mazes, in metres at the scale of the paper's maps (20-40 m). The same kind and seed give
// the same map on every platform (vigil::Rng only), and every map passes validate_map.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/map/map.hpp"

namespace vigil::geometry {

// "hall": a rectangular hall with random non-overlapping convex obstacles (no holes touch).
// "maze": a grid maze whose walls are notches of the border plus a few free-standing wall
//         pieces as holes (extra passages open loops around them).
// "office": rooms along two long walls (dividers and front walls with doors are notches of the
//         border), a service core in the middle as a hole, and square pillars in the corridors.
Map generate_map(const std::string& kind, std::uint64_t seed);

std::vector<std::string> generator_kinds();  // sorted

}  // namespace vigil::geometry
