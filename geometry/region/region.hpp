// Region: a set of polygons with holes, used for uncovered space and coverage (the "U" of
// ALGORITHMS.md §5-6). Vertices live on the integer grid of kernel.hpp, where Clipper's Boolean
// operations use exact integer predicates; only new intersection points are rounded to the grid.
// Large regions are split into tiles on first subtraction, so that a small subtraction touches
// only the tiles it overlaps (the RDS/BP loops on maps with hundreds of holes); tile cuts are
// invisible through this interface. Value type; all operations are deterministic.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/random.hpp"
#include "geometry/polygon.hpp"

namespace ClipperLib {
struct IntPoint;
}

namespace vigil::geometry {

class Region {
 public:
  struct GridPoint {
    std::int64_t x = 0, y = 0;
    friend bool operator==(const GridPoint&, const GridPoint&) = default;
  };
  using GridRing = std::vector<GridPoint>;

  Region() = default;  // empty
  static Region from_ring(const Ring& ring);  // either orientation
  static Region from_polygon(const PolygonWithHoles& polygon);
  static Region from_polygons(const std::vector<PolygonWithHoles>& polygons);
  // A union of rings: every ring counts as filled, whatever its orientation (nonzero rule). Above
  // 512 rings it is computed by divide and conquer over spatial patches of rings, each merge a
  // Clipper union that rounds its own new intersection points to the grid (README "Numbers").
  static Region union_of(const std::vector<Ring>& rings);
  // The union of polygons whose interiors are pairwise disjoint (components of one region), kept
  // as one piece per polygon with its own bounding box, so that subtracting it from a tiled region
  // clips each tile only by the polygons near it. Overlapping input is a precondition violation.
  static Region disjoint_union(const std::vector<PolygonWithHoles>& polygons);

  Region& subtract(const Region& other);  // this = this \ other
  // The same set as subtract(other), for a small region and a large `other` (greedy's private
  // parts: a part of a few square metres minus views of hundreds of vertices, issue 12 §2):
  // each ring of `other` is first reduced to its edges near the tile (runs of edges away from it
  // become chords that wind around it the same number of times), so Clipper gets a few dozen
  // vertices instead of hundreds. The edges near the tile are the same, so the result is the same
  // up to the rounding of new intersection points (Clipper may split a long edge where it crosses
  // a chord away from the tile; areas agree to ~1e-11 m^2). A tile that no ring reaches is kept as
  // it is, not passed through Clipper again.
  Region& subtract_near(const Region& other);
  // The same set as intersect(other), `other`'s rings reduced to each tile's neighbourhood in the
  // same way (greedy's first gains: a view of a few dozen vertices against all of U).
  Region& intersect_near(const Region& other);
  // this = this \ (o_1 ∪ ... ∪ o_k), one Clipper operation per tile with the pieces of every o_i
  // near it (the nonzero rule unites them), instead of k operations each converting the tile
  // again: greedy's private parts subtract tens of other views (issue 12 §2). The same set as k
  // subtractions in a row, up to the rounding of new intersection points.
  Region& subtract_all(const std::vector<const Region*>& others);
  Region& intersect(const Region& other);
  Region& unite(const Region& other);
  friend Region operator-(Region a, const Region& b) { return a.subtract(b); }
  friend Region operator&(Region a, const Region& b) { return a.intersect(b); }
  friend Region operator|(Region a, const Region& b) { return a.unite(b); }

  // True only when the interiors of this region and `other` are proven disjoint, exactly on the
  // grid: no edge of one touches an edge of the other (any contact answers false) and no ring of
  // one lies inside the other. Then `subtract(other)` could not remove anything, so a caller may
  // skip it; greedy's private parts at d = inf ran ~70 % of their subtractions on views that do
  // not meet the part (issue 12 §2). Cost: the edges of both near their pieces' common boxes.
  bool interiors_disjoint(const Region& other) const;

  // True only when no connected component of the region can have an area above `max_area`:
  // rings are grouped by meeting bounding boxes (all rings of a component, holes and the parts of
  // several tiles included, fall in one group, as a hole lies in its outer ring's box and tile
  // parts meet along their cut), and a group's area bounds that of every component in it. Exact
  // on the grid; false means "not proven". The verifier's U after a complete plan is thousands
  // of slivers, whose components it then need not compute (issue 11 §1). Cost: sorting the
  // rings' boxes.
  bool components_at_most(double max_area) const;

