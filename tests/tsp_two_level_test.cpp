// The two-level doubly-linked tour (tsp/two_level_tour.hpp) against a plain array reference under
// random flip sequences: after every flip the sequence, next/prev of every node and between() on
// random triples must equal the reference's. The reference is a std::vector reversed element by
// element here; it shares no code with the list.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "common/random.hpp"
#include "tsp/chained_lk.hpp"
#include "tsp/two_level_tour.hpp"

namespace {

using vigil::tsp::TwoLevelTour;

// The tour as a plain sequence; position lookups by linear search (slow, obviously right).
struct Reference {
  std::vector<int> seq;
  int n() const { return static_cast<int>(seq.size()); }
  int index(int v) const { return static_cast<int>(std::find(seq.begin(), seq.end(), v) - seq.begin()); }
  int next(int v) const { return seq[(index(v) + 1) % n()]; }
  int prev(int v) const { return seq[(index(v) + n() - 1) % n()]; }
  // Forward path a..b as positions, then reversed in place (cyclically).
  void reverse(int a, int b) {
    std::vector<int> pos;
    for (int i = index(a);; i = (i + 1) % n()) {
      pos.push_back(i);
      if (seq[i] == b) break;
    }
    for (std::size_t l = 0, r = pos.size() - 1; l < r; ++l, --r) std::swap(seq[pos[l]], seq[pos[r]]);
  }
  bool between(int a, int b, int c) const {
    for (int v = a;; v = next(v)) {
      if (v == b) return true;
      if (v == c) return false;
    }
  }
};

void expect_same(const TwoLevelTour& t, const Reference& ref, vigil::Rng& rng, const std::string& where) {
  const int n = ref.n();
  for (int v = 0; v < n; ++v) {
    ASSERT_EQ(t.next(v), ref.next(v)) << where << " next(" << v << ")";
    ASSERT_EQ(t.prev(v), ref.prev(v)) << where << " prev(" << v << ")";
  }
  // order() is the reference's cycle read from some node.
  std::vector<int> order = t.order();
  ASSERT_EQ(static_cast<int>(order.size()), n) << where;
  std::vector<int> rotated = ref.seq;
  std::rotate(rotated.begin(), rotated.begin() + ref.index(order[0]), rotated.end());
  ASSERT_EQ(order, rotated) << where;
  // Sorting by precedes() gives the cycle read from some node too.
  std::vector<int> sorted(static_cast<std::size_t>(n));
  std::iota(sorted.begin(), sorted.end(), 0);
  std::sort(sorted.begin(), sorted.end(), [&](int u, int v) { return t.precedes(u, v); });
  rotated = ref.seq;
  std::rotate(rotated.begin(), rotated.begin() + ref.index(sorted[0]), rotated.end());
  ASSERT_EQ(sorted, rotated) << where;
  for (int k = 0; k < 20; ++k) {
    const int a = static_cast<int>(rng.below(n)), b = static_cast<int>(rng.below(n)), c = static_cast<int>(rng.below(n));
    ASSERT_EQ(t.between(a, b, c), ref.between(a, b, c)) << where << " between(" << a << "," << b << "," << c << ")";
  }
}

// Random flips: half between random nodes (long paths, segment runs), half short paths (inside a
// segment, split points), a few degenerate ones (a == b, b = prev(a)).
void random_flips(int n, int group, int flips, std::uint64_t seed) {
  vigil::Rng rng(seed);
  Reference ref;
  ref.seq.resize(static_cast<std::size_t>(n));
  std::iota(ref.seq.begin(), ref.seq.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(ref.seq[i], ref.seq[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  TwoLevelTour t(ref.seq, group);
  const std::string base = "n=" + std::to_string(n) + " group=" + std::to_string(group);
  expect_same(t, ref, rng, base + " start");
  for (int f = 0; f < flips; ++f) {
    const int a = static_cast<int>(rng.below(n));
    int b = a;
    const std::uint64_t kind = rng.below(10);
    if (kind < 5) {
      b = static_cast<int>(rng.below(n));
    } else if (kind < 9) {
      const int steps = static_cast<int>(rng.below(std::min(n, 3 * group + 2)));
      for (int s = 0; s < steps; ++s) b = ref.next(b);
    } else if (rng.below(2) == 0) {
      b = ref.prev(a);
    }
    const int c = ref.next(b), d = ref.prev(a);
    const bool complement = t.reverse_path(a, b);
    // The list reverses exactly a..b (its tour-wide bit turns a complement reversal into that),
    // and says otherwise only when a..b is the whole cycle of two nodes or more, which it leaves
    // as it is.
    ASSERT_EQ(complement, a != b && c == a) << base << " flip " << f << ": reverse_path(" << a << ", " << b << ") returned " << complement;
    // A direct reversal reverses a..b; a complement one reverses next(b)..prev(a) and leaves a..b
    // reading forward. Either way the cycle is the same; the reference follows the claimed one.
    if (!complement) {
      ref.reverse(a, b);
    } else if (c != a) {
      ref.reverse(c, d);
    }
    expect_same(t, ref, rng, base + " flip " + std::to_string(f) + " (" + std::to_string(a) + ".." + std::to_string(b) + ")");
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(TwoLevelTour, TinyTours) {
  for (int n = 1; n <= 6; ++n)
    for (int group = 1; group <= 3; ++group) random_flips(n, group, 60, 100 + n * 7 + group);
}

TEST(TwoLevelTour, RandomFlipsAgainstTheArray) {
  random_flips(50, 1, 400, 1);    // one node per segment: only runs of segments
  random_flips(50, 3, 600, 2);
  random_flips(97, 5, 800, 3);
  random_flips(200, 8, 1500, 4);  // flips inside segments that move nodes to the neighbours
  random_flips(60, 2, 2000, 7);   // a rebuild (a segment grown past 4 * group); the LK tests below make hundreds
  random_flips(300, 0, 1500, 5);  // the default group size
  random_flips(64, 64, 300, 6);   // one segment: every flip inside it
}

// The solver over the two-level list: a tour, its length the re-summed one, the same tour for the
// same seed, and no longer than the start tour.
TEST(TwoLevelTour, ChainedLkOverTheList) {
  using namespace vigil::tsp;
  vigil::Rng rng(9);
  std::vector<Point> p(400);
  for (auto& q : p) q = {std::floor(rng.uniform(0, 1e4)), std::floor(rng.uniform(0, 1e4))};
  const CostFunction cost(Metric::Euc2D, p);
  LkOptions o;
  o.lower_bound = false;
  o.two_level_from = 13;
  o.seed = 3;
  std::vector<int> start(400);
  std::iota(start.begin(), start.end(), 0);
  o.initial_tour = start;
  const TspResult a = solve_tsp(cost, o), b = solve_tsp(cost, o);
  ASSERT_TRUE(is_permutation_of(a.order, 400));
  EXPECT_EQ(a.order, b.order);
  EXPECT_DOUBLE_EQ(a.length, tour_length(cost, a.order));
  EXPECT_LE(a.length, tour_length(cost, start));
  // The array solve of the same instance lands within 2 % (different searches, same quality).
  o.two_level_from = 1 << 30;
  const TspResult c = solve_tsp(cost, o);
  EXPECT_LT(std::abs(a.length - c.length), 0.02 * c.length);
}

// Every gain the search claims is real: its incremental length (TspResult::search_length) equals
// the length re-summed from the final tour, on the list and on the array, for several seeds. On
// the list a flip's undo may turn the whole orientation round, so an orientation read before an
// undo and used after it reverses the wrong path: the claimed gain is then not the tour's, the
// tour silently gets longer, and on u10000 (seed 3) the queue never emptied.
void expect_every_claimed_gain_real(int n, std::uint64_t points_seed, const std::vector<int>& mak_morton_levels,
                                    std::uint64_t seeds) {
  using namespace vigil::tsp;
  vigil::Rng rng(points_seed);
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = {std::floor(rng.uniform(0, 1e5)), std::floor(rng.uniform(0, 1e5))};
  const CostFunction cost(Metric::Euc2D, p);
  for (int from : mak_morton_levels) {
    for (int two_level_from : {13, 1 << 30}) {
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        // Over the penalised costs (the default) on odd seeds, the plain ones on even seeds.
        LkOptions o;
        o.lower_bound = false;
        o.two_level_from = two_level_from;
        o.seed = seed;
        o.mak_morton_from = from;
        o.penalised_search = seed % 2 == 1;
        const TspResult r = solve_tsp(cost, o);
        ASSERT_TRUE(is_permutation_of(r.order, n));
        EXPECT_DOUBLE_EQ(r.length, tour_length(cost, r.order));
        EXPECT_EQ(r.search_length, r.length)
            << "Mak-Morton from " << from << ", seed " << seed << ", list from " << two_level_from;
      }
    }
  }
}

TEST(TwoLevelTour, EveryClaimedGainIsReal) {
  expect_every_claimed_gain_real(1500, 21, {vigil::tsp::kMakMortonFrom}, 4);
}

// The same for the other levels the Mak-Morton moves may start at (LkOptions::mak_morton_from):
// never, from the second level (competing for the breadth), the third, and one past the depth.
// Growing from the t1 end reverses the path on the other side, so the orientation must be read
// afresh there too.
TEST(TwoLevelTour, EveryClaimedGainIsRealForEveryMakMortonLevel) {
  expect_every_claimed_gain_real(1200, 33, {0, 2, 3, 60}, 2);
}

}  // namespace
