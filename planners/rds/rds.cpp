#include "planners/rds/rds.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "common/clock.hpp"
#include "common/random.hpp"
#include "geometry/errors.hpp"
#include "geometry/region/region.hpp"

namespace vigil::planners {

namespace {

using geometry::Region;

// One run of Algorithm 2 (ALGORITHMS.md §5), one member function per step of its pseudo-code:
//   U ← W; while |U| > 0: p_b ← random point at border of U; V ← visible(W, d, p_b);
//   {p_1..p_m} ← random points in V; p* ← argmax |U ∩ visible(W, d, p_i)|; G ← G ∪ {p*};
//   U ← U \ visible(W, d, p*).
// The state is U, G, the one generator (consumed in a fixed order, §5 random streams) and the
// counters reported in stats.
class RdsRun {
 public:
  explicit RdsRun(const PlannerInput& input)
      : in_(input),
        m_(input.params["samples"].get<int>()),
        with_border_point_(input.params["include_border_point"].get<bool>()),
        by_component_area_(input.params["border_sampling"].get<std::string>() == "component_area"),
        max_retries_(input.params["max_retries"].get<int>()),
        fallback_after_(input.params["interior_fallback_after"].get<int>()),
        tolerance_(input.params["area_tolerance"].get<double>()),
        rng_(input.seed),
        uncovered_(input.workspace.region) {  // U ← W
    uncovered_.track_changes();
    drop_slivers();
  }

  Placement run() {
    // "while |U| > 0": up to the sliver tolerance ε_A (§5 [interpretation] termination).
    while (uncovered_.area() > tolerance_) {
      ++iterations_;
      const auto border_point = draw_border_point();
      if (!border_point) {
        fail(border_outside_);
        continue;
      }
      const auto view = visible(*border_point);  // V ← visible(W, d, p_b)
      if (!view) {
        fail(geometry_failures_);  // Sect. 5.2: on a failed geometric operation draw again
        continue;
      }
      const auto best = best_candidate(draw_candidates(*border_point, *view));
      if (!best || best->gain <= tolerance_) {
        // The check may need all components of U, so it runs on every 8th failure in a row only.
        if (consecutive_ % 8 == 0 && only_slivers_left()) {
          ended_on_slivers_ = 1;
          break;
        }
        fail(no_gain_);
        continue;
      }
      add_guard(best->guard, best->seen);
    }
    Placement placement;
    placement.guards = guards_;
    placement.stats = stats();
    return placement;
  }

 private:
  struct Candidate {
    geometry::Point guard;
    Region seen;
    double gain = 0;  // |U ∩ visible(W, d, guard)|
  };

  // "p_b ← select random point at border of U": uniform by arc length over all of ∂U (§5
  // [interpretation]), or (option) a component by area first. ∂U lies in the closed W, but grid
  // rounding may put p_b up to 0.71 nm outside W: such a p_b is moved 10 nm along an axis into W
  // (VisibilityIndex::nudge_into without its ulps spiral: the ulps alone, tried on dense at
  // d = 4, left 23 border points outside and changed the guards), else the caller redraws it.
  std::optional<geometry::Point> draw_border_point() {
    geometry::Point p;
    if (!by_component_area_) {
      p = uncovered_.random_border_point(rng_);
    } else {
      const auto components = uncovered_.component_regions();
      double total = 0;
      for (const auto& c : components) total += c.area();
      double pick = rng_.uniform(0, total);
      std::size_t k = 0;
      while (k + 1 < components.size() && pick >= components[k].area()) pick -= components[k++].area();
      p = components[k].random_border_point(rng_);
    }
    const auto inside = in_.index.nudge_into(p, 0, 1e-8);
    if (inside && !(*inside == p)) ++border_nudged_;
    return inside;
  }

  // "{p_1, p_2, ..., p_m} ← random points in V", uniform by area (§5 [interpretation]); p_b as well
  // with include_border_point (§5 [ambiguity]), and the recovery samples in U after a run of
  // failures (interior_fallback_after, not in the paper).
  std::vector<geometry::Point> draw_candidates(geometry::Point border_point, const Region& view) {
    std::vector<geometry::Point> candidates = view.random_interior_points(rng_, static_cast<std::size_t>(m_));
    if (with_border_point_) candidates.push_back(border_point);
    if (fallback_after_ > 0 && consecutive_ >= static_cast<std::uint64_t>(fallback_after_)) {
      ++interior_fallbacks_;
      for (const auto& q : uncovered_.random_interior_points(rng_, static_cast<std::size_t>(m_)))
        candidates.push_back(q);
      candidates.push_back(border_point);
    }
    return candidates;
  }

