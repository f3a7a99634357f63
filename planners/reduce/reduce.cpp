#include "planners/reduce/reduce.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "geometry/region/region.hpp"

namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Region;
using Clock = std::chrono::steady_clock;

const geometry::RangeModel kUnlimited{};  // range = inf

struct Pair {
  std::size_t a, b;
  double distance;
};

}  // namespace

bool segment_in_workspace(const geometry::VisibilityIndex& index, Point p, Point q) {
  if (!index.contains(p) || !index.contains(q)) return false;
  // vis(p) is exactly the set of points whose segment to p lies in W (closed, §1 boundary semantics).
  return geometry::locate_in_ring(index.visible(p, kUnlimited), q) >= 0;
}

ReduceResult reduce_guards(const geometry::Workspace& workspace, const geometry::VisibilityIndex& index,
                           const geometry::RangeModel& range, std::vector<Point> guards, const ReduceOptions& options) {
  const auto start_all = Clock::now();
  const double tol = options.area_tolerance;
  ReduceResult result;
  result.stats = {{"guards_before", guards.size()}, {"passes", nlohmann::json::array()}};
  std::uint64_t visibility_queries = 0, boolean_ops = 0;

  auto visible_region = [&](Point p) {
    ++visibility_queries;
    return Region::from_ring(index.visible(p, range));
  };

  for (int pass = 0; pass < options.passes; ++pass) {
    const std::size_t n = guards.size();
    // Step 2: candidate pairs, mutually visible in W and |g g'| <= d.
    std::vector<geometry::Ring> sight(n);
    std::vector<bool> have_sight(n, false);
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double dist = geometry::distance(guards[i], guards[j]);
        if (!(dist <= range.range)) continue;
        if (guards[i] != guards[j]) {
          if (!have_sight[i]) {
            ++visibility_queries;
            sight[i] = index.visible(guards[i], kUnlimited);
            have_sight[i] = true;
          }
          if (geometry::locate_in_ring(sight[i], guards[j]) < 0) continue;
        }
        pairs.push_back({i, j, dist});
      }
    // Step 3: greedy matching, shortest first (ties: lower indices first, for determinism).
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.distance < y.distance; });
    std::vector<bool> paired(n, false);
    std::vector<Pair> matching;
    for (const Pair& p : pairs)
      if (!paired[p.a] && !paired[p.b]) {
        paired[p.a] = paired[p.b] = true;
        matching.push_back(p);
      }

    // Step 4: U = W minus what the unpaired guards see.
    std::vector<Point> kept;
    std::vector<geometry::Ring> unpaired_views;
    for (std::size_t i = 0; i < n; ++i)
      if (!paired[i]) {
        kept.push_back(guards[i]);
        ++visibility_queries;
        unpaired_views.push_back(index.visible(guards[i], range));
      }
    Region uncovered = workspace.region;
    uncovered.subtract(Region::union_of(unpaired_views));
    boolean_ops += 2;

    // Steps 5-7: the pairs in order of distance, cases (a)-(d) in that order (§6.8).
    std::uint64_t case_a = 0, case_b = 0, case_c = 0, case_d = 0, case_0 = 0, midpoint_outside = 0;
    std::vector<Point> dropped;  // guards of the input set that this pass removed
    for (const Pair& pair : matching) {
      const Point gs = guards[pair.a], gt = guards[pair.b];
      const Region vs = visible_region(gs), vt = visible_region(gt);
      const Region ps = vs & uncovered, pt = vt & uncovered;
      const Region both = ps | pt;
      boolean_ops += 3;
      if (options.rule0 && both.area() <= tol) {  // rule (0), not in the paper
        ++case_0;
        dropped.push_back(gs);
        dropped.push_back(gt);
        continue;
      }
      const Point mid = 0.5 * (gs + gt);
      if (index.contains(mid)) {
        const Region vp = visible_region(mid);
        boolean_ops += 1;
        if ((both - vp).area() <= tol) {  // (a): the midpoint sees all that either saw
          ++case_a;
          kept.push_back(mid);
          dropped.push_back(gs);
          dropped.push_back(gt);
          uncovered.subtract(vp);
          ++boolean_ops;
          continue;
        }
      } else {
        ++midpoint_outside;  // cannot happen in exact arithmetic (gs sees gt); counted, (a) skipped
      }
      const double area_s = ps.area(), area_t = pt.area();
      boolean_ops += 1;
      if (area_s > area_t && (pt - ps).area() <= tol) {  // (b): keep g_s
        ++case_b;
        kept.push_back(gs);
        dropped.push_back(gt);
        uncovered.subtract(vs);
      } else if ((ps - pt).area() <= tol) {  // (c): keep g'_s
        ++boolean_ops;
        ++case_c;
        kept.push_back(gt);
        dropped.push_back(gs);
        uncovered.subtract(vt);
      } else {  // (d): keep both
        ++boolean_ops;
        ++case_d;
        kept.push_back(gs);
        kept.push_back(gt);
        uncovered.subtract(vs).subtract(vt);
      }
      boolean_ops += 1;
    }
    // Each "= ∅" test above forgives up to ε_A, and the leftovers of neighbouring pairs can merge
    // into one piece above ε_A, which the verifier (rightly) rejects; exact arithmetic (the
    // paper's Nef polyhedra) has no leftovers. U is exactly W minus the kept guards' views, so
    // put back, for each such piece, the removed guard that sees most of it until it is gone.
    // The input set covered W, so this ends; it is not in the paper and counted in the stats.
    std::uint64_t restored = 0;
    for (bool again = true; again;) {
      again = false;
      for (const auto& piece : uncovered.components()) {
        if (geometry::area(piece) <= tol) continue;
        const Region open = Region::from_polygon(piece);
        const geometry::BBox box = geometry::bbox(piece.outer);
        std::size_t best = dropped.size();
        double best_area = 0;
        for (std::size_t i = 0; i < dropped.size(); ++i) {
          const Point g = dropped[i];
          const double dx = std::max({box.xmin - g.x, 0.0, g.x - box.xmax}), dy = std::max({box.ymin - g.y, 0.0, g.y - box.ymax});
          if (std::hypot(dx, dy) > range.range) continue;  // cannot reach the piece
          const double a = (visible_region(dropped[i]) & open).area();
          ++boolean_ops;
          if (a > best_area) best_area = a, best = i;
        }
        if (best == dropped.size()) break;  // nothing removed sees it: not this pass's doing
        kept.push_back(dropped[best]);
        uncovered.subtract(visible_region(dropped[best]));
        dropped.erase(dropped.begin() + static_cast<std::ptrdiff_t>(best));
        ++restored;
        ++boolean_ops;
        again = true;
        break;  // components changed
      }
    }
    result.stats["passes"].push_back({{"guards_before", n},
                                      {"guards_after", kept.size()},
                                      {"candidate_pairs", pairs.size()},
                                      {"matched_pairs", matching.size()},
                                      {"case_a", case_a},
                                      {"case_b", case_b},
                                      {"case_c", case_c},
                                      {"case_d", case_d},
                                      {"case_0", case_0},
                                      {"restored_for_slivers", restored},
                                      {"midpoints_outside_w", midpoint_outside}});
    const bool improved = kept.size() < n;
    guards = std::move(kept);
    if (!improved) break;
  }
  result.stats["guards_after"] = guards.size();
  result.stats["rule0"] = options.rule0;
  result.stats["visibility_queries"] = visibility_queries;
  result.stats["boolean_ops"] = boolean_ops;
  result.stats["timing_s"] = {{"total", std::chrono::duration<double>(Clock::now() - start_all).count()}};
  result.guards = std::move(guards);
  return result;
}

}  // namespace vigil::planners
