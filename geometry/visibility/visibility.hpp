// visible(W, d, p) of ALGORITHMS.md §4: the part of the workspace W that a guard at p sees within
// the range model. Built once per workspace (a constrained triangulation), then answers many
// queries by triangular expansion; the range cut is one angular pass, not a Boolean operation,
// because the visibility polygon is star-shaped from p and the k-gon is convex around p.
#pragma once

#include <optional>
#include <vector>

#include "geometry/polygon.hpp"
#include "geometry/triangulation/triangle_mesh.hpp"
#include "geometry/visibility/range_model.hpp"

namespace vigil::geometry {

class VisibilityIndex {
 public:
  // `workspace`: the polygons with holes of W. W is closed: lines of sight may touch vertices and
  // run along walls (ALGORITHMS.md §1, boundary semantics).
  explicit VisibilityIndex(const std::vector<PolygonWithHoles>& workspace);

  // True when p lies in W (interior or boundary).
  bool contains(Point p) const;

  // A point sampled on a wall (a + t (b - a) in double) can land a few ulps outside W, which the
  // exact location test then rejects. This returns p itself when it lies in W, otherwise the
  // nearest point (in a spiral of up to `max_ulps` ulps per axis) that does, or nullopt. With
  // `axis_step` > 0 the points `axis_step` metres away along the axes (+x, -x, +y, -y, in that
  // order) are tried after the ulps: a point on the border of a Region lies on the 1 nm grid, up
  // to 0.71 nm outside W's walls, which is far beyond a few ulps (RDS's border points, 10 nm).
  std::optional<Point> nudge_into(Point p, int max_ulps = 16, double axis_step = 0) const;

  // W is snapped to the 1 nm grid when it is built, which can move a map vertex (or a point on a
  // wall) just outside it. Points within `tolerance` of W belong to W: this returns p when it
  // lies in W, else the nearest wall vertex within `tolerance`, else the nearest point of a wall
  // within `tolerance` (nudged into W), else nullopt. The default is one grid unit, 1 nm.
  std::optional<Point> snap_into(Point p, double tolerance = 1.0 / kGridUnitsPerMetre) const;

  // The range-limited visibility polygon of p, counter-clockwise. When p lies on the boundary of
  // W the polygon has p as a vertex. Throws OutsideWorkspace (geometry/errors.hpp) when p is outside W.
  // Exact combinatorics: every decision is an exact orientation test on input points; only the
  // returned vertices that are not map vertices are rounded to double.
  Ring visible(Point p, const RangeModel& range) const;

  const TriangleMesh& mesh() const { return mesh_; }

 private:
  TriangleMesh mesh_;
};

// The intersection of a polygon that is star-shaped from `p` (CCW, possibly with p itself as a
// vertex and with radial edges) with the range model around p, in one angular pass.
Ring clip_star_to_range(Point p, const std::vector<Point>& star, const RangeModel& range);

}  // namespace vigil::geometry
