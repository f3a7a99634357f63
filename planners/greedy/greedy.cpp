#include "planners/greedy/greedy.hpp"

#include <algorithm>
#include <chrono>
#include <queue>

#include "common/clock.hpp"
#include "common/random.hpp"
#include "geometry/region/region.hpp"
#include "planners/region_tools.hpp"

namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Region;

struct Candidate {
  Point at;
  Region view;      // visible(W, d, at), computed once
  double gain = 0;  // |view ∩ U| when last evaluated; U only shrinks, so this is an upper bound
  bool discarded = false;  // its gain fell to ε_A: it can never be useful again
};

// Max-heap order on (gain, earlier index first), so that ties never depend on the heap's layout.
struct ByGain {
  const std::vector<Candidate>* pool;
  bool operator()(std::size_t a, std::size_t b) const {
    const double ga = (*pool)[a].gain, gb = (*pool)[b].gain;
    return ga != gb ? ga < gb : a > b;
  }
};

}  // namespace

GreedyCover cover_greedily(const geometry::VisibilityIndex& index, const geometry::RangeModel& range,
                           Region uncovered, const GreedyOptions& options, Rng& rng, WorkCounters& work) {
  std::vector<Candidate> pool;
  std::priority_queue<std::size_t, std::vector<std::size_t>, ByGain> heap(ByGain{&pool});
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  auto add_candidate = [&](Point g) -> std::size_t {
    if (!index.contains(g)) return kNone;
    ++work.visibility_queries;
    Candidate c{g, Region::from_ring(index.visible(g, range)), 0};
    ++work.boolean_ops;
    c.gain = (c.view & uncovered).area();
    if (c.gain <= options.area_tolerance) return kNone;
    pool.push_back(std::move(c));
    heap.push(pool.size() - 1);
    return pool.size() - 1;
  };

  GreedyCover cover;
  std::vector<Point>& guards = cover.guards;
  std::vector<std::size_t> chosen;  // pool indices of the guards
  std::uint64_t& rounds = cover.rounds;
  std::uint64_t& evaluations = cover.evaluations;
  std::uint64_t since_slivers = 0;
  while (uncovered.area() > options.area_tolerance) {
    if (++rounds > static_cast<std::uint64_t>(options.max_rounds))
      throw PlannerError(options.name + ": " + std::to_string(options.max_rounds) + " rounds, " + std::to_string(uncovered.area()) +
                             " m^2 still uncovered",
                         {{"guards", guards.size()}});
    // Dual samples: points of U, and for each, candidate guards that see it.
    const std::vector<Point> dual = uncovered.random_interior_points(rng, static_cast<std::size_t>(options.samples));
    std::vector<std::size_t> own;  // each dual sample's own candidate (the sample as a guard)
    for (const Point& q : dual) {
      own.push_back(add_candidate(q));
      if (options.candidates == 0 || !index.contains(q)) continue;
      ++work.visibility_queries;
      const Region seen_from_q = Region::from_ring(index.visible(q, range));
      for (const Point& g : seen_from_q.random_interior_points(rng, static_cast<std::size_t>(options.candidates)))
        add_candidate(g);
    }
    // Lazy greedy until every dual sample of this round is seen. A sample in U is seen by its
    // own candidate, which keeps a gain while its neighbourhood is uncovered; a sample whose own
    // candidate fell to ε_A lies in a sliver and no longer counts.
    auto unseen = [&] {
      for (std::size_t i = 0; i < dual.size(); ++i)
        if (own[i] != kNone && !pool[own[i]].discarded && uncovered.locate(dual[i]) > 0) return true;
      return false;
    };
    while (!heap.empty() && unseen()) {
      const std::size_t top = heap.top();
      heap.pop();
      Candidate& c = pool[top];
      ++evaluations;
      ++work.boolean_ops;
      c.gain = (c.view & uncovered).area();
      if (c.gain <= options.area_tolerance) {  // gains only fall: never useful again
        c.discarded = true;
        continue;
      }
      if (!heap.empty() && c.gain < pool[heap.top()].gain) {
        heap.push(top);  // another candidate may be better now
        continue;
      }
      guards.push_back(c.at);
      chosen.push_back(top);
      ++work.boolean_ops;
      uncovered.subtract(c.view);
      if (++since_slivers % 64 == 0) drop_slivers_by_subtraction(uncovered, options.area_tolerance);
    }
    drop_slivers_by_subtraction(uncovered, options.area_tolerance);
  }
  cover.candidates = pool.size();
  for (const std::size_t i : chosen) cover.views.push_back(std::move(pool[i].view));
  return cover;
}

