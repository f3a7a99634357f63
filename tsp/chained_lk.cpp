#include "tsp/chained_lk.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/clock.hpp"
#include "common/random.hpp"
#include "tsp/coincident.hpp"
#include "tsp/held_karp.hpp"
#include "tsp/neighbours.hpp"
#include "tsp/one_tree.hpp"
#include "tsp/or_opt.hpp"
#include "tsp/two_level_tour.hpp"

namespace vigil::tsp {

namespace {

// The tour as an array `order` (position -> node) with its inverse `pos`. A 2-opt flip reverses
// the shorter of the two paths it could reverse, so it costs at most n/2 swaps; every flip is
// logged so that a rejected kick can be rolled back exactly.
class ArrayTour {
 public:
  explicit ArrayTour(const std::vector<int>& order) : order_(order), pos_(order.size()), n_(static_cast<int>(order.size())) {
    for (int i = 0; i < n_; ++i) pos_[order_[i]] = i;
  }
  int size() const { return n_; }
  int next(int v) const {
    const int p = pos_[v] + 1;
    return order_[p == n_ ? 0 : p];
  }
  int prev(int v) const {
    const int p = pos_[v];
    return order_[p == 0 ? n_ - 1 : p - 1];
  }
  // True when b lies on the forward path from a to c (ends included).
  bool between(int a, int b, int c) const {
    const int pa = pos_[a], pb = pos_[b], pc = pos_[c];
    if (pa <= pc) return pa <= pb && pb <= pc;
    return pb >= pa || pb <= pc;
  }
  // A linear order of the nodes along the tour (array position): for sorting.
  bool precedes(int u, int v) const { return pos_[u] < pos_[v]; }
  const std::vector<int>& order() const { return order_; }

  // Reverses the array-forward path a..b (a and b included). As a cycle this equals reversing
  // the complementary path, which is done instead when shorter; returns true in that case.
  bool reverse_path(int a, int b) {
    int i = pos_[a], j = pos_[b];
    int len = j - i;
    if (len < 0) len += n_;
    len += 1;
    const bool complement = 2 * len > n_;
    if (complement) {
      i = j + 1 == n_ ? 0 : j + 1;
      j = pos_[a] == 0 ? n_ - 1 : pos_[a] - 1;
      len = n_ - len;
    }
    if (i <= j) {
      // No wrap-around: reverse the run in place, then rewrite its positions (fewer memory
      // operations per node than swapping pairs in both arrays).
      std::reverse(order_.begin() + i, order_.begin() + j + 1);
      for (int k = i; k <= j; ++k) pos_[order_[k]] = k;
      return complement;
    }
    for (int s = 0; s < len / 2; ++s) {
      const int u = order_[i], v = order_[j];
      order_[i] = v;
      pos_[v] = i;
      order_[j] = u;
      pos_[u] = j;
      if (++i == n_) i = 0;
      if (--j < 0) j = n_ - 1;
    }
    return complement;
  }

 private:
  std::vector<int> order_, pos_;
  int n_;
};

// The costs as the search asks for them: EUC_2D (every TSPLIB instance in ../shared and the
// generated ones) evaluated here, inline, by the same expression as CostFunction's, so every cost
// and every tour is the same; any other metric through CostFunction. The call into CostFunction was
// not inlined and took 13-16 % of the search (perf on fnl4461 and u20000).
// With penalties pi (LkOptions::penalised_search) the cost is c(i,j) + pi_i + pi_j.
class SearchCost {
 public:
  SearchCost(const CostFunction& cost, const std::vector<double>& pi)
      : cost_(cost),
        points_(cost.metric() == Metric::Euc2D ? cost.points().data() : nullptr),
        pi_(pi.empty() ? nullptr : pi.data()) {}
#if defined(__GNUC__)
  [[gnu::always_inline]]
#endif
  double operator()(int i, int j) const {
    const double c = plain(i, j);
    return pi_ != nullptr ? c + pi_[i] + pi_[j] : c;
  }

 private:
#if defined(__GNUC__)
  [[gnu::always_inline]]
#endif
  double plain(int i, int j) const {
    if (points_ != nullptr) {
      const double dx = points_[i].x - points_[j].x, dy = points_[i].y - points_[j].y;
      // floor(r + 0.5) by truncation to an integer: the same value for r >= 0 (solve_tsp has
      // refused costs above 2^53 / n before a search starts, so the cast cannot overflow), one
      // conversion instead of the bit masks std::floor compiles to without SSE4.1 (3 % of the
      // search's CPU on rw1621, fnl4461, u2000, c2000; tours identical).
      return static_cast<double>(static_cast<long long>(std::sqrt(dx * dx + dy * dy) + 0.5));
    }
    return cost_(i, j);
  }

