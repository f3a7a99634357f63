// A uniform bucket grid over planar points, for the near-neighbour searches of the solver: the
// candidate lists (neighbours.cpp) and the exact final 1-tree of the bound (one_tree.cpp). About
// two points per cell, so a search that visits the cells in square rings around a point touches
// O(k) points for its k nearest on well-spread inputs, instead of the O(sqrt(k n)) of a sweep.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tsp/distance_matrix.hpp"

namespace vigil::tsp {

class PlanarGrid {
 public:
  explicit PlanarGrid(const std::vector<Point>& points) : points_(points) {
    const int n = static_cast<int>(points.size());
    if (n == 0) return;
    x0_ = x1_ = points[0].x;
    y0_ = y1_ = points[0].y;
    for (const Point& p : points) {
      x0_ = std::min(x0_, p.x), x1_ = std::max(x1_, p.x);
      y0_ = std::min(y0_, p.y), y1_ = std::max(y1_, p.y);
    }
    const double w = x1_ - x0_, h = y1_ - y0_;
    // Cell side for about two points per cell; a degenerate (collinear) box gets n/2 cells along
    // its one extent. The side only steers the speed, never a result.
    double side = 0;
    if (w > 0 && h > 0) side = std::sqrt(2.0 * w * h / n);
    else if (w > 0 || h > 0) side = 2.0 * std::max(w, h) / n;
    if (!(side > 0) || !std::isfinite(side)) side = 1.0;
    cell_ = side;
    nx_ = dimension(w);
    ny_ = dimension(h);
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    cell_of_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      cell_of_[i] = index(column(points[i].x), row(points[i].y));
      ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(static_cast<std::size_t>(n));
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int i = 0; i < n; ++i) items_[fill[cell_of_[i]]++] = i;  // ascending node order per cell
  }

  int columns() const { return nx_; }
  int rows() const { return ny_; }
  int column(double x) const { return clamp_to(static_cast<long long>(std::floor((x - x0_) / cell_)), nx_); }
  int row(double y) const { return clamp_to(static_cast<long long>(std::floor((y - y0_) / cell_)), ny_); }

  // Calls visit(j) for every point in the cells of ring r around cell (cx, cy) (ring 0 is the cell
  // itself, ring r the cells at Chebyshev distance r).
  template <class Visit>
  void visit_ring(int cx, int cy, int r, Visit&& visit) const {
    const int xa = cx - r, xb = cx + r, ya = cy - r, yb = cy + r;
    for (int y = std::max(ya, 0); y <= std::min(yb, ny_ - 1); ++y) {
      const bool edge_row = y == ya || y == yb;
      for (int x = std::max(xa, 0); x <= std::min(xb, nx_ - 1); ++x) {
        if (!edge_row && x != xa && x != xb) {
          x = xb - 1;  // jump over the inner cells of this row
          continue;
        }
        const std::size_t c = index(x, y);
        for (int s = start_[c]; s < start_[c + 1]; ++s) visit(items_[s]);
      }
    }
  }

  // The extent of the block of rings 0..r around (cx, cy), clipped to nothing: coordinates of its
  // sides, and whether each side already reaches past the points' bounding box (then no point
  // lies beyond it).
  struct Block {
    double left, right, bottom, top;
    bool left_done, right_done, bottom_done, top_done;
  };
  Block block(int cx, int cy, int r) const {
    Block b;
    b.left = x0_ + (cx - r) * cell_;
    b.right = x0_ + (cx + r + 1) * cell_;
    b.bottom = y0_ + (cy - r) * cell_;
    b.top = y0_ + (cy + r + 1) * cell_;
    b.left_done = cx - r <= 0;
    b.right_done = cx + r >= nx_ - 1;
    b.bottom_done = cy - r <= 0;
    b.top_done = cy + r >= ny_ - 1;
    return b;
  }
  bool covers_all(int cx, int cy, int r) const {
    return cx - r <= 0 && cx + r >= nx_ - 1 && cy - r <= 0 && cy + r >= ny_ - 1;
  }

 private:
  int dimension(double extent) const {
    const double cells = std::floor(extent / cell_) + 1;
    return static_cast<int>(std::clamp(cells, 1.0, 1.0 + 4.0 * static_cast<double>(points_.size())));
  }
  static int clamp_to(long long v, int n) { return static_cast<int>(std::clamp<long long>(v, 0, n - 1)); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }

  const std::vector<Point>& points_;
  double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, cell_of_, items_;
};

}  // namespace vigil::tsp
