#include "planners/reduce/reduce.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "common/clock.hpp"
#include "geometry/region/region.hpp"
#include "geometry/visibility/coverage.hpp"

namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Region;

const geometry::RangeModel kUnlimited{};  // range = inf

struct Pair {
  std::size_t a, b;
  double distance;
};

struct Cases {
  std::uint64_t a = 0, b = 0, c = 0, d = 0, zero = 0, midpoint_outside = 0;
};

// What every step needs: the workspace's visibility, the range, the "= ∅" tolerance and counters.
struct Context {
  const geometry::VisibilityIndex& index;
  const geometry::RangeModel& range;
  double tol;
  bool rule0;
  std::uint64_t visibility_queries = 0, boolean_ops = 0;

  Region visible_region(Point p) {
    ++visibility_queries;
    return Region::from_ring(index.visible(p, range));
  }
};

// The decision of step 5 for one pair, given P_s, P'_s (already intersected with U).
enum class Decision { kDropBoth, kMidpoint, kKeepFirst, kKeepSecond, kKeepBoth };

// Cases (0), (a)-(d) of §4.3 step 5 in that order; `vp` is filled when the midpoint is computed.
Decision judge_pair(Point gs, Point gt, const Region& ps, const Region& pt, Context& ctx, Cases& cases,
                    Region& vp) {
  const Region both = ps | pt;
  ctx.boolean_ops += 1;
  if (ctx.rule0 && both.area() <= ctx.tol) {  // rule (0), not in the paper
    ++cases.zero;
    return Decision::kDropBoth;
  }
  const Point mid = 0.5 * (gs + gt);
  if (ctx.index.contains(mid)) {
    vp = ctx.visible_region(mid);
    ctx.boolean_ops += 1;
    if ((both - vp).area() <= ctx.tol) {  // (a): the midpoint sees all that either saw
      ++cases.a;
      return Decision::kMidpoint;
    }
  } else {
    ++cases.midpoint_outside;  // cannot happen in exact arithmetic (gs sees gt); counted, (a) skipped
  }
  const double area_s = ps.area(), area_t = pt.area();
  ctx.boolean_ops += 2;
  if (area_s > area_t && (pt - ps).area() <= ctx.tol) {  // (b): keep g_s
    ++cases.b;
    return Decision::kKeepFirst;
  }
  if ((ps - pt).area() <= ctx.tol) {  // (c): keep g'_s
    ++cases.c;
    return Decision::kKeepSecond;
  }
  ++cases.d;  // (d): keep both
  return Decision::kKeepBoth;
}

// Steps 4-7, literal reading: U = W minus what the unpaired guards see, and each judged pair
// subtracts what its kept guards see. Returns U at the end (W minus every kept guard's view).
Region judge_with_unpaired(const std::vector<Point>& guards, const std::vector<bool>& paired,
                           const std::vector<Pair>& matching, const geometry::Workspace& workspace, Context& ctx,
                           std::vector<Point>& kept, std::vector<Point>& dropped, Cases& cases) {
  std::vector<geometry::Ring> unpaired_views;
  for (std::size_t i = 0; i < guards.size(); ++i)
    if (!paired[i]) {
      kept.push_back(guards[i]);
      ++ctx.visibility_queries;
      unpaired_views.push_back(ctx.index.visible(guards[i], ctx.range));
    }
  Region uncovered = workspace.region;
  uncovered.subtract(Region::union_of(unpaired_views));
  ctx.boolean_ops += 2;
  for (const Pair& pair : matching) {
    const Point gs = guards[pair.a], gt = guards[pair.b];
    const Region vs = ctx.visible_region(gs), vt = ctx.visible_region(gt);
    const Region ps = vs & uncovered, pt = vt & uncovered;
    ctx.boolean_ops += 3;
    Region vp;
    switch (judge_pair(gs, gt, ps, pt, ctx, cases, vp)) {
      case Decision::kDropBoth: dropped.insert(dropped.end(), {gs, gt}); break;
      case Decision::kMidpoint:
        kept.push_back(0.5 * (gs + gt));
        dropped.insert(dropped.end(), {gs, gt});
        uncovered.subtract(vp);
        break;
      case Decision::kKeepFirst: kept.push_back(gs), dropped.push_back(gt), uncovered.subtract(vs); break;
      case Decision::kKeepSecond: kept.push_back(gt), dropped.push_back(gs), uncovered.subtract(vt); break;
      case Decision::kKeepBoth: kept.insert(kept.end(), {gs, gt}), uncovered.subtract(vs).subtract(vt); break;
    }
  }
  return uncovered;
}