  const CostFunction& cost_;
  const Point* points_;
  const double* pi_;
};

// When the solve started, by the wall clock and by this process's CPU clock, and its time limit
// in the one of the two that LkOptions::cpu_clock picks.
struct Budget {
  Clock::time_point wall_start = Clock::now();
  double cpu_start = process_cpu_seconds();
  double limit = 0;  // <= 0: none
  bool cpu = false;
  double elapsed() const { return cpu ? process_cpu_seconds() - cpu_start : seconds_since(wall_start); }
  bool over() const { return limit > 0 && elapsed() > limit; }
};

// The search, over either tour representation: ArrayTour or TwoLevelTour (tsp/two_level_tour.hpp),
// which share next, prev, between, precedes, reverse_path and order.
template <class Tour>
class ChainedLk {
 public:
  // `pi` empty, or the penalties of a penalised search (its costs c + pi_i + pi_j, `cand` sorted
  // by them; penalised_lists below).
  ChainedLk(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& cand, const std::vector<int>& start,
            const LkOptions& options, const std::vector<double>& pi = {})
      : d_(cost, pi),
        cand_(cand),
        tour_(start),
        n_(cost.size()),
        max_depth_(std::max(1, options.max_depth)),
        mak_morton_from_(std::max(0, options.mak_morton_from)),
        or_opt_(options.or_opt),
        rng_(options.seed),
        queued_(static_cast<std::size_t>(n_), 0) {
    // Every tour's penalised length is its length plus 2 sum(pi); exact when pi is quantised
    // (quantised_penalties) and the costs integral.
    for (double p : pi) offset_ += 2 * p;
    length_ = tour_length(cost, start) + offset_;
    eps_ = 1e-9 * std::max(1.0, length_ / n_);
  }

  double length() const { return length_ - offset_; }
  std::vector<int> order() const { return tour_.order(); }
  // An end for the search (the caller's time limit): the queue stops being worked once it has
  // passed. Every move applied so far shortened the tour, so the tour stays valid.
  void set_budget(const Budget& budget) { budget_ = budget; }

  // Lin-Kernighan from every node until no improving move is left (don't-look bits as a queue).
  void optimise_all() {
    std::vector<int> nodes(static_cast<std::size_t>(n_));
    std::iota(nodes.begin(), nodes.end(), 0);
    for (int i = n_ - 1; i > 0; --i) std::swap(nodes[i], nodes[rng_.below(static_cast<std::uint64_t>(i) + 1)]);
    for (int v : nodes) push(v);
    keep_log_ = false;
    run_queue();
  }

  // One step of the chain: double-bridge kick, LK repair, keep the result only if not longer.
  void kick() {
    log_.clear();
    keep_log_ = true;
    const double before = length_;
    if (!double_bridge()) return;
    run_queue();
    if (length_ > before + eps_) {
      while (!log_.empty()) undo_last();
      length_ = before;
    }
  }

 private:
  struct Flip {
    int a, b;  // reverse_path(a, b) was applied
    int p;     // prev(a) before it: the flip replaced edges (p, a), (b, q) by (p, b), (a, q)
    int q;     // next(b) before it
  };

  void flip(int a, int b) {
    log_.push_back({a, b, tour_.prev(a), tour_.next(b)});
    tour_.reverse_path(a, b);
  }
  // The undo removes the two new edges by reversing the path b..a that has p outside it. Which
  // way that path reads is asked of the tour, not remembered: reverse_path may reverse the
  // complement instead (the array does when it is shorter), which turns the whole orientation
  // around. Both representations restore it on an undo (the array's choice is symmetric, the
  // list's reversal exact), but the contract allows either.
  void undo_last() {
    const Flip f = log_.back();
    log_.pop_back();
    if (tour_.prev(f.b) == f.p) tour_.reverse_path(f.b, f.a);
    else tour_.reverse_path(f.a, f.b);
  }

  void push(int v) {
    if (!queued_[v]) {
      queued_[v] = 1;
      queue_.push_back(v);
    }
  }

  void run_queue() {
    while (queue_head_ < queue_.size()) {
      const int t1 = queue_[queue_head_++];
      queued_[t1] = 0;
      if (queue_head_ > 4096 && 2 * queue_head_ > queue_.size()) {
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(queue_head_));
        queue_head_ = 0;
      }
      improve_from(t1);
      if (budget_.limit > 0 && (++pops_ & 63) == 0 && budget_.over()) break;
    }
    for (std::size_t k = queue_head_; k < queue_.size(); ++k) queued_[queue_[k]] = 0;
    queue_.clear();
    queue_head_ = 0;
  }