  bool empty() const { return pieces_.empty(); }
  double area() const;  // exact area of the grid polygons, in m^2
  // The area of the region inside the convex polygon `convex` (counter-clockwise), in m^2, in
  // floating point: each ring of the tiles whose boxes meet the polygon's box is clipped to it
  // (Sutherland-Hodgman), a tile inside the polygon counts exactly. An upper bound, up to
  // rounding, of |this ∩ X| for any X inside `convex`, never an exact answer (RDS's candidate
  // bound, issue 11 §1). With `border`, also the total length (m) of the rings it looked at,
  // which bounds the boundary of any such intersection inside the polygon together with X's.
  double area_in_convex(const Ring& convex, double* border = nullptr) const;
  BBox bbox() const;
  std::size_t vertex_count() const;

  // Connected components, each with its outer ring (CCW) and holes (CW), in metres. Components
  // that touch at a single vertex are reported separately, as Clipper's strictly simple output does.
  std::vector<PolygonWithHoles> components() const;
  std::vector<Region> component_regions() const;
  // The same components without merging the tiles (BP's uncovered components at d = 1 m, issue 11
  // §1): each keeps the tiles of this region that it occupies (a tile shared by several is split
  // by its parts, an outer ring with its holes), so the next subtraction clips only the tiles near
  // it. Two parts of different tiles belong together where an edge of one and an edge of the other
  // run along the same axis-parallel line in opposite directions and overlap over a positive
  // length (tiles meet only along cuts); parts that touch at a point stay apart, as in components().
  // Ordered by their first tile and part; the region is left empty. Cost: the region's parts and
  // the axis-parallel edges of its tiles (each tile's edges listed once, when the tile is made).
  std::vector<Region> components_keeping_tiles() &&;

  // Drops components whose area is at most `min_area` (ALGORITHMS.md §1 sliver tolerance).
  Region& drop_slivers(double min_area);

  // Sliver drop for a region cut down one small piece at a time (RDS's U, issue 11 §1). From
  // track_changes() on, every tile an operation replaces leaves its old bounding box behind;
  // drop_small_parts_near_changes() then looks only at the tiles whose box meets one of those
  // (all tiles on the first call) and forgets them. In each such tile, an outer ring with its
  // holes (a part) of area at most `max_area` is dropped, with the small parts of other tiles it
  // may join across a tile cut, when no larger part meets that group and the group's area is at
  // most `max_area`: so only components no larger than `max_area` are ever dropped, and one that
  // meets a larger part's box stays (for a later drop, or for components()). Parts are erased
  // ring by ring, exactly. Returns the number of parts dropped; with `dropped`, also the parts
  // themselves (on this region's tiles), for a caller that logs what left U (greedy). Cost: the
  // tiles near the changes.
  void track_changes();
  std::size_t drop_small_parts_near_changes(double max_area, Region* dropped = nullptr);

  // Minkowski difference with a disk of `radius` (robot-radius shrink, ALGORITHMS.md §1); the disk
  // is approximated by arcs whose chords deviate at most `arc_tolerance` metres from the circle.
  Region eroded(double radius, double arc_tolerance = 1e-4) const;

  // +1 interior, 0 on the boundary, -1 outside (exact on the grid point nearest to p).
  int locate(Point p) const;

  // Total length of all boundary rings (m), and a point drawn uniformly by arc length on them.
  double border_length() const;
  // The border edges of one tile (the edges not along a tile cut), in ring order, with their
  // lengths; built once per tile and shared while the tile and the cuts stay as they are, so a
  // caller may key its own per-tile data on the pointer (BP's frontier, issue 11 §1).
  struct BorderEdge {
    Point a, b;
  };
  struct BorderEdges {
    std::vector<BorderEdge> edges;
    std::vector<double> lengths;
  };
  std::vector<std::shared_ptr<const BorderEdges>> border_by_tile() const;
  // max |p v| over the vertices v of the region (tile cuts add only points on its edges, which
  // are never farther than an edge's ends; up to the grid rounding of those points).
  double farthest_vertex_distance(Point p) const;
  Point random_border_point(Rng& rng) const;
  // Points drawn uniformly by area (the region is triangulated once per call).
  std::vector<Point> random_interior_points(Rng& rng, std::size_t count) const;

  // Boundary rings in metres: outers CCW, holes CW (tile cuts merged away).
  std::vector<Ring> rings() const;