// Steps 4-7 with U = W minus what every other current guard sees: for each pair in order, the
// part of vis(g_s) ∪ vis(g'_s) that no other guard of the current set sees. Only guards whose
// view's bounding box meets the pair's can matter. Returns W minus every kept guard's view.
Region judge_with_others(const std::vector<Point>& guards, const std::vector<Pair>& matching,
                         const geometry::Workspace& workspace, Context& ctx, std::vector<Point>& kept,
                         std::vector<Point>& dropped, Cases& cases) {
  struct Current {
    Point at;
    geometry::Ring view;
    geometry::BBox box;
    bool alive = true;
  };
  std::vector<Current> current;
  // At most one midpoint per pair is added, so references into `current` stay valid in the loop.
  current.reserve(guards.size() + matching.size());
  auto add = [&](Point g, geometry::Ring view) {
    const geometry::BBox box = geometry::bbox(view);
    current.push_back({g, std::move(view), box, true});
  };
  for (const Point& g : guards) {
    ++ctx.visibility_queries;
    add(g, ctx.index.visible(g, ctx.range));
  }
  for (const Pair& pair : matching) {
    Current &s = current[pair.a], &t = current[pair.b];
    const Point gs = s.at, gt = t.at;
    geometry::BBox box = s.box;
    box.add({t.box.xmin, t.box.ymin});
    box.add({t.box.xmax, t.box.ymax});
    std::vector<geometry::Ring> others;
    for (std::size_t i = 0; i < current.size(); ++i)
      if (current[i].alive && i != pair.a && i != pair.b && current[i].box.overlaps(box))
        others.push_back(current[i].view);
    const Region vs = Region::from_ring(s.view), vt = Region::from_ring(t.view);
    const Region seen_by_others = Region::union_of(others);
    const Region ps = vs - seen_by_others, pt = vt - seen_by_others;
    ctx.boolean_ops += 3;
    Region vp;
    const Decision decision = judge_pair(gs, gt, ps, pt, ctx, cases, vp);
    const bool keep_s = decision == Decision::kKeepBoth || decision == Decision::kKeepFirst;
    const bool keep_t = decision == Decision::kKeepBoth || decision == Decision::kKeepSecond;
    s.alive = keep_s;
    t.alive = keep_t;
    if (!s.alive) dropped.push_back(gs);
    if (!t.alive) dropped.push_back(gt);
    if (decision == Decision::kMidpoint) {
      ++ctx.visibility_queries;
      add(0.5 * (gs + gt), ctx.index.visible(0.5 * (gs + gt), ctx.range));
    }
  }
  std::vector<geometry::Ring> views;
  for (const Current& c : current)
    if (c.alive) kept.push_back(c.at), views.push_back(c.view);
  Region uncovered = workspace.region;
  uncovered.subtract(Region::union_of(views));
  ctx.boolean_ops += 2;
  return uncovered;
}

}  // namespace

ReduceOptions::Uncovered parse_reduce_uncovered(const std::string& name) {
  if (name == "unpaired") return ReduceOptions::Uncovered::kUnpaired;
  if (name == "others") return ReduceOptions::Uncovered::kOthers;
  throw std::invalid_argument("reduce_uncovered must be 'unpaired' or 'others', got '" + name + "'");
}