  // Tries an LK move starting by removing each of the two tour edges at t1.
  void improve_from(int t1) {
    for (int side = 0; side < 2; ++side) {
      const int t2 = side == 0 ? tour_.next(t1) : tour_.prev(t1);
      if (lk_move(t1, t2)) {
        push(t1);
        return;
      }
    }
    if (or_opt_ && or_opt(t1)) push(t1);
  }

  // An Or-opt move of a segment ending at t1 (tsp/or_opt.hpp), when LK found nothing.
  bool or_opt(int t1) {
    const double gain = or_opt_move(tour_, d_, cand_, t1, 3, eps_, [&](int a, int b) { flip(a, b); }, ends_);
    if (gain <= 0) return false;
    length_ -= gain;
    for (int v : ends_) push(v);
    if (!keep_log_) log_.clear();
    return true;
  }

  // One LK move (variable depth): a chain of sequential 2-opt flips t1 t2 -> t3 t4, each keeping
  // (t1, last t4) as the edge that would close the tour. The best closing point on the chain is
  // kept. Breadth (backtracking) at the first levels as in linkern; depth up to max_depth_.
  bool lk_move(int t1, int t2) {
    const std::size_t mark = log_.size();
    best_gain_ = eps_;
    best_size_ = mark;
    added_.clear();
    search(1, t1, t2, d_(t1, t2), mark);
    while (log_.size() > best_size_) undo_last();
    if (best_size_ == mark) return false;
    length_ -= best_gain_;
    // Only the ends of the edges the move changed go back on the queue, as in linkern
    // (linkern.c: USE_LESS_MARKING, "Do not mark the tour neighbors after swaps"). Queueing their
    // tour neighbours as well (six nodes per flip instead of four) measured about 2 % more CPU
    // (geometric mean; per instance within the load's noise) for the same lengths (5 seeds on
    // rw1621, fnl4461, u2000, c2000, u5000, c5000: geometric mean of the length ratios 0.9999).
    for (std::size_t k = mark; k < log_.size(); ++k) {
      const Flip f = log_[k];
      push(f.a);
      push(f.b);
      push(f.p);
      push(f.q);
    }
    if (!keep_log_) log_.clear();
    return true;
  }

  static constexpr int kBreadth[] = {5, 3, 2};
  static constexpr int kAlternateBreadth = 1;

  // The state is symmetric in t1 and t2: `gain` already counts (t1, t2) as removed. The chain
  // may therefore grow from either end; growing from t1 (base t2) is the Mak-Morton move that
  // linkern also uses. From level mak_morton_from_ on both ends compete for the breadth (one
  // alternative past level 3, as in linkern's step_noback).
  void search(int level, int t1, int t2, double gain, std::size_t mark) {
    struct Alt {
      int base, end, t3, t4;
      bool fwd;
      double g;
    };
    Alt alts[64];
    int count = 0;
    const int ends = both_ends(level) ? 2 : 1;
    for (int side = 0; side < ends; ++side) {
      const int base = side == 0 ? t1 : t2, end = side == 0 ? t2 : t1;
      const bool fwd = tour_.next(base) == end;
      const int end_succ = fwd ? tour_.next(end) : tour_.prev(end);
      for (const Neighbour& nb : cand_[end]) {
        const double g1 = gain - nb.cost;
        if (g1 <= eps_) break;  // candidates are sorted: no later one has positive gain either
        const int t3 = nb.node;
        if (t3 == base || t3 == end_succ) continue;
        const int t4 = fwd ? tour_.prev(t3) : tour_.next(t3);
        if (count < 64) alts[count++] = {base, end, t3, t4, fwd, g1 + d_(t3, t4)};
      }
    }
    const int breadth = level <= 3 ? kBreadth[level - 1] : 1;
    // Johnson-McGeoch order: largest g - d(t2,t3) + d(t3,t4) first. The tabu test (an edge
    // added in this move may not be removed again) is done lazily, only on the ones tried.
    // Only the first `breadth` untried ones are needed, so they are selected one at a time (a
    // step of selection sort: the largest of alts[k..count) moves to k) instead of sorting all.
    int tried = 0;
    for (int k = 0; k < count && tried < breadth; ++k) {
      int top = k;
      for (int j = k + 1; j < count; ++j)
        if (alts[j].g > alts[top].g) top = j;
      std::swap(alts[k], alts[top]);
      const Alt& a = alts[k];
      if (was_added(a.t3, a.t4)) continue;
      ++tried;
      const double close = a.g - d_(a.t4, a.base);
      // Whether the next level has a candidate at all: its lists are sorted, so the first one
      // decides (the same test that ends its loop). If not, the flip is applied only when it
      // closes an improvement, so a dead end costs no flip and no undo. From a given tour the
      // search tree is the same, and on the array so is every tour (11 TSPLIB and generated
      // instances, 2 seeds each). (Flips and their undos were half of the search time: perf on
      // fnl4461, where 98 % of the flips tried were undone.)
      const bool deeper =
          level < max_depth_ && (can_extend(a.t4, a.g) || (both_ends(level + 1) && can_extend(a.base, a.g)));
      if (!deeper && close <= best_gain_) continue;
      // The orientation is read now, not taken from when the alternatives were listed: the undo
      // of the previous alternative may turn the whole tour round under reverse_path's contract
      // (an earlier two-level list did). With the stale one the flip reversed the wrong path and
      // the claimed gain was not the tour's (TwoLevelTour.EveryClaimedGainIsReal; u10000 seed 3
      // never ended).
      if (tour_.next(a.base) == a.end) flip(a.end, a.t4);
      else flip(a.t4, a.end);
      added_.push_back({a.end, a.t3});
      if (close > best_gain_) {
        best_gain_ = close;
        best_size_ = log_.size();
      }
      if (deeper) search(level + 1, a.base, a.t4, a.g, mark);
      if (best_size_ > mark) return;  // improvement found: stop backtracking, keep the chain
      undo_last();
      added_.pop_back();
    }
    if (level == 1) alternate_step(t1, t2, gain, mark);
  }