  // "p* ← argmax_{p_i} |U ∩ visible(W, d, p_i)|"; ties: the first maximum in sampling order wins
  // (§5 [ambiguity] ties). Nothing when no candidate gains any area.
  std::optional<Candidate> best_candidate(const std::vector<geometry::Point>& candidates) {
    std::optional<Candidate> best;
    for (const auto& candidate : candidates) {
      if (!in_.index.contains(candidate)) {
        ++samples_outside_;
        continue;
      }
      auto seen = visible(candidate);
      if (!seen) {
        ++geometry_failures_;
        continue;
      }
      const auto start = Clock::now();
      ++work_.boolean_ops;
      // U's rings windowed to the view's box (Region::intersect_near): the tiles of U near a view
      // hold up to a thousand vertices each, and Clipper's cost grows with every vertex it is
      // given; the gains were 55 % of RDS's process on pol02 at d = 10 (issue 11 §1). The same
      // set, up to the grid rounding of new intersection points.
      const double gain = Region(*seen).intersect_near(uncovered_).area();  // copies the small operand, not U
      boolean_s_ += seconds_since(start);
      if (gain > (best ? best->gain : 0.0)) best = Candidate{candidate, std::move(*seen), gain};
    }
    return best;
  }

  // "G ← G ∪ {p*}; U ← U \ visible(W, d, p*)". Slivers (≤ ε_A) are dropped at 64 guards and then
  // each time the guard count has grown by a quarter (at least 64), not after each guard (when
  // a drop needed the components of all of U, a fixed period made the whole run cost
  // O(guards · |U|)). Until then a sliver only costs a wasted border draw; a run of failures also
  // triggers the cleanup.
  void add_guard(geometry::Point guard, const Region& seen) {
    consecutive_ = 0;
    guards_.push_back(guard);
    const auto start = Clock::now();
    ++work_.boolean_ops;
    uncovered_.subtract(seen);
    if (guards_.size() >= next_sliver_drop_) {
      drop_slivers();
      next_sliver_drop_ = guards_.size() + std::max<std::size_t>(64, guards_.size() / 4);
    }
    boolean_s_ += seconds_since(start);
  }

  // Termination (§5 [interpretation]): what is left may be only slivers that subtraction cannot
  // remove (thinner than the grid); then U is covered up to ε_A per component, as
  // verify_coverage counts it.
  bool only_slivers_left() {
    drop_slivers();
    // A component has at least 3 vertices, so U has at most |V(U)|/3 of them: if its area exceeds
    // that many ε_A, some component is larger than ε_A and the answer is no, without computing the
    // components again (at d = 1 m this check took most of the time).
    if (uncovered_.area() > tolerance_ * static_cast<double>(uncovered_.vertex_count() / 3 + 1)) return false;
    for (const auto& c : uncovered_.components())
      if (geometry::area(c) > tolerance_) return false;
    return true;
  }

  // Slivers (components of U of at most ε_A, §1 sliver tolerance) are dropped near the tiles of U
  // changed since the last drop only (the first drop looks at all of U), by
  // Region::drop_small_parts_near_changes: the only-slivers check drops slivers on the first
  // failure after every guard, and the components of all of U there took 98.5 % of a d = 1 m run
  // (2p04, README "Placement time against guard count"). A sliver that meets a larger tile part's
  // box stays in U (a wasted border draw at most) until a drop near it; the only-slivers check
  // still decides on whole components. Slivers are dropped at other moments than by
  // drop_slivers_by_subtraction, so guard sets differ from before; Appendix B's means move by
  // less than one standard error (experiments/bench/results/appendix-b-local-slivers.md).
  void drop_slivers() { uncovered_.drop_small_parts_near_changes(tolerance_); }

  // visible(W, d, p) as a region; nothing when the query fails on a point the mesh puts outside W
  // (the typed error VisibilityIndex::visible documents), which Sect. 5.2 answers with a new draw.
  std::optional<Region> visible(geometry::Point p) {
    const auto start = Clock::now();
    ++work_.visibility_queries;
    std::optional<Region> r;
    try {
      r = Region::from_ring(in_.index.visible(p, in_.range));
    } catch (const geometry::OutsideWorkspace&) {
    }
    visibility_s_ += seconds_since(start);
    return r;
  }

