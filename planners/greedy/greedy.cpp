#include "planners/greedy/greedy.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <queue>

#include "common/clock.hpp"
#include "common/random.hpp"
#include "geometry/region/region.hpp"
#include "geometry/visibility/coverage.hpp"
#include "planners/region_tools.hpp"

namespace vigil::planners {

namespace {

using geometry::Point;
using geometry::Region;

struct Candidate {
  Point at;
  Region view;      // visible(W, d, at), computed once
  Region in_u;      // view ∩ U when last evaluated
  std::size_t seen = 0;  // how many entries of the log of what left U in_u already excludes
  double gain = 0;  // |in_u|; U only shrinks, so this is an upper bound of the gain now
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
  // What left U, in order: each chosen guard's view ∩ U (its in_u, just evaluated) and the
  // slivers dropped. view ∩ U_now = in_u minus the entries since in_u was computed, so a
  // re-evaluation subtracts a few small regions, those whose boxes meet in_u, instead of
  // intersecting the view with all of U (whose tiles in the view's box at d = inf are most of
  // U: 58 % of greedy's time on pol01, d = inf, README "Beyond the paper").
  std::vector<Region> left_u;
  std::vector<geometry::BBox> left_box;
  std::vector<std::size_t> left_vertices;
  auto log_left = [&](Region r) {
    left_box.push_back(r.bbox());
    left_vertices.push_back(r.vertex_count());
    left_u.push_back(std::move(r));
  };
  // Incremental: slivers are dropped where U changed since the last drop
  // (Region::drop_small_parts_near_changes, RDS's drop): the components of all of U, every 64
  // guards and after every round, were 25 % of greedy's time on 2p04 at d = 5 (perf). A sliver
  // that meets a larger part's tile box survives that drop; a round that places no guard (its
  // samples all fell in such slivers) drops by components.
  if (options.incremental) uncovered.track_changes();
  auto drop_slivers = [&](bool by_components) {
    Region dropped;
    if (by_components || !options.incremental)
      dropped = drop_slivers_by_subtraction(uncovered, options.area_tolerance);
    else
      uncovered.drop_small_parts_near_changes(options.area_tolerance, &dropped);
    if (!dropped.empty()) log_left(std::move(dropped));
  };
  auto add_candidate = [&](Point g) -> std::size_t {
    if (!index.contains(g)) return kNone;
    ++work.visibility_queries;
    Candidate c{g, options.view ? options.view(g) : Region::from_ring(index.visible(g, range)), {}, left_u.size(), 0};
    ++work.boolean_ops;
    c.in_u = c.view;
    // U windowed to the view's box (Region::intersect_near): the repair's U starts untiled, one
    // region of thousands of vertices in hundreds of components, and its first round intersected
    // every candidate's view with all of it (19 % of BP's process on rus06 at d = 20, issue 11 §1).
    c.in_u.intersect_near(uncovered);
    c.gain = c.in_u.area();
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
  int idle_rounds = 0;
  while (uncovered.area() > options.area_tolerance) {
    if (++rounds > static_cast<std::uint64_t>(options.max_rounds))
      throw PlannerError(options.name + ": " + std::to_string(options.max_rounds) + " rounds, " + std::to_string(uncovered.area()) +
                             " m^2 still uncovered",
                         {{"guards", guards.size()}});
    // Dual samples: points of U, and for each, candidate guards that see it.
    const std::size_t guards_before = guards.size();
    const std::vector<Point> dual = uncovered.random_interior_points(rng, static_cast<std::size_t>(options.samples));
    std::vector<std::size_t> own;  // each dual sample's own candidate (the sample as a guard)
    std::vector<std::size_t> drawn;  // this round's candidates (options.view only)
    for (const Point& q : dual) {
      own.push_back(add_candidate(q));
      if (options.view && own.back() != kNone) drawn.push_back(own.back());
      if (options.candidates == 0 || !index.contains(q)) continue;
      ++work.visibility_queries;
      const Region seen_from_q = Region::from_ring(index.visible(q, range));
      for (const Point& g : seen_from_q.random_interior_points(rng, static_cast<std::size_t>(options.candidates))) {
        const std::size_t c = add_candidate(g);
        if (options.view && c != kNone) drawn.push_back(c);
      }
    }
    // With options.view a sample need not lie in its own candidate's view (a robust view can
    // miss the point it was drawn at): a sample counts while some candidate of this round sees it.
    std::vector<char> counts(dual.size(), 0);
    if (options.view)
      for (std::size_t i = 0; i < dual.size(); ++i)
        for (const std::size_t c : drawn)
          if (pool[c].view.locate(dual[i]) > 0) {
            counts[i] = 1;
            break;
          }
    // Lazy greedy until every dual sample of this round is seen. A sample in U is seen by its
    // own candidate, which keeps a gain while its neighbourhood is uncovered; a sample whose own
    // candidate fell to ε_A lies in a sliver and no longer counts.
    auto unseen = [&] {
      for (std::size_t i = 0; i < dual.size(); ++i) {
        if (options.view) {
          if (counts[i] && uncovered.locate(dual[i]) > 0) return true;
        } else if (own[i] != kNone && !pool[own[i]].discarded && uncovered.locate(dual[i]) > 0) {
          return true;
        }
      }
      return false;
    };
    while (!heap.empty() && unseen()) {
      const std::size_t top = heap.top();
      heap.pop();
      Candidate& c = pool[top];
      ++evaluations;
      ++work.boolean_ops;
      // Subtract what left U since, or intersect with U when that is less work (Clipper's cost
      // grows with the vertices it is given: a candidate stale for many guards at d = inf on
      // 2p01 meets hundreds of entries).
      const geometry::BBox box = c.in_u.bbox();
      std::size_t pending = 0;
      for (std::size_t t = c.seen; t < left_u.size(); ++t)
        if (left_box[t].overlaps(box)) pending += left_vertices[t];
      ++work.boolean_ops;
      if (pending > uncovered.vertex_count()) {
        c.in_u.intersect_near(uncovered);
      } else if (!options.incremental) {
        for (std::size_t t = c.seen; t < left_u.size(); ++t)
          if (left_box[t].overlaps(box)) c.in_u.subtract(left_u[t]);
      } else {
        // One operation for all of them (Region::subtract_all): the entries are pieces of U that
        // left it at different times, so their interiors are disjoint and Clipper has no
        // intersections between them to find.
        // Entries that do not meet in_u itself (Region::interiors_disjoint) stay out of it.
        std::vector<const Region*> since;
        for (std::size_t t = c.seen; t < left_u.size(); ++t)
          if (left_box[t].overlaps(box) && !c.in_u.interiors_disjoint(left_u[t])) since.push_back(&left_u[t]);
        if (!since.empty()) c.in_u.subtract_all(since);
      }
      c.seen = left_u.size();
      c.gain = c.in_u.area();
      if (c.gain <= options.area_tolerance) {  // gains only fall: never useful again
        c.discarded = true;
        c.in_u = Region();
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
      log_left(std::move(c.in_u));
      c.in_u = Region();
      if (++since_slivers % 64 == 0) drop_slivers(false);
    }
    drop_slivers(guards.size() == guards_before);
    idle_rounds = guards.size() == guards_before ? idle_rounds + 1 : 0;
    if (options.max_idle_rounds > 0 && idle_rounds >= options.max_idle_rounds &&
        uncovered.area() > options.area_tolerance) {
      cover.stopped_idle = true;
      cover.left = std::move(uncovered);
      break;
    }
  }
  cover.candidates = pool.size();
  for (const std::size_t i : chosen) cover.views.push_back(std::move(pool[i].view));
  return cover;
}

namespace {

// The guard set after greedy, with what each guard alone sees (its private part) kept up to date
// under removals and additions: pruning and the 2-for-1 swaps below both ask "what does this
// guard (or pair) see that no other guard does", and the answer is computed by subtracting from
// its view only the views that meet what is left of it, nearest guards first. The first version
// united every view whose box met the guard's (all of them at d = inf): 83 % of greedy's time on
// 2p01, d = inf (README "Beyond the paper", the profile).
double dist2(Point a, Point b) { return geometry::dot(a - b, a - b); }

class GuardSet {
 public:
  GuardSet(std::vector<Point> at, std::vector<Region> views, double tol)
      : at_(std::move(at)), views_(std::move(views)), tol_(tol) {
    for (const Region& v : views_) boxes_.push_back(v.bbox());
    alive_.assign(at_.size(), true);
    private_.resize(at_.size());
    part_boxes_.resize(at_.size());
    clean_.assign(at_.size(), false);
    shrunk_.assign(at_.size(), false);
    generation_.assign(at_.size(), 0);
  }
  std::size_t size() const { return at_.size(); }
  bool alive(std::size_t i) const { return alive_[i]; }
  Point at(std::size_t i) const { return at_[i]; }
  const Region& view(std::size_t i) const { return views_[i]; }

  // `region` minus every alive view except those of `excluded`, nearest to `centre` first; stops
  // as soon as what is left is at most ε_A (then the caller only needs to know that). One view at
  // a time: subtracting them in batches of 2, 4, 8, ... (Region::subtract_all) made pruning on
  // 2p01 at d = inf 2-4 times slower, as Clipper then also intersects the overlapping views with
  // each other, where one at a time each meets only what is left of the region.
  Region seen_by_none_else(Region region, Point centre, std::size_t excluded_a, std::size_t excluded_b,
                           WorkCounters& work) const {
    geometry::BBox box = region.bbox();
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t j = 0; j < at_.size(); ++j)
      if (alive_[j] && j != excluded_a && j != excluded_b && boxes_[j].overlaps(box))
        near.push_back({dist2(at_[j], centre), j});
    std::sort(near.begin(), near.end());
    for (const auto& [d2, j] : near) {
      if (!boxes_[j].overlaps(box)) continue;
      // Most views whose box meets the part do not meet the part itself (~70 % on 2p01 at
      // d = inf); an exact test on the edges near it is far cheaper than Clipper's operation.
      if (region.interiors_disjoint(views_[j])) continue;
      ++work.boolean_ops;
      region.subtract_near(views_[j]);
      if (region.area() <= tol_) return Region();
      box = region.bbox();
    }
    return region;
  }
  // What guard i alone sees (empty when at most ε_A), recomputed only after a change near it.
  const Region& private_part(std::size_t i, WorkCounters& work) {
    if (!clean_[i]) {
      private_[i] = seen_by_none_else(views_[i], at_[i], i, i, work);
      part_boxes_[i] = private_[i].bbox();
      clean_[i] = true, shrunk_[i] = false, ++generation_[i];
    }
    return private_[i];
  }
  // The private part, or the one last computed if only removals came near guard i since: those
  // can only grow it, so the old part is a subset of the current one, and a subset is all that a
  // new guard's first test needs (a guard that does not see all of it does not see the current
  // part either). Recomputing every part a removal touched (at d = inf, every part) was 40 % of
  // the swap pass on 2p01 at d = inf, drawing their anchors again 44 % on 2p04 at d = 5; on 2p01
  // most parts are still recomputed, as nearly every new guard's view meets their boxes.
  const Region& part_or_subset(std::size_t i, WorkCounters& work) {
    return shrunk_[i] || generation_[i] == 0 ? private_part(i, work) : private_[i];
  }
  // The private part as last computed, perhaps before changes nearby: the swaps' filters use it
  // (anchors, the first test of a new guard), never a decision that coverage rests on. Recomputing
  // every part whose view box met a change (all of them at d = inf) was 61 % of greedy's time on
  // 2p01, d = inf (perf).
  const Region& last_private_part(std::size_t i, WorkCounters& work) {
    return generation_[i] > 0 ? private_[i] : private_part(i, work);
  }
  // Counts the recomputations of guard i's private part (what is drawn in it goes stale with it).
  std::uint64_t generation(std::size_t i) const { return generation_[i]; }
  void remove(std::size_t i) {
    alive_[i] = false;
    touch(boxes_[i], false);
  }
  std::size_t add(Point g, Region view) {
    at_.push_back(g);
    boxes_.push_back(view.bbox());
    views_.push_back(std::move(view));
    alive_.push_back(true);
    private_.emplace_back();
    part_boxes_.emplace_back();
    clean_.push_back(false);
    shrunk_.push_back(false);
    generation_.push_back(0);
    touch(boxes_.back(), true);
    return at_.size() - 1;
  }
  std::vector<Point> alive_guards() const {
    std::vector<Point> out;
    for (std::size_t i = 0; i < at_.size(); ++i)
      if (alive_[i]) out.push_back(at_[i]);
    return out;
  }

 private:
  // A guard's private part can change only if its view meets the view that came or went; it can
  // shrink only if a view came, and a part known exactly only if the view that came meets the
  // part itself (at d = inf every view's box meets every other's, but few meet a private part).
  void touch(const geometry::BBox& box, bool added) {
    for (std::size_t k = 0; k < at_.size(); ++k) {
      if (!boxes_[k].overlaps(box)) continue;
      if (added && clean_[k] && !part_boxes_[k].overlaps(box)) continue;
      clean_[k] = false;
      if (added) shrunk_[k] = true;
    }
  }
  std::vector<Point> at_;
  std::vector<Region> views_;
  std::vector<geometry::BBox> boxes_;
  std::vector<bool> alive_;
  std::vector<Region> private_;
  std::vector<geometry::BBox> part_boxes_;  // of private_, as last computed
  std::vector<bool> clean_;
  std::vector<bool> shrunk_;  // a view came near guard i since its part was computed
  std::vector<std::uint64_t> generation_;
  double tol_;
};

struct Improvement {
  std::vector<Point> guards;
  std::uint64_t pruned = 0, swaps = 0, tries = 0;
  bool fallback = false;
  double prune_s = 0, swap_s = 0, verify_s = 0;
};

// Prune, then swap two guards for one. Pruning: a guard whose private part is empty (≤ ε_A) adds
// nothing; the last chosen (smallest gains) are tried first. Swap: guards i and j can both go if
// one new guard g sees P = (view_i ∪ view_j) minus every other view, exactly (|P \ view_g| ≤ ε_A,
// the test pruning uses). g must lie in vis(p) for every p of P, so g is drawn in the
// intersection of the visibility regions of a few points of P (the dual of "candidates drawn in a
// sample's visibility region" above), and pairs are first filtered by one anchor point in each
// private part: if no point sees both anchors, no g exists. Each accepted change keeps W covered.
Improvement improve(const PlannerInput& input, GreedyCover& cover, bool prune, int partners, int candidates,
                    int anchors_per_part, double tol, Rng& rng, WorkCounters& work) {
  Improvement out;
  if (!prune || cover.guards.size() < 2) {
    out.guards = cover.guards;
    return out;
  }
  auto phase = Clock::now();
  GuardSet set(cover.guards, std::move(cover.views), tol);
  for (std::size_t i = set.size(); i-- > 0;)
    if (set.private_part(i, work).empty()) set.remove(i), ++out.pruned;
  out.prune_s = seconds_since(phase);
  if (partners == 0) {
    out.guards = set.alive_guards();
    return out;
  }
  phase = Clock::now();
  const std::vector<Point> pruned_guards = set.alive_guards();

  auto visible_region = [&](Point p) -> std::optional<Region> {
    if (!input.index.contains(p)) return std::nullopt;
    ++work.visibility_queries;
    return Region::from_ring(input.index.visible(p, input.range));
  };
  // A few anchor points per private part, drawn when the part is computed, and the region that
  // sees all of them: a new guard that sees the private part must lie in it.
  struct Anchor {
    std::uint64_t generation = 0;
    std::optional<Region> seen_from;  // empty when an anchor is not a point of W (grid rounding)
  };
  std::vector<std::optional<Anchor>> anchors;
  auto anchor_of = [&](std::size_t i) -> const std::optional<Region>& {
    const Region& part = set.last_private_part(i, work);
    auto& a = anchors[i];
    if (!a || a->generation != set.generation(i)) {
      a = Anchor{set.generation(i), std::nullopt};
      for (const Point& p : part.random_interior_points(rng, static_cast<std::size_t>(anchors_per_part))) {
        auto seen = visible_region(p);
        if (!seen) continue;
        ++work.boolean_ops;
        a->seen_from = a->seen_from ? (*a->seen_from & *seen) : std::move(*seen);
      }
    }
    return a->seen_from;
  };
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!set.alive(i)) continue;
    // Additions elsewhere may have emptied i's private part (removals only grow it).
    if (set.part_or_subset(i, work).empty() && set.private_part(i, work).empty()) {
      set.remove(i), ++out.pruned;
      continue;
    }
    anchors.resize(set.size());
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t j = 0; j < set.size(); ++j)
      if (j != i && set.alive(j)) near.push_back({dist2(set.at(i), set.at(j)), j});
    const std::size_t keep = std::min(near.size(), static_cast<std::size_t>(partners));
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end());
    near.resize(keep);
    for (const auto& [d2, j] : near) {
      if (set.last_private_part(j, work).empty()) continue;
      const auto& ai = anchor_of(i);
      const auto& aj = anchor_of(j);
      if (!ai || !aj) continue;
      ++work.boolean_ops;
      const Region where = *ai & *aj;
      if (where.area() <= tol) continue;
      ++out.tries;
      // A candidate must see both private parts (small, cached) before the pair's joint
      // private part P, which also holds what only i and j see, is computed and tested.
      const Region& part_i = set.part_or_subset(i, work);
      const Region& part_j = set.last_private_part(j, work);
      bool swapped = false;
      for (const Point& g : where.random_interior_points(rng, static_cast<std::size_t>(candidates))) {
        auto view = visible_region(g);
        if (!view) continue;
        work.boolean_ops += 2;
        if ((part_i - *view).area() + (part_j - *view).area() > tol) continue;
        // The exact test: P \ view_g = ((view_i ∪ view_j) \ view_g) minus the other views, on
        // the current set (part_j may be stale, it only filters).
        work.boolean_ops += 2;
        const Region left = set.seen_by_none_else((set.view(i) | set.view(j)).subtract(*view),
                                                  0.5 * (set.at(i) + set.at(j)), i, j, work);
        if (left.area() > tol) continue;
        set.remove(i), set.remove(j);
        set.add(g, std::move(*view));
        ++out.swaps;
        swapped = true;
        break;
      }
      if (swapped) break;
    }
  }
  out.guards = set.alive_guards();
  out.swap_s = seconds_since(phase);
  phase = Clock::now();
  // The swaps' own check is the pruning's; the verifier decides (a residue of one change that
  // touched a sliver left by another could in principle exceed ε_A together): if it disagrees,
  // the pruned set is returned.
  // The job's memo (if any) lets plan_guards' final check of the same set reuse this one.
  const auto report = input.coverage_memo
                          ? input.coverage_memo->verify(input.workspace, input.index, out.guards, input.range, tol)
                          : geometry::verify_coverage(input.workspace, input.index, out.guards, input.range, tol);
  if (!report.complete())
    out.guards = pruned_guards, out.fallback = true;
  out.verify_s = seconds_since(phase);
  return out;
}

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
         .default_value = 3,
         .min = 0,
         .max = 10000,
         .doc = "guard candidates drawn in each sample's visibility region, besides the sample itself"},
        {.name = "prune", .default_value = true, .doc = "drop guards whose whole view the other guards see"},
        {.name = "swap_partners",
         .default_value = 6,
         .min = 0,
         .max = 10000,
         .doc = "after pruning, try to replace each guard and one of its this many nearest guards by one new guard that sees what only the two see (0: off; needs prune)"},
        {.name = "swap_candidates",
         .default_value = 10,
         .min = 1,
         .max = 10000,
         .doc = "new guards drawn per pair in the region that sees sample points of the pair's joint private part"},
        {.name = "swap_anchors",
         .default_value = 12,
         .min = 1,
         .max = 1000,
         .doc = "points drawn in each guard's private part; a pair is tried only where some point sees all of both guards'"},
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
    const int swap_partners = input.params["swap_partners"].get<int>();
    const int swap_candidates = input.params["swap_candidates"].get<int>();
    const int swap_anchors = input.params["swap_anchors"].get<int>();
    const double tol = input.params["area_tolerance"].get<double>();

    const auto start = Clock::now();
    Rng rng(input.seed);
    WorkCounters work;
    Region uncovered = input.workspace.region;  // U ← W
    drop_slivers_by_subtraction(uncovered, tol);
    GreedyOptions options;
    options.samples = samples;
    options.candidates = per_sample;
    options.max_rounds = max_rounds;
    options.area_tolerance = tol;
    options.name = "greedy";
    options.incremental = true;
    GreedyCover cover = cover_greedily(input.index, input.range, std::move(uncovered), options, rng, work);
    std::vector<Point>& guards = cover.guards;

    // Pruning: a guard whose view the other guards see entirely adds nothing; the last chosen
    // (smallest gains) are tried first. Each removal keeps W covered, so the result stays exact.
    const double cover_s = seconds_since(start);
    Improvement improved = improve(input, cover, prune, swap_partners, swap_candidates, swap_anchors, tol, rng, work);
    guards = std::move(improved.guards);

    Placement placement;
    placement.guards = std::move(guards);
    placement.stats = work.to_json();
    placement.stats["rounds"] = cover.rounds;
    placement.stats["candidates"] = cover.candidates;
    placement.stats["evaluations"] = cover.evaluations;
    placement.stats["pruned"] = improved.pruned;
    placement.stats["swaps"] = improved.swaps;
    placement.stats["swap_tries"] = improved.tries;
    placement.stats["swap_fallback"] = improved.fallback;
    placement.stats["guards"] = placement.guards.size();
    placement.stats["timing_s"] = {{"cover", cover_s},
                                   {"prune", improved.prune_s},
                                   {"swap", improved.swap_s},
                                   {"verify", improved.verify_s},
                                   {"total", seconds_since(start)}};
    return placement;
  }
};

}  // namespace

std::unique_ptr<GuardPlanner> make_greedy_planner() { return std::make_unique<GreedyPlanner>(); }

}  // namespace vigil::planners