  // True when the chain may grow from both of its ends at `level` (Mak-Morton moves).
  bool both_ends(int level) const { return mak_morton_from_ > 0 && level >= mak_morton_from_; }

  // True when the chain could grow from `end` with gain `g`: its nearest candidate leaves g > 0.
  bool can_extend(int end, double g) const { return !cand_[end].empty() && g - cand_[end][0].cost > eps_; }

  // Reverses the tour segment x..y, where `anchor` is the tour neighbour of x outside it.
  void reverse_away(int anchor, int x, int y) {
    if (tour_.prev(x) == anchor) flip(x, y);
    else flip(y, x);
  }

  // Lin-Kernighan's alternate first step: with t4 = succ(t3) one flip cannot close the tour,
  // but a t5 on the segment t2..t3 gives the sequential 3-opt moves (segment insertion with
  // or without reversal) that chains of 2-opt flips miss. The best (t3, t5, t6) by partial
  // gain is applied and the ordinary chain continues from t6.
  void alternate_step(int t1, int t2, double gain, std::size_t mark) {
    const bool fwd = tour_.next(t1) == t2;
    const auto succ = [&](int v) { return fwd ? tour_.next(v) : tour_.prev(v); };
    const auto pred = [&](int v) { return fwd ? tour_.prev(v) : tour_.next(v); };
    // x lies on the path from t2 to t3 in the direction t1 -> t2.
    const auto on_t2_t3 = [&](int t3, int x) { return fwd ? tour_.between(t2, x, t3) : tour_.between(t3, x, t2); };
    double best_g = -1;
    int b3 = -1, b4 = -1, b5 = -1, b6 = -1;
    bool b_exchange = false;
    int tried3 = 0;
    for (const Neighbour& nb3 : cand_[t2]) {
      const double g1 = gain - nb3.cost;
      if (g1 <= eps_) break;
      const int t3 = nb3.node;
      if (t3 == t1 || t3 == succ(t2)) continue;
      const int t4 = succ(t3);
      if (t4 == t1) continue;
      if (++tried3 > kAlternateBreadth) break;
      const double g1b = g1 + d_(t3, t4);
      for (const Neighbour& nb5 : cand_[t4]) {
        const double g2 = g1b - nb5.cost;
        if (g2 <= eps_) break;
        const int t5 = nb5.node;
        if (t5 == t3 || !on_t2_t3(t3, t5)) continue;  // t5 must lie on t2..t3
        // t6 = succ(t5): segments t2..t5 and t6..t3 swap places (no reversal).
        const int e6 = succ(t5);
        const double ge = g2 + d_(t5, e6);
        if (ge > best_g) best_g = ge, b3 = t3, b4 = t4, b5 = t5, b6 = e6, b_exchange = true;
        if (t5 != t2) {  // t6 = pred(t5): both segments reversed
          const int r6 = pred(t5);
          const double gr = g2 + d_(t5, r6);
          if (gr > best_g) best_g = gr, b3 = t3, b4 = t4, b5 = t5, b6 = r6, b_exchange = false;
        }
      }
    }
    if (b3 < 0) return;
    const std::size_t before = log_.size();
    if (b_exchange) {  // t1 [t2..t5][t6..t3] t4  ->  t1 [t6..t3][t2..t5] t4
      reverse_away(t1, t2, b3);
      reverse_away(t1, b3, b6);
      reverse_away(b3, b5, t2);
    } else {  // t1 [t2..t6][t5..t3] t4  ->  t1 [t6..t2][t3..t5] t4
      reverse_away(t1, t2, b6);
      reverse_away(t2, b5, b3);
    }
    added_.push_back({t2, b3});
    added_.push_back({b4, b5});
    const double close = best_g - d_(b6, t1);
    if (close > best_gain_) {
      best_gain_ = close;
      best_size_ = log_.size();
    }
    if (max_depth_ > 3) search(3, t1, b6, best_g, mark);
    if (best_size_ > mark) return;
    while (log_.size() > before) undo_last();
    added_.pop_back();
    added_.pop_back();
  }

