// Greedy set cover over dual samples (issue 12 §2, not in the paper): a modern baseline beside CPP,
// RDS and BP. Points sampled in the uncovered region U stand for what is still to be seen; points of
// their d-visibility regions are the candidate guards (each sees its sample: the "dual" of a guard);
// the candidate that sees most of U is chosen, with lazy re-evaluation, until U is empty.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/random.hpp"
#include "geometry/region/region.hpp"
#include "planners/guard_planner.hpp"

namespace vigil::planners {

// Parameters: samples (points drawn in U per round, 20), candidates (guard candidates drawn in each
// sample's visibility region, 3; the sample itself is one more), prune (drop guards whose whole
// view the others see, last-chosen first; true), swap_partners, swap_candidates and swap_anchors
// (after pruning, replace two guards by one that sees what only they see: each guard with its 6
// nearest, 10 new guards tried per pair, drawn where 12 points of each private part are seen; 0
// partners turns it off), max_rounds (a cap that turns a stuck run into an error, 100000).
std::unique_ptr<GuardPlanner> make_greedy_planner();

struct GreedyOptions {
  int samples = 20;       // dual samples drawn in U per round
  int candidates = 10;    // guard candidates per sample (plus the sample itself); the planner passes its own (3)
  int max_rounds = 100000;
  double area_tolerance = geometry::kDefaultAreaTolerance;  // ε_A: U is empty when its area is below it
  std::string name = "greedy";  // names the caller in the PlannerError of a stuck run
  // Drop slivers only near U's changes and subtract the log of what left U in one operation (the
  // planner: its time on large maps, issue 12 §2). Off, the sliver drop takes the components of
  // all of U and the log goes one entry at a time (the repair, planners/repair, whose U is small
  // in area). Either way a candidate's gain intersects its view with U windowed to the view
  // (Region::intersect_near).
  bool incremental = false;
  // The region a candidate guard is scored and subtracted with; empty: visible(W, d, g). Robust
  // placement (planners/robust) passes the robust view R(g), the part of W that g sees from every
  // point of its ring. Must be a subset of W, computed from g alone (so a candidate's score is
  // its own, whatever ran before).
  std::function<geometry::Region(Point)> view;
  // Stop (without an error) after this many consecutive rounds that placed no guard, leaving U
  // in GreedyCover::left; 0: never (a stuck run ends at max_rounds, with an error). For views
  // that not every point of U need lie in (robust views: a point behind a thin wall may be seen
  // robustly by no candidate drawn).
  int max_idle_rounds = 0;
};
struct GreedyCover {
  std::vector<Point> guards;           // in the order chosen
  std::vector<geometry::Region> views;  // visible(W, d, guard) (or options.view), one per guard
  std::uint64_t rounds = 0, candidates = 0, evaluations = 0;
  bool stopped_idle = false;  // ended by max_idle_rounds, with `left` still unseen
  geometry::Region left;      // what is left of U (empty unless stopped_idle)
};
// The greedy core: guards (points of W, by `index`) until `uncovered` (a subset of W, slivers
// already dropped) is seen. Shared by the planner (U = W) and by planners/repair (U = what a
// plan made in the filtered W leaves unseen of the raw W). Throws PlannerError past max_rounds.
GreedyCover cover_greedily(const geometry::VisibilityIndex& index, const geometry::RangeModel& range,
                           geometry::Region uncovered, const GreedyOptions& options, Rng& rng, WorkCounters& work);

}  // namespace vigil::planners
