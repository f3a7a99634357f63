#include "geometry/map/generate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "common/input_error.hpp"
#include "common/random.hpp"

namespace vigil::geometry {
namespace {

// Coordinates on a 5 cm grid keep the files short and make walls exactly axis-parallel.
double snap(double v) { return std::round(v * 20.0) / 20.0; }

Ring rectangle_cw(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}}; }

// ---------------------------------------------------------------------------------------------
// office

// The room row along the bottom wall y = 0, traversed left to right (free space above, so the
// profile is part of a counter-clockwise border). Each divider is a notch of width t and depth D
// carrying "feet": the front walls of the rooms on either side, ending at the doors.
std::vector<Point> room_row(Rng& rng, double W, double D, double t) {
  const int rooms = std::max(3, static_cast<int>(W / rng.uniform(4.0, 6.0)));
  std::vector<double> x(rooms + 1);  // x[k]: left face of divider k (k = 1..rooms-1)
  x[0] = 0.0, x[rooms] = W;
  for (int k = 1; k < rooms; ++k) x[k] = snap(W * k / rooms + rng.uniform(-0.4, 0.4));
  std::vector<double> left_foot(rooms + 1, 0.0), right_foot(rooms + 1, 0.0);
  for (int j = 0; j < rooms; ++j) {
    const double lo = j == 0 ? 0.0 : x[j] + t, hi = x[j + 1];
    const double door = snap(rng.uniform(0.9, 1.2));
    const double wall = hi - lo - door;
    double from_left = snap(rng.uniform(0.0, wall));
    if (from_left < 0.3) from_left = 0.0;
    if (wall - from_left < 0.3) from_left = wall;
    if (j == 0) from_left = 0.0;             // no foot on the border's side wall
    if (j == rooms - 1) from_left = wall;
    right_foot[j] = from_left;               // hangs from divider j
    left_foot[j + 1] = snap(wall - from_left);  // hangs from divider j + 1
  }
  const double y_in = D - t;
  std::vector<Point> pts{{0.0, 0.0}};
  for (int k = 1; k < rooms; ++k) {
    const double a = left_foot[k], b = right_foot[k], xl = x[k], xr = x[k] + t;
    pts.push_back({xl, 0.0});
    if (a > 0) {
      pts.push_back({xl, y_in});
      pts.push_back({xl - a, y_in});
      pts.push_back({xl - a, D});
    } else {
      pts.push_back({xl, D});
    }
    if (b > 0) {
      pts.push_back({xr + b, D});
      pts.push_back({xr + b, y_in});
      pts.push_back({xr, y_in});
    } else {
      pts.push_back({xr, D});
    }
    pts.push_back({xr, 0.0});
  }
  pts.push_back({W, 0.0});
  return pts;
}

Map office(Rng& rng) {
  const double W = snap(rng.uniform(24.0, 36.0));
  const double D = snap(rng.uniform(4.0, 6.0));         // room depth
  const double C = snap(rng.uniform(2.5, 3.5));         // corridor width
  const double core_h = snap(rng.uniform(4.0, 8.0));    // service core in the middle
  const double t = 0.2;                                 // wall thickness
  const double H = 2 * D + 2 * C + core_h;
  Map map;
  for (Point p : room_row(rng, W, D, t)) map.border.push_back(p);
  for (Point p : room_row(rng, W, D, t)) map.border.push_back({W - p.x, H - p.y});  // 180° turn
  map.holes.push_back(rectangle_cw(C, D + C, W - C, H - D - C));
  // Pillars on the centre lines of the two long corridors, at least 1 m apart.
  for (double yc : {D + C / 2, H - D - C / 2}) {
    std::vector<double> placed;
    const int want = static_cast<int>(rng.below(4));
    for (int attempt = 0; attempt < 50 && static_cast<int>(placed.size()) < want; ++attempt) {
      const double xc = snap(rng.uniform(1.5, W - 1.5));
      if (std::any_of(placed.begin(), placed.end(), [&](double o) { return std::abs(o - xc) < 1.5; })) continue;
      placed.push_back(xc);
    }
    std::sort(placed.begin(), placed.end());
    for (double xc : placed) map.holes.push_back(rectangle_cw(xc - 0.2, yc - 0.2, xc + 0.2, yc + 0.2));
  }
  return map;
}

// ---------------------------------------------------------------------------------------------
// hall

Map hall(Rng& rng) {
  const double W = snap(rng.uniform(20.0, 40.0)), H = snap(rng.uniform(20.0, 40.0));
  Map map;
  map.border = {{0, 0}, {W, 0}, {W, H}, {0, H}};
  struct Disc {
    Point c;
    double r;
  };
  std::vector<Disc> discs;
  const int want = 6 + static_cast<int>(rng.below(9));
  // Each obstacle is inscribed in its disc, and discs keep 1 m apart and 1 m from the walls,
  // so obstacles can never meet; rejection sampling with a fixed budget keeps it deterministic.
  for (int attempt = 0; attempt < 400 && static_cast<int>(discs.size()) < want; ++attempt) {
    const double r = rng.uniform(0.5, 2.5);
    const Point c{rng.uniform(1.0 + r, W - 1.0 - r), rng.uniform(1.0 + r, H - 1.0 - r)};
    if (std::any_of(discs.begin(), discs.end(), [&](const Disc& d) { return distance(d.c, c) < d.r + r + 1.0; }))
      continue;
    discs.push_back({c, r});
    Ring hole;
    const double phase = rng.uniform(0.0, 2 * M_PI);
    if (rng.below(2) == 0) {
      // Rectangle of random aspect, rotated: its corners lie on the circle.
      const double half = rng.uniform(0.25, 1.25);  // angle of the first corner from the long axis
      for (double a : {half, M_PI - half, M_PI + half, 2 * M_PI - half})
        hole.push_back({c.x + r * std::cos(phase + a), c.y + r * std::sin(phase + a)});
    } else {
      // Convex k-gon: points on a circle in angular order, gaps jittered by at most 30 %.
      const int k = 5 + static_cast<int>(rng.below(4));
      for (int i = 0; i < k; ++i) {
        const double a = phase + 2 * M_PI * (i + rng.uniform(-0.3, 0.3)) / k;
        hole.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
      }
    }
    std::reverse(hole.begin(), hole.end());  // built counter-clockwise, holes are clockwise
    map.holes.push_back(std::move(hole));
  }
  return map;
}