  bool was_added(int a, int b) const {
    for (const auto& e : added_)
      if ((e.first == a && e.second == b) || (e.first == b && e.second == a)) return true;
    return false;
  }

  // Random walk of `steps` steps on the candidate graph, as in linkern's walk kick.
  int walk(int from, int steps) {
    int v = from;
    for (int s = 0; s < steps; ++s) {
      const auto& list = cand_[v];
      v = list[rng_.below(list.size())].node;
    }
    return v;
  }

  // Double bridge A B C D -> A D C B on four nearby cut points, done as four flips.
  bool double_bridge() {
    int nodes[4];
    const int t1 = static_cast<int>(rng_.below(static_cast<std::uint64_t>(n_)));
    nodes[0] = t1;
    int found = 1;
    for (int attempt = 0; attempt < 50 && found < 4; ++attempt) {
      const int v = walk(t1, 1 + static_cast<int>(rng_.below(kWalkSteps)));
      if (std::find(nodes, nodes + found, v) == nodes + found) nodes[found++] = v;
    }
    while (found < 4) {
      const int v = static_cast<int>(rng_.below(static_cast<std::uint64_t>(n_)));
      if (std::find(nodes, nodes + found, v) == nodes + found) nodes[found++] = v;
    }
    std::sort(nodes, nodes + 4, [&](int u, int v) { return tour_.precedes(u, v); });
    const int a1 = nodes[0], b1 = tour_.next(a1), b2 = nodes[1];
    const int c1 = tour_.next(b2), c2 = nodes[2], d1 = tour_.next(c2);
    const int d2 = nodes[3], a0 = tour_.next(d2);
    const double delta = d_(a1, d1) + d_(d2, c1) + d_(c2, b1) + d_(b2, a0) - d_(a1, b1) - d_(b2, c1) - d_(c2, d1) -
                         d_(d2, a0);
    flip(b1, d2);  // A B C D -> A D^r C^r B^r
    reverse_away(a1, d2, d1);  // -> A D C^r B^r
    reverse_away(d2, c2, c1);  // -> A D C B^r
    reverse_away(c2, b2, b1);  // -> A D C B
    length_ += delta;
    for (int v : {a1, b1, b2, c1, c2, d1, d2, a0}) push(v);
    return true;
  }

  static constexpr int kWalkSteps = 50;

  SearchCost d_;
  const std::vector<std::vector<Neighbour>>& cand_;
  Tour tour_;
  int n_;
  int max_depth_;
  int mak_morton_from_;  // 0: never
  bool or_opt_;
  std::vector<int> ends_;
  Rng rng_;
  double length_ = 0;  // under the search's costs d_
  double offset_ = 0;  // 2 sum(pi): length_ minus the tour's length
  double eps_ = 0;
  std::vector<char> queued_;
  std::vector<int> queue_;
  std::size_t queue_head_ = 0;
  std::vector<Flip> log_;
  bool keep_log_ = false;
  std::vector<std::pair<int, int>> added_;
  double best_gain_ = 0;
  std::size_t best_size_ = 0;
  Budget budget_;
  std::uint64_t pops_ = 0;
};

// Rotates the tour to start at node 0 (a canonical form for callers and tests).
std::vector<int> rotate_to_zero(std::vector<int> order) {
  const auto it = std::find(order.begin(), order.end(), 0);
  if (it != order.end()) std::rotate(order.begin(), it, order.end());
  return order;
}

// Called once with the tour after the first LK pass, before the first kick (order, length).
using FirstPass = std::function<void(const std::vector<int>&, double)>;

// `largest` is solve_tsp's max_cost_bound of the costs (for a matrix a scan of all n^2 of them,
// so it is computed once and passed on).
TspResult chained_lk(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& cand,
                     const LkOptions& options, Budget budget, double largest);
TspResult chained_lk(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& cand,
                     const LkOptions& options, Budget budget, double largest, const FirstPass& first_pass);
TspResult solve_coincident(const CostFunction& cost, const CoincidentNodes& groups, const LkOptions& options,
                           const Budget& budget, double largest);

// The candidate lists of solve_tsp(cost, options): LkOptions' neighbours and quadrant, closed
// under symmetry unless the options say one-way.
std::vector<std::vector<Neighbour>> default_candidates(const CostFunction& cost, const LkOptions& options) {
  auto candidates = candidate_lists(cost, options.neighbours, options.quadrant);
  if (options.symmetric_candidates) candidates = symmetric_closure(std::move(candidates));
  return candidates;
}

}  // namespace

