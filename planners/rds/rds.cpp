#include "planners/rds/rds.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "common/clock.hpp"
#include "common/random.hpp"
#include "geometry/region/region.hpp"
#include "planners/region_tools.hpp"

namespace vigil::planners {

namespace {

using geometry::Region;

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

  Placement place(const PlannerInput& input) const override {
    const int m = input.params["samples"].get<int>();
    const bool with_border_point = input.params["include_border_point"].get<bool>();
    const int max_retries = input.params["max_retries"].get<int>();
    const int fallback_after = input.params["interior_fallback_after"].get<int>();
    const std::string border_sampling = input.params["border_sampling"].get<std::string>();
    const double tolerance = input.params["area_tolerance"].get<double>();

    Rng rng(input.seed);  // one generator, consumed in a fixed order (§5 random streams)
    WorkCounters work;
    double visibility_s = 0, boolean_s = 0;
    std::uint64_t iterations = 0, border_outside = 0, samples_outside = 0, geometry_failures = 0,
                  no_gain = 0, retries = 0, max_consecutive = 0, consecutive = 0, u_repairs = 0, border_nudged = 0,
                  interior_fallbacks = 0, sub_grid_remainder = 0;
    double u_repair_area = 0;

    auto visible_region = [&](geometry::Point p) {
      const auto start = Clock::now();
      ++work.visibility_queries;
      Region r = Region::from_ring(input.index.visible(p, input.range));
      visibility_s += seconds_since(start);
      return r;
    };

    Placement placement;
    std::size_t next_sliver_drop = 64;
    Region uncovered = input.workspace.region;  // U ← W
    drop_slivers_by_subtraction(uncovered, tolerance);
    auto stats = [&] {
      return nlohmann::json{{"iterations", iterations},
                            {"guards", placement.guards.size()},
                            {"border_points_outside_w", border_outside},
                            {"border_points_nudged", border_nudged},
                            {"samples_outside_w", samples_outside},
                            {"geometry_failures", geometry_failures},
                            {"no_gain_iterations", no_gain},
                            {"interior_fallbacks", interior_fallbacks},
                            {"ended_on_slivers", sub_grid_remainder},
                            {"retries", retries},
                            {"max_consecutive_retries", max_consecutive},
                            {"max_retries", max_retries},
                            {"u_repairs", u_repairs},
                            {"u_repair_area", u_repair_area},
                            {"visibility_queries", work.visibility_queries},
                            {"boolean_ops", work.boolean_ops},
                            {"timing_s", {{"visibility", visibility_s}, {"boolean", boolean_s}}}};
    };
    auto fail = [&](std::uint64_t& counter) {
      ++counter;
      ++retries;
      ++consecutive;
      max_consecutive = std::max(max_consecutive, consecutive);
      if (consecutive > static_cast<std::uint64_t>(max_retries)) {
        auto s = stats();
        s["uncovered_area"] = uncovered.area();
        // Where RDS got stuck: every uncovered component with its area and bounding box.
        nlohmann::json pieces = nlohmann::json::array();
        for (const auto& piece : uncovered.components()) {
          const auto box = geometry::bbox(piece.outer);
          pieces.push_back({{"area", geometry::area(piece)}, {"bbox", {box.xmin, box.ymin, box.xmax, box.ymax}},
                            {"vertices", piece.outer.size()}, {"holes", piece.holes.size()}});
        }
        s["uncovered_pieces"] = pieces;
        throw PlannerError("rds: retry cap hit (" + std::to_string(max_retries) +
                               " consecutive failed iterations) with " + std::to_string(uncovered.area()) +
                               " m^2 still uncovered",
                           s);
      }
    };

    while (uncovered.area() > tolerance) {
      ++iterations;
      // p_b on ∂U, uniform by arc length (§5 [interpretation]). ∂U lies in the closed W, but grid
      // rounding may put p_b 0.5 nm outside W; such a p_b is redrawn and counted.
      geometry::Point border_point;
      if (border_sampling == "arc_length") {
        border_point = uncovered.random_border_point(rng);
      } else {
        const auto components = uncovered.component_regions();
        double total = 0;
        for (const auto& c : components) total += c.area();
        double pick = rng.uniform(0, total);
        std::size_t k = 0;
        while (k + 1 < components.size() && pick >= components[k].area()) pick -= components[k++].area();
        border_point = components[k].random_border_point(rng);
      }
      if (!input.index.contains(border_point)) {
        // Grid rounding: try the points 10 nm away along the axes before redrawing.
        for (const geometry::Point step : {geometry::Point{1e-8, 0}, {-1e-8, 0}, {0, 1e-8}, {0, -1e-8}})
          if (input.index.contains(border_point + step)) {
            border_point = border_point + step;
            ++border_nudged;
            break;
          }
      }
      if (!input.index.contains(border_point)) {
        fail(border_outside);
        // Many misses in a row mean U may hold a piece outside W (seen on dense.txt when slivers
        // were dropped with Region::drop_slivers: a hole of W became filled). U ⊂ W by definition,
        // so clip it back to W; counted in stats as u_repairs with the area removed.
        if (consecutive % 16 == 0) {
          const double before = uncovered.area();
          ++work.boolean_ops;
          drop_slivers_by_subtraction(uncovered.intersect(input.workspace.region), tolerance);
          ++u_repairs;
          u_repair_area += before - uncovered.area();
        }
        continue;
      }
      Region view;
      try {
        view = visible_region(border_point);
      } catch (const std::exception&) {
        fail(geometry_failures);  // Sect. 5.2: on a failed geometric operation draw again
        continue;
      }
      std::vector<geometry::Point> candidates = view.random_interior_points(rng, static_cast<std::size_t>(m));
      if (with_border_point) candidates.push_back(border_point);
      if (fallback_after > 0 && consecutive >= static_cast<std::uint64_t>(fallback_after)) {
        ++interior_fallbacks;
        for (const auto& q : uncovered.random_interior_points(rng, static_cast<std::size_t>(m))) candidates.push_back(q);
        candidates.push_back(border_point);
      }

      double best_gain = 0;
      geometry::Point best{};
      Region best_region;
      bool found = false;
      for (const auto& candidate : candidates) {
        if (!input.index.contains(candidate)) {
          ++samples_outside;
          continue;
        }
        Region seen;
        try {
          seen = visible_region(candidate);
        } catch (const std::exception&) {
          ++geometry_failures;
          continue;
        }
        const auto start = Clock::now();
        ++work.boolean_ops;
        const double gain = (seen & uncovered).area();  // copies the small operand, not U
        boolean_s += seconds_since(start);
        if (gain > best_gain) {  // strict: the first maximum in sampling order wins (§5 ties)
          best_gain = gain;
          best = candidate;
          best_region = std::move(seen);
          found = true;
        }
      }
      if (!found || best_gain <= tolerance) {
        // What is left may be only slivers that subtraction cannot remove (thinner than the
        // grid); then U is covered up to ε_A per component, as verify_coverage counts it. The
        // check needs all components of U, so it runs on every 8th failure in a row only.
        if (consecutive % 8 == 0) {
          drop_slivers_by_subtraction(uncovered, tolerance);
          // A component has at least 3 vertices, so U has at most |V(U)|/3 of them: if its area
          // exceeds that many ε_A, some component is larger than ε_A and the answer is no,
          // without computing the components again (at d = 1 m this check took most of the time).
          bool only_slivers =
              uncovered.area() <= tolerance * static_cast<double>(uncovered.vertex_count() / 3 + 1);
          if (only_slivers)
            for (const auto& c : uncovered.components()) only_slivers = only_slivers && geometry::area(c) <= tolerance;
          if (only_slivers) {
            sub_grid_remainder = 1;
            break;
          }
        }
        fail(no_gain);
        continue;
      }
      consecutive = 0;
      placement.guards.push_back(best);
      const auto start = Clock::now();
      ++work.boolean_ops;
      uncovered.subtract(best_region);  // U ← U \ visible(W, d, p*)
      // Slivers (≤ ε_A) are dropped at 64 guards and then each time the guard count has grown by
      // a quarter (at least 64), not after each guard: finding them needs the components of all of
      // U, so a fixed period made the whole run cost O(guards · |U|) (at d = 1 m on 2p04, 70 % of
      // the time went there). Until then a sliver only costs a wasted border draw; a run of
      // failures also triggers the cleanup.
      if (placement.guards.size() >= next_sliver_drop) {
        drop_slivers_by_subtraction(uncovered, tolerance);
        next_sliver_drop = placement.guards.size() + std::max<std::size_t>(64, placement.guards.size() / 4);
      }
      boolean_s += seconds_since(start);
    }
    placement.stats = stats();
    return placement;
  }
};

}  // namespace

std::unique_ptr<GuardPlanner> make_rds_planner() { return std::make_unique<RdsPlanner>(); }

}  // namespace vigil::planners