  // An iteration without a new guard; past max_retries in a row RDS gives up (§5 termination) and
  // reports where it got stuck: every uncovered component with its area and bounding box.
  void fail(std::uint64_t& counter) {
    ++counter;
    ++retries_;
    ++consecutive_;
    max_consecutive_ = std::max(max_consecutive_, consecutive_);
    if (consecutive_ <= static_cast<std::uint64_t>(max_retries_)) return;
    auto s = stats();
    s["uncovered_area"] = uncovered_.area();
    nlohmann::json pieces = nlohmann::json::array();
    for (const auto& piece : uncovered_.components()) {
      const auto box = geometry::bbox(piece.outer);
      pieces.push_back({{"area", geometry::area(piece)}, {"bbox", {box.xmin, box.ymin, box.xmax, box.ymax}},
                        {"vertices", piece.outer.size()}, {"holes", piece.holes.size()}});
    }
    s["uncovered_pieces"] = pieces;
    throw PlannerError("rds: retry cap hit (" + std::to_string(max_retries_) +
                           " consecutive failed iterations) with " + std::to_string(uncovered_.area()) +
                           " m^2 still uncovered",
                       s);
  }

  nlohmann::json stats() const {
    return {{"iterations", iterations_},
            {"guards", guards_.size()},
            {"border_points_outside_w", border_outside_},
            {"border_points_nudged", border_nudged_},
            {"samples_outside_w", samples_outside_},
            {"geometry_failures", geometry_failures_},
            {"no_gain_iterations", no_gain_},
            {"interior_fallbacks", interior_fallbacks_},
            {"ended_on_slivers", ended_on_slivers_},
            {"retries", retries_},
            {"max_consecutive_retries", max_consecutive_},
            {"max_retries", max_retries_},
            {"visibility_queries", work_.visibility_queries},
            {"boolean_ops", work_.boolean_ops},
            {"timing_s", {{"visibility", visibility_s_}, {"boolean", boolean_s_}}}};
  }

  const PlannerInput& in_;
  const int m_;
  const bool with_border_point_, by_component_area_;
  const int max_retries_, fallback_after_;
  const double tolerance_;
  Rng rng_;
  Region uncovered_;  // U
  std::vector<geometry::Point> guards_;  // G
  std::size_t next_sliver_drop_ = 64;
  WorkCounters work_;
  double visibility_s_ = 0, boolean_s_ = 0;
  std::uint64_t iterations_ = 0, border_outside_ = 0, border_nudged_ = 0, samples_outside_ = 0,
                geometry_failures_ = 0, no_gain_ = 0, interior_fallbacks_ = 0, ended_on_slivers_ = 0, retries_ = 0,
                consecutive_ = 0, max_consecutive_ = 0;
};

class RdsPlanner final : public GuardPlanner {
 public:
  ParamSpecs param_specs() const override {
    return {
        {.name = "samples",
         .default_value = 25,
         .min = 1,
         .max = 10000,
         .doc = "m: points sampled in the border point's visibility region, the best becomes a guard (§4.2, "
                "Algorithm 2; m = 25 in the comparisons)"},
        {.name = "include_border_point",
         .default_value = false,
         .doc = "the border point p_b is a candidate as well (not in the pseudo-code, §5 [ambiguity])"},
        {.name = "border_sampling",
         .default_value = "arc_length",
         .choices = {"arc_length", "component_area"},
         .doc = "p_b uniform by length over all of the border of U (§5 [interpretation]), or a component of U "
                "with probability by area first"},
        {.name = "max_retries",
         .default_value = 1000,
         .min = 1,
         .max = 10000000,
         .doc = "consecutive iterations without a new guard before RDS gives up (§5 termination)"},
        {.name = "interior_fallback_after",
         .default_value = 20,
         .min = 0,
         .max = 10000000,
         .doc = "recovery, not in the paper: after this many iterations without gain, also try m points drawn in U "
                "and p_b (0: off)"},
    };
  }

  Placement place(const PlannerInput& input) const override { return RdsRun(input).run(); }
};

}  // namespace

std::unique_ptr<GuardPlanner> make_rds_planner() { return std::make_unique<RdsPlanner>(); }

}  // namespace vigil::planners
