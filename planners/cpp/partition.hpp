// CPP's primal convex partition (ALGORITHMS.md §3): the convex pieces of W that get one guard each
// before any range split. Four choices: the constrained triangulation's triangles, those merged
// Hertel-Mehlhorn style, the vertical trapezoidal decomposition the paper names, or it merged.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/polygon.hpp"

namespace vigil::planners {

enum class Partition { triangles, hertel_mehlhorn, trapezoids, trapezoids_merged };

// "triangles" | "hertel_mehlhorn" | "trapezoids" | "trapezoids_merged"; nullopt for any other name.
std::optional<Partition> partition_from_name(const std::string& name);
const char* partition_name(Partition partition);

// Convex pieces over one point table: each piece is a counter-clockwise ring of indices into
// `points`. Two pieces that share an edge list it with the same two indices in opposite order.
// Pieces may hold collinear vertices and, in the limit of the symbolic shear, zero-area pieces.
struct PieceSet {
  std::vector<geometry::Point> points;
  std::vector<std::vector<int>> pieces;
};

// Vertical trapezoidal decomposition of W (every ring of every part, holes included): from every
// vertex of W a vertical extension goes up and one goes down to the nearest edge of W, where that
// side of the vertex is interior. A deterministic plane sweep, see partition.cpp.
PieceSet trapezoidal_decomposition(const std::vector<geometry::PolygonWithHoles>& workspace);

// Hertel-Mehlhorn style merging over any set of convex pieces with shared edges: every shared
// edge, longest first, is removed when the union of its two pieces stays convex.
std::vector<std::vector<int>> merge_while_convex(const std::vector<geometry::Point>& points,
                                                 std::vector<std::vector<int>> pieces);

struct ConvexPartition {
  std::vector<geometry::Ring> pieces;  // counter-clockwise
  std::size_t degenerate_dropped = 0;  // zero-area pieces of the trapezoidal decomposition
};
ConvexPartition convex_partition(const std::vector<geometry::PolygonWithHoles>& workspace, Partition partition);

// The convex pieces of W (CCW rings) before any range split: triangles of the constrained
// triangulation, merged across every diagonal whose removal keeps the union convex when `merge`.
std::vector<geometry::Ring> primal_convex_partition(const std::vector<geometry::PolygonWithHoles>& workspace,
                                                    bool merge = true);

}  // namespace vigil::planners
