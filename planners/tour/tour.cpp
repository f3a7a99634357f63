#include "planners/tour/tour.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/clock.hpp"
#include "distance/guard_distances.hpp"
#include "distance/tour.hpp"
#include "geometry/errors.hpp"
#include "geometry/region/region.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/registry.hpp"

namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Region;

struct Tour {
  std::vector<int> order;
  double length = 0;
};

// The inspection tour over `guards` exactly as the pipeline computes it (experiments/pipeline
// add_tour: dense distances with tangent pruning, distance::inspection_tour), optionally from a
// start order; `keep` receives the distances for the caller's shortest paths.
Tour tour_of(const geometry::VisibilityIndex& index, const std::vector<Point>& guards, tsp::LkOptions lk,
             std::unique_ptr<distance::GuardDistances>* keep = nullptr) {
  lk.lower_bound = false;  // the order does not depend on the bound (tsp/chained_lk.cpp)
  auto distances = std::make_unique<distance::GuardDistances>(index.mesh(), guards);
  const auto tour = distance::inspection_tour(*distances, lk);
  if (keep) *keep = std::move(distances);
  return {tour.order, tour.length};
}

// The point of `polyline` nearest to p (the polyline's first point when it is a single point).
Point nearest_on_polyline(const std::vector<Point>& polyline, Point p) {
  Point best = polyline.front();
  double best_d = geometry::distance(best, p);
  for (std::size_t s = 0; s + 1 < polyline.size(); ++s) {
    const Point a = polyline[s], b = polyline[s + 1];
    const Point ab = b - a;
    const double len2 = geometry::dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(geometry::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const Point q = a + t * ab;
    const double d = geometry::distance(q, p);
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

// What no guard sees, as clusters: components of it whose boxes meet, transitively, with their
// joint box and their total area. A connected piece of the unseen region lies in one cluster, so
// its area is at most the cluster's; that keeps the verifier's pieces within ε_A without relying
// on how a Boolean operation splits touching pieces into components (the components of one union
// were seen to touch: dense, d = 4, seed 3, steps = 5 failed verification when they were trusted).
struct Cluster {
  geometry::BBox box;
  double area = 0;
};
// The share of ε_A a cluster may reach: a margin for the grid rounding of the Boolean operations.
constexpr double kResidueShare = 0.9;

class TourPlanner final : public GuardPlanner {
 public:
  ParamSpecs param_specs() const override {
    return {
        {.name = "start",
         .default_value = "greedy",
         .choices = {"greedy", "bp"},
         .doc = "the planner whose verified set (its defaults, the job's seed) is the start (not in the paper; README "
                "'Beyond the paper')"},
        {.name = "rounds",
         .default_value = 4,
         .min = 0,
         .max = 100,
         .doc = "move / remove / re-tour rounds at most"},
        {.name = "steps",
         .default_value = 5,
         .min = 1,
         .max = 30,
         .doc = "candidate positions per guard and round: 1, 1/2, ..., 1/2^(steps-1) of the way to the shortest path "
                "between its tour neighbours"},
        {.name = "tsp_seed",
         .default_value = 1,
         .min = 0,
         .doc = "seed of the internal tours; keep it equal to the sweep's tsp.seed, so that the start and final tours "
                "are the pipeline's"},
        {.name = "tsp_kicks",
         .default_value = -1,
         .min = -1,
         .max = 1000000000,
         .doc = "kicks of the internal tours (-1: one per guard); keep it equal to the sweep's tsp.kicks"},
        {.name = "boundary",
         .default_value = 0.0,
         .doc = "BP's b for start = bp, filled in from the map's bp_boundary like BP's (<= 0: BP's own default)"},
    };
  }

  Placement place(const PlannerInput& input) const override {
    const std::string start_name = input.params["start"].get<std::string>();
    const int max_rounds = input.params["rounds"].get<int>();
    const int steps = input.params["steps"].get<int>();
    const double tol = input.params["area_tolerance"].get<double>();
    tsp::LkOptions lk;
    lk.seed = input.params["tsp_seed"].get<std::uint64_t>();
    lk.kicks = input.params["tsp_kicks"].get<long long>();
    const geometry::VisibilityIndex& index = input.index;
    WorkCounters work;
    nlohmann::json timing = nlohmann::json::object();
    nlohmann::json round_stats = nlohmann::json::array();

    // The start: a verified set of the start planner (its defaults, Part IV as it does by default).
    auto t0 = Clock::now();
    Params start_params = {{"area_tolerance", tol}};
    if (start_name == "bp" && input.params["boundary"].get<double>() > 0) start_params["boundary"] = input.params["boundary"];
    const PlanResult start = plan_guards(start_name, {input.workspace, index, input.range, start_params, input.seed});
    timing["start"] = seconds_since(t0);
    std::vector<Point> guards = start.placement.guards;

    t0 = Clock::now();
    std::unique_ptr<distance::GuardDistances> distances;
    Tour tour;
    try {
      tour = tour_of(index, guards, lk, &distances);
    } catch (const distance::DisconnectedWorkspace& e) {
      // Guards in different connected parts of W: there is no closed tour to shorten (the
      // pipeline's tour fails the same way), so the start set is the result.
      Placement placement;
      placement.guards = std::move(guards);
      placement.stats = work.to_json();
      placement.stats["start"] = start_name;
      placement.stats["start_guards"] = start.placement.guards.size();
      placement.stats["no_tour"] = e.what();
      placement.stats["fallback_to_start"] = true;
      placement.stats["start_stats"] = start.placement.stats;
      placement.stats["guards"] = placement.guards.size();
      timing["start_tour"] = seconds_since(t0);
      placement.stats["timing_s"] = timing;
      return placement;
    }
    const double start_length = tour.length;
    timing["start_tour"] = seconds_since(t0);

    // Views and the residue: what no guard sees (the start set's slivers, then each accepted
    // change's leftover), so that U_true ⊆ residue always. A change is accepted only while every
    // cluster of the residue stays within ε_A, hence the verifier's pieces (connected parts of
    // U_true) do too: every intermediate set is exactly covered.
    t0 = Clock::now();
    std::vector<geometry::Ring> rings;
    std::vector<Region> views;
    std::vector<geometry::BBox> boxes;
    auto view_of = [&](Point g) {
      ++work.visibility_queries;
      return index.visible(g, input.range);
    };
    for (const Point& g : guards) {
      rings.push_back(view_of(g));
      views.push_back(Region::from_ring(rings.back()));
      boxes.push_back(geometry::bbox(rings.back()));
    }
    std::vector<Cluster> residue;
    {
      Region unseen = input.workspace.region;
      unseen.subtract(Region::union_of(rings));
      work.boolean_ops += 2;
      for (const auto& component : unseen.components()) {
        Cluster part{{}, geometry::area(component)};
        for (const Point& p : component.outer) part.box.add(p);
        residue.push_back(part);
      }
    }
    timing["views"] = seconds_since(t0);

    std::vector<Point> best_guards = guards;
    double best_length = start_length;
    std::uint64_t moves_total = 0, removals_total = 0, rounds_done = 0;
    double moves_s = 0, tours_s = 0, candidate_distances_s = 0, residue_s = 0;
    for (int round = 0; round < max_rounds && guards.size() >= 3; ++round) {
      const auto round_start = Clock::now();
      const int n = static_cast<int>(guards.size());
      // Candidate positions: from g toward q, the point nearest to g on the shortest path between
      // its tour predecessor and successor (where the tour would run without the detour to g).
      std::vector<Point> points = guards;  // guard positions, then every candidate
      std::vector<std::vector<int>> candidates(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        const int i = tour.order[k], a = tour.order[(k + n - 1) % n], b = tour.order[(k + 1) % n];
        const auto path = distances->path(a, b);
        if (path.empty()) continue;
        const Point g = guards[i], q = nearest_on_polyline(path, g);
        double t = 1.0;
        for (int s = 0; s < steps; ++s, t *= 0.5) {
          const Point c = g + t * (q - g);
          if (c == g || !index.contains(c)) continue;
          candidates[i].push_back(static_cast<int>(points.size()));
          points.push_back(c);
        }
      }
      const auto distances_start = Clock::now();
      std::unique_ptr<distance::GuardDistances> all;
      try {
        all = std::make_unique<distance::GuardDistances>(index.mesh(), points, distance::RoadmapOptions{},
                                                         distance::DistanceStorage::on_demand);
      } catch (const geometry::OutsideWorkspace&) {  // a candidate the mesh puts outside W: no moves
        all.reset();
      }
      candidate_distances_s += seconds_since(distances_start);
      std::vector<int> at(static_cast<std::size_t>(n));  // guard -> its current point in `points`
      for (int i = 0; i < n; ++i) at[i] = i;
      std::vector<bool> alive(static_cast<std::size_t>(n), true);
      std::uint64_t moves = 0, removals = 0, rejected = 0;

      auto private_part = [&](int i) {
        std::vector<geometry::Ring> others;
        for (int j = 0; j < n; ++j)
          if (j != i && alive[j] && boxes[j].overlaps(boxes[i])) others.push_back(rings[j]);
        work.boolean_ops += 2;
        return views[i] - Region::union_of(others);
      };
      // A leftover joins every cluster whose box meets its own, transitively (touching shares a
      // point, so boxes meet), and is accepted only while that cluster's area stays within ε_A.
      auto accept_leftover = [&](const Region& leftover) {
        if (leftover.empty()) return true;
        const auto residue_start = Clock::now();
        struct Add { double& s; Clock::time_point t; ~Add() { s += seconds_since(t); } } add{residue_s, residue_start};
        Cluster grown{leftover.bbox(), leftover.area()};
        std::vector<bool> joined(residue.size(), false);
        for (bool again = true; again;) {
          again = false;
          for (std::size_t r = 0; r < residue.size(); ++r)
            if (!joined[r] && residue[r].box.overlaps(grown.box)) {
              joined[r] = true, again = true;
              grown.box.add({residue[r].box.xmin, residue[r].box.ymin});
              grown.box.add({residue[r].box.xmax, residue[r].box.ymax});
              grown.area += residue[r].area;
            }
        }
        if (grown.area > kResidueShare * tol) return false;
        std::vector<Cluster> kept;
        for (std::size_t r = 0; r < residue.size(); ++r)
          if (!joined[r]) kept.push_back(residue[r]);
        kept.push_back(grown);
        residue = std::move(kept);
        return true;
      };

      // In tour order: drop the guard if the others see all it sees, else move it to the first
      // candidate (farthest first) that shortens its two tour legs and still sees its private part.
      for (int k = 0; k < n; ++k) {
        const int i = tour.order[k];
        int a = -1, b = -1;
        for (int s = 1; s < n && a < 0; ++s)
          if (const int j = tour.order[(k + n - s) % n]; alive[j]) a = j;
        for (int s = 1; s < n && b < 0; ++s)
          if (const int j = tour.order[(k + s) % n]; alive[j]) b = j;
        if (a < 0 || b < 0 || a == b) break;  // fewer than three guards left
        const Region mine = private_part(i);
        if (mine.area() <= tol && accept_leftover(mine)) {
          alive[i] = false;
          ++removals;
          continue;
        }
        if (!all) continue;
        const double now = all->distance(at[a], at[i]) + all->distance(at[i], at[b]);
        for (const int c : candidates[i]) {
          const double then = all->distance(at[a], c) + all->distance(c, at[b]);
          if (!(then < now - 1e-6)) continue;
          geometry::Ring ring = view_of(points[c]);
          Region view = Region::from_ring(ring);
          const Region leftover = mine - view;
          ++work.boolean_ops;
          if (leftover.area() > tol || !accept_leftover(leftover)) {
            ++rejected;
            continue;
          }
          guards[i] = points[c];
          rings[i] = std::move(ring);
          views[i] = std::move(view);
          boxes[i] = geometry::bbox(rings[i]);
          at[i] = c;
          ++moves;
          break;
        }
      }
      moves_s += seconds_since(round_start);

      // The survivors in tour order, and LK from that order.
      const auto tour_start = Clock::now();
      std::vector<int> renumber(static_cast<std::size_t>(n), -1);
      std::vector<Point> kept;
      std::vector<geometry::Ring> kept_rings;
      std::vector<Region> kept_views;
      std::vector<geometry::BBox> kept_boxes;
      for (int i = 0; i < n; ++i)
        if (alive[i]) {
          renumber[i] = static_cast<int>(kept.size());
          kept.push_back(guards[i]);
          kept_rings.push_back(std::move(rings[i]));
          kept_views.push_back(std::move(views[i]));
          kept_boxes.push_back(boxes[i]);
        }
      tsp::LkOptions from_current = lk;
      for (const int i : tour.order)
        if (alive[i]) from_current.initial_tour.push_back(renumber[i]);
      guards = std::move(kept), rings = std::move(kept_rings), views = std::move(kept_views), boxes = std::move(kept_boxes);
      tour = tour_of(index, guards, from_current, &distances);
      tours_s += seconds_since(tour_start);
      ++rounds_done;
      moves_total += moves, removals_total += removals;
      round_stats.push_back({{"moves", moves}, {"removals", removals}, {"rejected", rejected},
                             {"guards", guards.size()}, {"length", tour.length}});
      const bool improved = tour.length < best_length;
      if (improved) best_guards = guards, best_length = tour.length;
      if (!improved || (moves == 0 && removals == 0)) break;
    }
    timing["moves"] = moves_s;
    timing["tours"] = tours_s;
    timing["candidate_distances"] = candidate_distances_s;
    timing["residue"] = residue_s;

    // The tour the pipeline will compute for the result (the same solver, budget and seed, from
    // scratch). Never worse than the start: otherwise the start set is returned.
    t0 = Clock::now();
    const double final_length = best_guards.size() == start.placement.guards.size() && best_guards == start.placement.guards
                                    ? start_length
                                    : tour_of(index, best_guards, lk).length;
    timing["final_tour"] = seconds_since(t0);
    // The residue rule keeps the set covered; the verifier has the last word (a failure here
    // would be a bug of ours, and returns the start set rather than an error).
    bool uncovered = false;
    if (best_guards != start.placement.guards) {
      t0 = Clock::now();
      uncovered = !geometry::verify_coverage(input.workspace, index, best_guards, input.range, tol).complete();
      timing["verify"] = seconds_since(t0);
    }
    const bool fallback = uncovered || final_length > start_length;

    Placement placement;
    placement.guards = fallback ? start.placement.guards : best_guards;
    placement.stats = work.to_json();
    placement.stats["start"] = start_name;
    placement.stats["start_guards"] = start.placement.guards.size();
    placement.stats["start_length"] = start_length;
    placement.stats["internal_length"] = best_length;
    placement.stats["final_length"] = fallback ? start_length : final_length;
    placement.stats["fallback_to_start"] = fallback;
    placement.stats["fallback_uncovered"] = uncovered;
    placement.stats["rounds"] = rounds_done;
    placement.stats["moves"] = moves_total;
    placement.stats["removals"] = removals_total;
    placement.stats["per_round"] = round_stats;
    placement.stats["guards"] = placement.guards.size();
    placement.stats["start_stats"] = start.placement.stats;  // its own timing_s inside
    placement.stats["timing_s"] = timing;
    return placement;
  }
};

}  // namespace

std::unique_ptr<GuardPlanner> make_tour_planner() { return std::make_unique<TourPlanner>(); }

}  // namespace vigil::planners