namespace {

class GreedyPlanner final : public GuardPlanner {
 public:
  ParamSpecs param_specs() const override {
    return {
        {.name = "samples",
         .default_value = 20,
         .min = 1,
         .max = 10000,
         .doc = "points drawn uniformly in the uncovered region U per round (not in the paper; README 'Beyond the paper')"},
        {.name = "candidates",
         .default_value = 10,
         .min = 0,
         .max = 10000,
         .doc = "guard candidates drawn in each sample's visibility region, besides the sample itself"},
        {.name = "prune", .default_value = true, .doc = "drop guards whose whole view the other guards see"},
        {.name = "max_rounds",
         .default_value = 100000,
         .min = 1,
         .max = 10000000,
         .doc = "rounds before the planner gives up"},
    };
  }

  Placement place(const PlannerInput& input) const override {
    const int samples = input.params["samples"].get<int>();
    const int per_sample = input.params["candidates"].get<int>();
    const bool prune = input.params["prune"].get<bool>();
    const int max_rounds = input.params["max_rounds"].get<int>();
    const double tol = input.params["area_tolerance"].get<double>();

    const auto start = Clock::now();
    Rng rng(input.seed);
    WorkCounters work;
    Region uncovered = input.workspace.region;  // U ← W
    drop_slivers_by_subtraction(uncovered, tol);
    GreedyCover cover = cover_greedily(input.index, input.range, std::move(uncovered),
                                       {samples, per_sample, max_rounds, tol, "greedy"}, rng, work);
    std::vector<Point>& guards = cover.guards;

    // Pruning: a guard whose view the other guards see entirely adds nothing; the last chosen
    // (smallest gains) are tried first. Each removal keeps W covered, so the result stays exact.
    std::uint64_t pruned = 0;
    if (prune && guards.size() > 1) {
      std::vector<bool> alive(guards.size(), true);
      for (std::size_t i = guards.size(); i-- > 0;) {
        const Region& view = cover.views[i];
        const geometry::BBox box = view.bbox();
        std::vector<geometry::Ring> others;
        for (std::size_t j = 0; j < guards.size(); ++j)
          if (j != i && alive[j] && cover.views[j].bbox().overlaps(box))
            for (auto& ring : cover.views[j].rings()) others.push_back(std::move(ring));
        ++work.boolean_ops;
        if ((view - Region::union_of(others)).area() <= tol) alive[i] = false, ++pruned;
      }
      std::vector<Point> kept;
      for (std::size_t i = 0; i < guards.size(); ++i)
        if (alive[i]) kept.push_back(guards[i]);
      guards = std::move(kept);
    }

    Placement placement;
    placement.guards = std::move(guards);
    placement.stats = work.to_json();
    placement.stats["rounds"] = cover.rounds;
    placement.stats["candidates"] = cover.candidates;
    placement.stats["evaluations"] = cover.evaluations;
    placement.stats["pruned"] = pruned;
    placement.stats["guards"] = placement.guards.size();
    placement.stats["timing_s"] = {{"total", seconds_since(start)}};
    return placement;
  }
};

}  // namespace

std::unique_ptr<GuardPlanner> make_greedy_planner() { return std::make_unique<GreedyPlanner>(); }

}  // namespace vigil::planners