  // Number of tiles the region is currently split into (1 when untiled); for tests and benchmarks.
  std::size_t tile_count() const { return pieces_.size(); }
  // Regions with more vertices than this are tiled before a subtraction or intersection.
  static constexpr std::size_t kTilingThreshold = 1500;

  static GridPoint to_grid(Point p);
  static Point from_grid(GridPoint g);

 private:
  friend class PolylineSet;
  struct GridBox {
    std::int64_t xmin = INT64_MAX, ymin = INT64_MAX, xmax = INT64_MIN, ymax = INT64_MIN;
    bool overlaps(const GridBox& o) const { return !(o.xmin > xmax || o.xmax < xmin || o.ymin > ymax || o.ymax < ymin); }
  };
  struct Part;      // an outer ring of a piece with its holes, see parts_of
  struct AxisEdge;  // an axis-parallel edge of a piece, see axis_edges_of
  // The region inside one tile (or all of it when untiled). Rings are oriented: outer rings have
  // positive area, holes negative. `border` is built by the first random_border_point that needs
  // it and kept while the piece and the cuts are unchanged (a new piece starts without one, and
  // new cuts drop them all), so that a draw no longer converts and measures every edge of U.
  struct Piece {
    std::vector<GridRing> rings;
    GridBox box;
    mutable std::shared_ptr<const BorderEdges> border;
    __int128 twice_area = 0;  // of all rings, exact: area() sums tiles instead of every vertex
    mutable std::shared_ptr<const std::vector<Part>> parts;  // built by parts_of
    mutable std::shared_ptr<const std::vector<AxisEdge>> axis_edges;  // built by axis_edges_of
  };
  // An outer ring of a piece with the holes in it (indices into the piece's rings).
  struct Part {
    std::vector<std::size_t> rings;
    __int128 twice_area = 0;
    GridBox box;
  };
  static const std::vector<Part>& parts_of(const Piece& piece);
  static const std::vector<AxisEdge>& axis_edges_of(const Piece& piece);
  const BorderEdges& border_of(const Piece& piece) const;
  static Piece make_piece(std::vector<GridRing> rings);
  void set_untiled(std::vector<GridRing> rings);
  void note_changed(const GridBox& box) {
    if (track_changes_) changed_.push_back(box);
  }
  std::vector<GridRing> merged_rings() const;  // all pieces, tile cuts merged away
  void tile();
  bool on_cut(const GridPoint& a, const GridPoint& b) const;  // edge ab lies along a tile cut
  template <class Op>
  Region& apply_piecewise(const std::vector<const Region*>& others, Op op, bool keep_disjoint, bool window = false);

  std::vector<Piece> pieces_;
  // Coordinates of the tile cuts, chosen so that no vertex of the region lay on one when it was tiled: an edge
  // along a cut is then always an artefact of tiling, never part of the true boundary.
  std::vector<std::int64_t> cuts_x_, cuts_y_;
  // With track_changes(): the boxes of the pieces replaced since the last drop_small_parts_near_changes.
  bool track_changes_ = false;
  std::vector<GridBox> changed_;
};

// Open polylines on the same grid: BP's boundary δB (ALGORITHMS.md §6.1), from which the parts seen
// by each new guard are cut away.
class PolylineSet {
 public:
  PolylineSet() = default;
  // Every ring becomes one closed polyline (first vertex repeated at the end).
  static PolylineSet from_rings(const std::vector<Ring>& rings);
  // Open polylines as given (a tour's path, to measure what of it leaves W).
  static PolylineSet from_polylines(const std::vector<std::vector<Point>>& polylines);

  // Removes the parts inside or on the boundary of `region`.
  PolylineSet& subtract(const Region& region);
  // Drops polylines shorter than `min_length` (the length tolerance ε_L).
  PolylineSet& drop_shorter_than(double min_length);

  bool empty() const { return lines_.empty(); }
  double length() const;
  Point random_point(Rng& rng) const;  // uniform by arc length
  std::vector<std::vector<Point>> polylines() const;

 private:
  void add_line(Region::GridRing line);
  std::vector<Region::GridRing> lines_;
  // lengths_[i][k]: the length of edge k of line i in metres, measured once when the line is
  // added, so that length(), drop_shorter_than and random_point sum instead of measuring again
  // (BP's Part I called the three per guard over all of δB). The sums run in the same order.
  std::vector<std::vector<double>> lengths_;
};

}  // namespace vigil::geometry
