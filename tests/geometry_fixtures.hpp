// Hand-made workspaces for the geometry tests, and an independent visibility-area oracle
// (brute-force ray casting against every wall) to check the triangular expansion against.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "geometry/free_space/workspace.hpp"
#include "geometry/polygon.hpp"
#include "geometry/visibility/range_model.hpp"

namespace vigil::test {

using geometry::Point;
using geometry::PolygonWithHoles;
using geometry::Ring;

inline Ring rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
inline Ring reversed(Ring r) { return Ring(r.rbegin(), r.rend()); }

inline geometry::Workspace workspace_of(const Ring& border, const std::vector<Ring>& holes = {}) {
  geometry::Map map;
  map.name = "fixture";
  map.border = border;
  for (const Ring& h : holes) map.holes.push_back(reversed(h));
  return geometry::make_workspace(map);
}

// Visibility area by casting `rays` rays from p and summing the triangles between neighbours.
inline double raycast_area(const geometry::Workspace& w, Point p, const geometry::RangeModel& range,
                           int rays = 400000) {
  std::vector<std::pair<Point, Point>> walls;
  for (const auto& polygon : w.polygons) {
    auto add = [&](const Ring& r) {
      for (std::size_t i = 0; i < r.size(); ++i) walls.emplace_back(r[i], r[(i + 1) % r.size()]);
    };
    add(polygon.outer);
    for (const Ring& h : polygon.holes) add(h);
  }
  const Ring gon = range.unlimited() ? Ring{} : range.polygon(p);
  auto hit = [&](double theta) {
    const Point d{std::cos(theta), std::sin(theta)};
    double best = std::numeric_limits<double>::infinity();
    auto test = [&](Point a, Point b) {
      const Point e = b - a;
      const double denom = geometry::cross(d, e);
      if (denom == 0) return;
      const double t = geometry::cross(a - p, e) / denom;
      const double s = geometry::cross(a - p, d) / denom;
      if (t > 1e-12 && s >= 0 && s <= 1) best = std::min(best, t);
    };
    for (const auto& [a, b] : walls) test(a, b);
    for (std::size_t i = 0; i < gon.size(); ++i) test(gon[i], gon[(i + 1) % gon.size()]);
    return best;
  };
  double area = 0;
  const double step = 2 * M_PI / rays;
  double first = hit(0.0), previous = first;
  for (int i = 1; i <= rays; ++i) {
    const double r = i == rays ? first : hit(i * step + 1e-7);
    area += 0.5 * previous * r * std::sin(step);
    previous = r;
  }
  return area;
}

}  // namespace vigil::test