// Calls visit(i, j) for every i < j whose guards may lie within distance d, in the order of a
// double loop over i then j: a superset of the pairs with distance(g_i, g_j) <= d, which step 2
// then tests exactly as before. For a finite d a sweep over the guards sorted by x looks only at
// those whose x lies within d (1 + 1e-9) (a margin far above the rounding of |x_j - x_i| against
// the distance), about n times a strip's guards instead of n^2 / 2 distances (1e9 for BP's 45,000
// guards on 2p04 at d = 1 m); for d = inf every pair.
template <class Visit>
void for_pairs_within(const std::vector<Point>& guards, double d, Visit visit) {
  const std::size_t n = guards.size();
  if (!std::isfinite(d)) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) visit(i, j);
    return;
  }
  std::vector<std::size_t> by_x(n);
  for (std::size_t i = 0; i < n; ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) {
    return guards[a].x != guards[b].x ? guards[a].x < guards[b].x : a < b;
  });
  const double reach = d * (1 + 1e-9);
  std::vector<std::pair<std::size_t, std::size_t>> near;
  for (std::size_t s = 0; s < n; ++s)
    for (std::size_t t = s + 1; t < n && guards[by_x[t]].x - guards[by_x[s]].x <= reach; ++t)
      near.push_back(std::minmax(by_x[s], by_x[t]));
  std::sort(near.begin(), near.end());
  for (const auto& [i, j] : near) visit(i, j);
}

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
  Context ctx{index, range, tol, options.rule0};

  for (int pass = 0; pass < options.passes; ++pass) {
    const auto start_pass = Clock::now();
    const std::size_t n = guards.size();
    // Step 2: candidate pairs, mutually visible in W and |g g'| <= d.
    std::vector<geometry::Ring> sight(n);
    std::vector<bool> have_sight(n, false);
    std::vector<Pair> pairs;
    for_pairs_within(guards, range.range, [&](std::size_t i, std::size_t j) {
      const double dist = geometry::distance(guards[i], guards[j]);
      if (!(dist <= range.range)) return;
      if (guards[i] != guards[j]) {
        if (!have_sight[i]) {
          ++ctx.visibility_queries;
          sight[i] = index.visible(guards[i], kUnlimited);
          have_sight[i] = true;
        }
        if (geometry::locate_in_ring(sight[i], guards[j]) < 0) return;
      }
      pairs.push_back({i, j, dist});
    });
    // Step 3: greedy matching, shortest first (ties: lower indices first, for determinism).
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.distance < y.distance; });
    std::vector<bool> paired(n, false);
    std::vector<Pair> matching;
    for (const Pair& p : pairs)
      if (!paired[p.a] && !paired[p.b]) {
        paired[p.a] = paired[p.b] = true;
        matching.push_back(p);
      }

    const double pairs_s = seconds_since(start_pass);
    const auto start_judge = Clock::now();

    // Steps 4-7 under one of the two readings of U; both fill kept/dropped and the case counts.
    std::vector<Point> kept;
    std::vector<Point> dropped;  // guards of the input set that this pass removed
    Cases cases;
    Region uncovered;
    if (options.uncovered == ReduceOptions::Uncovered::kUnpaired)
      uncovered = judge_with_unpaired(guards, paired, matching, workspace, ctx, kept, dropped, cases);
    else
      uncovered = judge_with_others(guards, matching, workspace, ctx, kept, dropped, cases);
    // Each "= ∅" test above forgives up to ε_A, and the leftovers of neighbouring pairs can merge
    // into one piece above ε_A, which the verifier (rightly) rejects; exact arithmetic (the
    // paper's Nef polyhedra) has no leftovers. U is exactly W minus the kept guards' views, so
    // put back, for each such piece, the removed guard that sees most of it until it is gone.
    // The input set covered W, so this ends; it is not in the paper and counted in the stats.
    const double judge_s = seconds_since(start_judge);
    const auto start_restore = Clock::now();
    std::uint64_t restored = 0;
    // Puts back the removed guard that sees most of `piece`; false when no removed guard sees it.
    auto restore_for = [&](const geometry::PolygonWithHoles& piece) {
      const Region open = Region::from_polygon(piece);
      const geometry::BBox box = geometry::bbox(piece.outer);
      std::size_t best = dropped.size();
      double best_area = 0;
      for (std::size_t i = 0; i < dropped.size(); ++i) {
        const Point g = dropped[i];
        const double dx = std::max({box.xmin - g.x, 0.0, g.x - box.xmax}), dy = std::max({box.ymin - g.y, 0.0, g.y - box.ymax});
        if (std::hypot(dx, dy) > range.range) continue;  // cannot reach the piece
        const double a = (ctx.visible_region(dropped[i]) & open).area();
        ++ctx.boolean_ops;
        if (a > best_area) best_area = a, best = i;
      }
      if (best == dropped.size()) return false;  // nothing removed sees it: not this pass's doing
      kept.push_back(dropped[best]);
      uncovered.subtract(ctx.visible_region(dropped[best]));
      dropped.erase(dropped.begin() + static_cast<std::ptrdiff_t>(best));
      ++restored;
      ++ctx.boolean_ops;
      return true;
    };
    for (bool again = true; again;) {
      again = false;
      for (const auto& piece : uncovered.components()) {
        if (geometry::area(piece) <= tol) continue;
        if (!restore_for(piece)) break;
        again = true;
        break;  // components changed
      }
    }
    // The same for the pieces the verifier would report: it recomputes W minus the kept views and
    // groups its slivers by the components of all of that region, where leftovers that are each
    // no larger than ε_A here (or rounded apart) can form one piece above it (BP at d = 1 m on
    // rus02, seed 1: one such piece). Asked only when U holds more than ε_A.
    // A reported piece that no removed guard sees is not this pass's leftover but a regrouping:
    // slivers of the input set's U, each no larger than ε_A and apart there, that touch in the
    // recomputed region (rus02 at d = 1 m, seed 17: two triangles of 6.6e-7 and 8.8e-7 m² with no
    // removed guard within d, as one piece of 1.5e-6 m²; the job failed). Such a piece gets a
    // guard of its own at a vertex, as BP's sliver step gives one at a border point (the pieces
    // are far smaller than d), in a round that restored nothing, where the pass gave up before; so
    // only runs that failed before change. Counted as added_for_slivers (present when non-zero).
    std::uint64_t added = 0;
    auto guard_for = [&](const geometry::PolygonWithHoles& piece) {
      if (piece.outer.empty() || Region::from_polygon(piece).empty()) return false;
      const auto g = index.nudge_into(piece.outer.front(), 16, 1e-8);
      if (!g) return false;
      kept.push_back(*g);
      uncovered.subtract(ctx.visible_region(*g));
      ++added;
      ++ctx.boolean_ops;
      return true;
    };
    for (int round = 0; round < 8 && uncovered.area() > tol; ++round) {
      const auto report = options.coverage_memo ? options.coverage_memo->verify(workspace, index, kept, range, tol)
                                                : geometry::verify_coverage(workspace, index, kept, range, tol);
      if (report.complete()) break;
      bool any = false;
      std::vector<const geometry::PolygonWithHoles*> unrestored;
      for (const auto& piece : report.uncovered_pieces)
        if (restore_for(piece)) any = true;
        else unrestored.push_back(&piece);
      // Guards of their own only in a round that restored nothing, where the pass gave up before:
      // after a restore the next round asks the verifier again (a restored guard may see them).
      if (!any)
        for (const auto* piece : unrestored) any = guard_for(*piece) || any;
      if (!any) break;
    }
    result.stats["passes"].push_back({{"guards_before", n},
                                      {"guards_after", kept.size()},
                                      {"candidate_pairs", pairs.size()},
                                      {"matched_pairs", matching.size()},
                                      {"case_a", cases.a},
                                      {"case_b", cases.b},
                                      {"case_c", cases.c},
                                      {"case_d", cases.d},
                                      {"case_0", cases.zero},
                                      {"restored_for_slivers", restored},
                                      {"midpoints_outside_w", cases.midpoint_outside},
                                      // Wall seconds of steps 2-3 (the pairs, with their mutual
                                      // visibility, and the matching), steps 4-7 and the restores
                                      // and verifier rounds after them.
                                      {"timing_s",
                                       {{"pairs", pairs_s}, {"judge", judge_s}, {"restore", seconds_since(start_restore)}}}});
    if (added > 0) result.stats["passes"].back()["added_for_slivers"] = added;
    const bool improved = kept.size() < n;
    guards = std::move(kept);
    if (!improved) break;
  }
  result.stats["guards_after"] = guards.size();
  result.stats["rule0"] = options.rule0;
  result.stats["uncovered"] = options.uncovered == ReduceOptions::Uncovered::kUnpaired ? "unpaired" : "others";
  result.stats["visibility_queries"] = ctx.visibility_queries;
  result.stats["boolean_ops"] = ctx.boolean_ops;
  result.stats["timing_s"] = {{"total", seconds_since(start_all)}};
  result.guards = std::move(guards);
  return result;
}

}  // namespace vigil::planners