TspResult solve_tsp(const CostFunction& cost, const LkOptions& options) {
  const Budget budget{Clock::now(), process_cpu_seconds(), options.time_limit, options.cpu_clock};
  const auto start = budget.wall_start;
  const int n = cost.size();
  TspResult result;
  const double largest = max_cost_bound(cost);
  if (!(largest <= max_cost(n)))
    throw std::invalid_argument("solve_tsp: a cost of up to " + std::to_string(largest) +
                                " exceeds the solver's limit 2^53 / n = " + std::to_string(max_cost(n)));
  if (n <= 12) {
    const ExactTour exact = held_karp(cost);
    result.order = exact.order;
    if (!is_permutation_of(result.order, n)) throw std::logic_error("solve_tsp: Held-Karp returned a non-tour");
    result.length = tour_length(cost, exact.order);
    result.lower_bound = result.length;
    result.exact = true;
    result.seconds = seconds_since(start);
    return result;
  }
  const CoincidentNodes groups = coincident_nodes(cost);
  if (groups.reduced()) return solve_coincident(cost, groups, options, budget, largest);
  return chained_lk(cost, default_candidates(cost, options), options, budget, largest);
}

TspResult solve_tsp(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& candidates,
                    const LkOptions& options) {
  const int n = cost.size();
  if (n <= 12) return solve_tsp(cost, options);
  const Budget budget{Clock::now(), process_cpu_seconds(), options.time_limit, options.cpu_clock};
  if (static_cast<int>(candidates.size()) != n)
    throw std::invalid_argument("solve_tsp: one candidate list per node expected");
  for (const auto& list : candidates)
    if (list.empty()) throw std::invalid_argument("solve_tsp: an empty candidate list");
  const double largest = max_cost_bound(cost);
  if (!(largest <= max_cost(n)))
    throw std::invalid_argument("solve_tsp: a cost of up to " + std::to_string(largest) +
                                " exceeds the solver's limit 2^53 / n = " + std::to_string(max_cost(n)));
  return chained_lk(cost, candidates, options, budget, largest);
}

namespace {

OneTreeBound bound_for(const CostFunction& cost, const LkOptions& options, std::vector<int> tour, double length) {
  OneTreeOptions bo;
  bo.upper_bound = length;
  bo.tour = std::move(tour);
  bo.time_limit = options.bound_time_limit;
  bo.cpu_clock = options.cpu_clock;
  return one_tree_bound(cost, bo);
}

// The 1-tree bound of a solve (LkOptions::lower_bound). Without a time limit it runs on a second
// thread beside the kicks, steered by the tour of the first LK pass (its length the upper bound of
// the subgradient steps, its edges in the sparse graph), so that the bound costs no wall time on a
// machine with a core to spare; its value depends on that tour only, so it is as deterministic as
// before. With a time limit (whose clock may be the process's CPU time, which a second thread
// would spend as well) it runs after the search on the final tour, within bound_time_limit.
// Steering by the first pass's tour instead of the final one changed the bound by less than 0.04 %
// on rat575, rat783, lin318, fnl4461, u2000, c2000, u5000, c5000 and u10000 (higher on six), and
// lowered it by 0.13 % (lu980) and 0.20 % (rw1621), where nodes coincide (README, "The bound
// beside the kicks").
// Callback costs stay sequential: a caller's callback need not be safe to call from two threads.
class Bound {
 public:
  Bound(const CostFunction& cost, const LkOptions& options)
      : cost_(cost),
        options_(options),
        beside_(options.lower_bound && options.time_limit <= 0 && cost.metric() != Metric::Callback) {}
  // The search's first-pass hook, which starts the thread on that tour: empty unless the bound
  // runs beside the kicks, so that run_chain copies the tour only then. With `groups` the search
  // runs on one node per point and its tour is expanded to the nodes of `cost` first.
  FirstPass first_pass_hook(const CoincidentNodes* groups = nullptr) {
    if (!beside_) return {};
    return [this, groups](const std::vector<int>& order, double length) {
      start(groups ? expand_tour(*groups, order) : order, length);
    };
  }
  // Fills the bound of `result` (its final tour): from the thread if one ran, else computed now.
  void finish(TspResult& result) {
    if (!options_.lower_bound) return;
    const auto start = Clock::now();
    const OneTreeBound b = task_.valid() ? task_.get() : bound_for(cost_, options_, result.order, result.length);
    result.bound_wait_seconds = seconds_since(start);
    result.lower_bound = std::min(b.bound, result.length);
    result.bound_seconds = b.seconds;
    if (result.lower_bound > 0) result.gap = 100.0 * (result.length - result.lower_bound) / result.lower_bound;
  }