// ---------------------------------------------------------------------------------------------
// maze

// A perfect maze (randomised depth-first search) with a few extra openings, rasterised into
// alternating wall and cell columns/rows and traced into rings. In this raster every 2x2 block
// holds one wall post and one cell diagonally opposite, so free pixels never meet only at a
// corner and each lattice vertex has at most one outgoing boundary edge.
Map maze(Rng& rng) {
  const int nx = 6 + static_cast<int>(rng.below(4)), ny = 6 + static_cast<int>(rng.below(4));
  const double s = snap(rng.uniform(3.0, 4.0)), t = 0.3;
  const int cols = 2 * nx + 1, rows = 2 * ny + 1;
  std::vector<char> free_px(cols * rows, 0);
  const auto px = [&](int c, int r) -> char& { return free_px[r * cols + c]; };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) px(2 * i + 1, 2 * j + 1) = 1;

  std::vector<char> seen(nx * ny, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const int cell = stack.back(), ci = cell % nx, cj = cell / nx;
    int options[4], n = 0;
    for (int d = 0; d < 4; ++d) {
      const int i = ci + dx[d], j = cj + dy[d];
      if (i >= 0 && i < nx && j >= 0 && j < ny && !seen[j * nx + i]) options[n++] = d;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int d = options[rng.below(n)];
    const int i = ci + dx[d], j = cj + dy[d];
    px(2 * ci + 1 + dx[d], 2 * cj + 1 + dy[d]) = 1;
    seen[j * nx + i] = 1;
    stack.push_back(j * nx + i);
  }
  // Extra openings make loops; the wall pieces they cut off become holes.
  for (int c = 1; c < cols - 1; ++c)
    for (int r = 1; r < rows - 1; ++r)
      if ((c + r) % 2 == 1 && !px(c, r) && rng.uniform01() < 0.12) px(c, r) = 1;

  std::vector<double> X(cols + 1), Y(rows + 1);
  for (int c = 0; c <= cols; ++c) X[c] = snap(c / 2 * s + (c % 2 ? t : 0.0));
  for (int r = 0; r <= rows; ++r) Y[r] = snap(r / 2 * s + (r % 2 ? t : 0.0));

  // Boundary edges with the free space on their left, keyed by start lattice vertex.
  const auto is_free = [&](int c, int r) { return c >= 0 && c < cols && r >= 0 && r < rows && px(c, r); };
  const auto key = [&](int c, int r) { return r * (cols + 1) + c; };
  std::map<int, int> next;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (!is_free(c, r)) continue;
      if (!is_free(c, r - 1)) next[key(c, r)] = key(c + 1, r);
      if (!is_free(c + 1, r)) next[key(c + 1, r)] = key(c + 1, r + 1);
      if (!is_free(c, r + 1)) next[key(c + 1, r + 1)] = key(c, r + 1);
      if (!is_free(c - 1, r)) next[key(c, r + 1)] = key(c, r);
    }
  std::vector<Ring> rings;
  while (!next.empty()) {
    Ring ring;
    const int start = next.begin()->first;
    int v = start;
    do {
      ring.push_back({X[v % (cols + 1)], Y[v / (cols + 1)]});
      const auto it = next.find(v);
      v = it->second;
      next.erase(it);
    } while (v != start);
    Ring kept;  // drop the collinear lattice vertices along straight walls
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i], c = ring[(i + 1) % ring.size()];
      if (orientation(a, b, c) != 0) kept.push_back(b);
    }
    rings.push_back(std::move(kept));
  }
  // The free space is connected, so exactly one ring is counter-clockwise: the border.
  Map map;
  for (Ring& ring : rings) (signed_area(ring) > 0 ? map.border : map.holes.emplace_back()) = std::move(ring);
  return map;
}

using Generator = Map (*)(Rng&);
const std::map<std::string, Generator>& generators() {
  static const std::map<std::string, Generator> table{{"hall", hall}, {"maze", maze}, {"office", office}};
  return table;
}

}  // namespace

std::vector<std::string> generator_kinds() {
  std::vector<std::string> kinds;
  for (const auto& [name, fn] : generators()) kinds.push_back(name);
  return kinds;
}

Map generate_map(const std::string& kind, std::uint64_t seed) {
  const auto it = generators().find(kind);
  if (it == generators().end()) {
    std::string list;
    for (const std::string& k : generator_kinds()) list += (list.empty() ? "" : ", ") + k;
    throw InputError("map generator", 0, "unknown map kind '" + kind + "' (kinds: " + list + ")");
  }
  Rng rng(seed);
  Map map = it->second(rng);
  map.name = kind + "-" + std::to_string(seed);
  // A generator bug must not reach the planners as a bad map.
  validate_map(map, map.name);
  return map;
}

}  // namespace vigil::geometry