 private:
  void start(std::vector<int> order, double length) {
    if (task_.valid()) return;
    task_ = std::async(std::launch::async, [this, order = std::move(order), length]() mutable {
      return bound_for(cost_, options_, std::move(order), length);
    });
  }

  const CostFunction& cost_;
  const LkOptions& options_;
  bool beside_;
  std::future<OneTreeBound> task_;
};

// The start tour without a caller's (LkOptions::penalised_start): the greedy tour over the costs
// c(i,j) + pi_i + pi_j of the candidate edges, pi from start_penalties, which puts the start
// closer to the minimum 1-tree (penalised_greedy_tour, neighbours.hpp). The greedy tour over c
// steers that ascent, and is the start when penalised_start is off or a time limit cuts the
// ascent short before kStartMinIterations steps (pi then empty).
struct StartTour {
  std::vector<int> order;
  std::vector<double> pi;
};

StartTour start_tour(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& cand,
                     const LkOptions& options, const Budget& budget) {
  std::vector<int> greedy = greedy_tour(cost, cand);
  if (!options.penalised_start) return {std::move(greedy), {}};
  // Under a time limit the ascent must end by kStartShare of it. At its second step it stops if
  // the time of one step (the first includes building the graph), times the steps to
  // kStartMinIterations, would overrun that share, so that a budget too short for it loses two
  // steps, not the whole share. Otherwise it runs until the share is spent, and its penalties are
  // used if it got to kStartMinIterations steps (the prediction may be wrong).
  int step = 0;
  double first = 0;
  bool cut = false;
  std::vector<double> pi = start_penalties(cost, cand, greedy, [&] {
    if (budget.limit <= 0) return false;
    const double now = budget.elapsed(), share = kStartShare * budget.limit;
    if (++step == 1) first = now;
    if (step == 2 && now + (now - first) * (kStartMinIterations - 2) > share) return cut = true;
    return cut = now > share;
  });
  if (cut && step < kStartMinIterations) pi.clear();
  if (pi.empty()) return {std::move(greedy), {}};
  std::vector<int> order = penalised_greedy_tour(cost, cand, pi);
  return {std::move(order), std::move(pi)};
}

// The penalties rounded to multiples of a power of two s small enough that n costs of up to
// `largest` (max_cost_bound) + 2 max |pi| stay below 2^50 s: then every penalised cost, every LK gain (a sum
// of a few hundred of them) and every tour's penalised length is a multiple of s below 2^53 s,
// computed exactly in doubles when the costs are integral (multiples of s, as s <= 1 is required),
// as LKH keeps its pi integral (scaled by its PRECISION). The rounding moves each pi_i by at most
// s / 2, far below any cost step that matters (s = 2^-18 on u2000). Empty (the plain search) when
// s would exceed 1: n costs of 2^50 in all, far beyond any tour of metres or TSPLIB's.
std::vector<double> quantised_penalties(double largest, std::vector<double> pi) {
  double largest_pi = 0;
  for (double p : pi) largest_pi = std::max(largest_pi, std::abs(p));
  const double total = static_cast<double>(pi.size()) * (largest + 2 * largest_pi);
  const double s = std::ldexp(1.0, std::ilogb(std::max(total, 1.0)) + 1 - 50);
  if (!(s <= 1)) return {};
  for (double& p : pi) p = s * std::nearbyint(p / s);
  return pi;
}

// The candidate lists under the penalised costs c(i,j) + pi_i + pi_j, each sorted by them (then
// by node): the search stops scanning a list at the first candidate without gain.
std::vector<std::vector<Neighbour>> penalised_lists(std::vector<std::vector<Neighbour>> cand, const std::vector<double>& pi) {
  for (std::size_t i = 0; i < cand.size(); ++i) {
    for (Neighbour& nb : cand[i]) nb.cost += pi[i] + pi[static_cast<std::size_t>(nb.node)];
    std::sort(cand[i].begin(), cand[i].end(),
              [](const Neighbour& a, const Neighbour& b) { return a.cost < b.cost || (a.cost == b.cost && a.node < b.node); });
  }
  return cand;
}

// The kicks loop over one tour representation; returns the final order and counts the kicks.
template <class Tour>
std::vector<int> run_chain(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& cand,
                           const std::vector<int>& initial, const LkOptions& options, const Budget& budget,
                           const FirstPass& first_pass, long long& kicks_done, double& search_length,
                           const std::vector<double>& pi) {
  ChainedLk<Tour> lk(cost, cand, initial, options, pi);
  // The time limit counts from the solve's start, so it covers the candidate lists and the start
  // tour as well as the search.
  lk.set_budget(budget);
  lk.optimise_all();
  if (first_pass) first_pass(lk.order(), lk.length());
  const long long kicks = options.kicks < 0 ? cost.size() : options.kicks;
  for (long long k = 0; k < kicks; ++k) {
    if (budget.over()) break;
    lk.kick();
    ++kicks_done;
  }
  search_length = lk.length();
  return lk.order();
}

// Chained LK from the greedy tour (or the caller's) over candidate lists `cand`, then the bound.
TspResult chained_lk(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& cand,
                     const LkOptions& options, Budget budget, double largest) {
  Bound bound(cost, options);
  LkOptions search = options;
  search.lower_bound = false;
  TspResult result = chained_lk(cost, cand, search, budget, largest, bound.first_pass_hook());
  bound.finish(result);
  return result;
}

// The search alone (options.lower_bound is not looked at), telling `first_pass` its first tour.
TspResult chained_lk(const CostFunction& cost, const std::vector<std::vector<Neighbour>>& cand,
                     const LkOptions& options, Budget budget, double largest, const FirstPass& first_pass) {
  const int n = cost.size();
  TspResult result;
  StartTour start = is_permutation_of(options.initial_tour, n) ? StartTour{options.initial_tour, {}}
                                                                : start_tour(cost, cand, options, budget);
  // The penalised search (LkOptions::penalised_search) over the start's penalties.
  std::vector<double> pi;
  std::vector<std::vector<Neighbour>> penalised;
  if (options.penalised_search && !start.pi.empty()) {
    pi = quantised_penalties(largest, std::move(start.pi));
    if (!pi.empty()) penalised = penalised_lists(cand, pi);
  }
  const auto& lists = pi.empty() ? cand : penalised;
  const int from = options.two_level_from > 0 ? options.two_level_from : kTwoLevelFrom;
  const std::vector<int> order =
      n >= from ? run_chain<TwoLevelTour>(cost, lists, start.order, options, budget, first_pass, result.kicks, result.search_length, pi)
                : run_chain<ArrayTour>(cost, lists, start.order, options, budget, first_pass, result.kicks, result.search_length, pi);
  result.order = rotate_to_zero(order);
  if (!is_permutation_of(result.order, n)) throw std::logic_error("solve_tsp: chained LK returned a non-tour");
  result.length = tour_length(cost, result.order);
  result.seconds = seconds_since(budget.wall_start);
  return result;
}

// The search on one node per point (tsp/coincident.hpp), its tour expanded to all nodes. Every
// tour of the nodes that keeps each point's nodes together is such an expansion with the same
// length, so the search loses nothing among those and no longer spends its moves on the zero-cost
// edges between copies, which it tried again and again: on rw1621 (866 points for 1,621 nodes),
// 35 flips per queue pop against 15-20 on instances without copies. Tours that split a point's
// nodes are not searched: with exact distances, moving a copy next to its twin never lengthens a
// tour (triangle inequality), but TSPLIB's rounded costs can break that by at most 1 per copy.
// The kicks default to one per point (linkern's n of the instance searched); the bound is the
// full instance's.
// The reduced points have the same bounding box, so `largest` (cost's) bounds their costs as
// tightly as their own max_cost_bound would.
TspResult solve_coincident(const CostFunction& cost, const CoincidentNodes& groups, const LkOptions& options,
                           const Budget& budget, double largest) {
  const int n = cost.size();
  const CostFunction reduced(cost.metric(), groups.points);
  LkOptions o = options;
  o.lower_bound = false;
  o.initial_tour = is_permutation_of(options.initial_tour, n) ? reduce_tour(groups, options.initial_tour) : std::vector<int>{};
  Bound bound(cost, options);  // of all nodes, steered by the expanded first-pass tour (same length)
  TspResult inner;
  if (reduced.size() <= 12) {
    inner.order = held_karp(reduced).order;
    inner.search_length = tour_length(reduced, inner.order);
  } else {
    inner = chained_lk(reduced, default_candidates(reduced, o), o, budget, largest, bound.first_pass_hook(&groups));
  }
  TspResult result;
  result.order = rotate_to_zero(expand_tour(groups, inner.order));
  if (!is_permutation_of(result.order, n)) throw std::logic_error("solve_tsp: the expanded tour is not a tour");
  result.length = tour_length(cost, result.order);
  result.search_length = inner.search_length;
  result.kicks = inner.kicks;
  result.seconds = seconds_since(budget.wall_start);
  bound.finish(result);
  return result;
}

}  // namespace

TspResult solve_tsp(const DistanceMatrix& matrix, const LkOptions& options) {
  return solve_tsp(CostFunction(matrix), options);
}

}  // namespace vigil::tsp
