// The tour as a two-level doubly-linked list (Fredman, Johnson, McGeoch and Ostheimer, "Data
// structures for traveling salesmen", 1995; the representation of Concorde's linkern): segments of
// about sqrt(n) nodes, each with a reversal bit, so that a 2-opt flip costs O(sqrt n) instead of
// the array's O(n). chained_lk.cpp uses it above a measured size; the array stays below it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vigil::tsp {

class TwoLevelTour {
 public:
  // `order` is a permutation of 0..n-1 (n >= 1); `group_size` <= 0 picks 0.5 sqrt(n), linkern's
  // choice (flip_two.c, GROUPSIZE_FACTOR).
  explicit TwoLevelTour(const std::vector<int>& order, int group_size = 0)
      : n_(static_cast<int>(order.size())),
        node_(order.size()) {
    group_ = group_size > 0 ? group_size : std::max(8, static_cast<int>(0.5 * std::sqrt(static_cast<double>(n_))));
    build(order);
  }

  int size() const { return n_; }

  // Once the search has run for a while, about as many segments are reversed as not, so a branch
  // on the bit is hard to predict; indexing the links by it is not a branch. With the rank
  // arithmetic of reverse_segments: 0.94-1.00x the search time before on u10000, c10000, u20000
  // and c20000, tours identical (scripts/tsp-ab --search; README, "Ninth round").
  int next(int v) const {
    const Node& nd = node_[v];
    const Segment& s = seg_[nd.parent];
    const int r = s.reversed ? 1 : 0;
    if (v == (r ? s.first : s.last)) return head(s.next);
    return nd.link[1 - r];
  }
  int prev(int v) const {
    const Node& nd = node_[v];
    const Segment& s = seg_[nd.parent];
    const int r = s.reversed ? 1 : 0;
    if (v == (r ? s.last : s.first)) return tail(s.prev);
    return nd.link[r];
  }

  // True when b lies on the forward path from a to c (ends included).
  bool between(int a, int b, int c) const {
    const std::int64_t ka = key(a), kb = key(b), kc = key(c);
    if (ka <= kc) return ka <= kb && kb <= kc;
    return kb >= ka || kb <= kc;
  }
  // A linear order of the nodes along the tour (from some fixed cut point): for sorting.
  bool precedes(int u, int v) const { return key(u) < key(v); }

  // Reverses the forward path a..b. As a cycle this equals reversing the complementary path
  // next(b)..prev(a), which is done instead when cheaper; returns true in that case (then a..b
  // still reads forward, the contract of the array tour in chained_lk.cpp).
  bool reverse_path(int a, int b) {
    if (a == b) return false;
    const int c = next(b);
    if (c == a) return true;  // the whole cycle: nothing changes
    const int d = prev(a);
    bool complement = false;
    // a..b, or its complement c..d, inside one segment: reversed there, in place.
    const auto within_one_segment = [&] {
      if (inside(a, b)) {
        reverse_inside(a, b);
      } else if (inside(c, d)) {
        reverse_inside(c, d);
        complement = true;
      } else {
        return false;
      }
      return true;
    };
    if (!within_one_segment()) {
      split_before(a);
      if (!within_one_segment()) {
        split_before(c);
        if (!within_one_segment()) {
          // a heads its segment, c heads its own: a..b and c..d are runs of whole segments.
          const int sa = node_[a].parent, sc = node_[c].parent;
          const int nseg = static_cast<int>(seg_.size());
          const int k = (seg_[seg_[sc].prev].rank - seg_[sa].rank + nseg) % nseg + 1;
          if (2 * k <= nseg) {
            reverse_segments(sa, seg_[sc].prev);
          } else {
            reverse_segments(sc, seg_[sa].prev);
            complement = true;
          }
        }
      }
    }
    rebalance();
    return complement;
  }

  // The tour from the head of the segment of rank 0.
  std::vector<int> order() const {
    std::vector<int> out;
    out.reserve(static_cast<std::size_t>(n_));
    int s = 0;
    for (std::size_t k = 0; k < seg_.size(); ++k)
      if (seg_[k].rank == 0) s = static_cast<int>(k);
    int v = head(s);
    for (int i = 0; i < n_; ++i) {
      out.push_back(v);
      v = next(v);
    }
    return out;
  }

 private:
  struct Segment {
    int first = -1, last = -1;  // ends in the internal orientation (ids ascend from first to last)
    bool reversed = false;      // the tour runs last -> first through this segment
    int rank = 0;               // position in the ring of segments
    int next = 0, prev = 0;     // neighbouring segments along the tour
    int size = 0;
  };

  int head(int s) const { return seg_[s].reversed ? seg_[s].last : seg_[s].first; }
  int tail(int s) const { return seg_[s].reversed ? seg_[s].first : seg_[s].last; }
  int oriented_id(int v) const { return seg_[node_[v].parent].reversed ? -node_[v].id : node_[v].id; }
  std::int64_t key(int v) const {
    return (static_cast<std::int64_t>(seg_[node_[v].parent].rank) << 32) + oriented_id(v);
  }
  // x..y (forward) lies within one segment without leaving it.
  bool inside(int x, int y) const { return node_[x].parent == node_[y].parent && oriented_id(x) <= oriented_id(y); }

  void build(const std::vector<int>& order) {
    const int nseg = std::max(1, (n_ + group_ - 1) / group_);
    base_segments_ = nseg;
    seg_.assign(static_cast<std::size_t>(nseg), Segment{});
    for (int s = 0; s < nseg; ++s) {
      Segment& g = seg_[s];
      const int lo = static_cast<int>(static_cast<std::int64_t>(s) * n_ / nseg);
      const int hi = static_cast<int>(static_cast<std::int64_t>(s + 1) * n_ / nseg);
      g.first = order[lo];
      g.last = order[hi - 1];
      g.rank = s;
      g.next = (s + 1) % nseg;
      g.prev = (s + nseg - 1) % nseg;
      g.size = hi - lo;
      for (int i = lo; i < hi; ++i) {
        const int v = order[i];
        node_[v].parent = s;
        node_[v].id = i - lo;
        if (i > lo) node_[v].link[0] = order[i - 1];
        if (i + 1 < hi) node_[v].link[1] = order[i + 1];
      }
    }
  }

  // Reverses x..y, which lies within one segment, in place: each node's links swap and its id
  // mirrors within the range, O(its length).
  void reverse_inside(int x, int y) {
    const int s = node_[x].parent;
    Segment& g = seg_[s];
    const int u = g.reversed ? y : x, w = g.reversed ? x : y;  // internal ends
    if (u == w) return;
    const int before = u == g.first ? -1 : node_[u].link[0];
    const int after = w == g.last ? -1 : node_[w].link[1];
    const int mirror = node_[u].id + node_[w].id;
    for (int v = u;;) {
      Node& nv = node_[v];
      const int following = nv.link[1];
      std::swap(nv.link[1], nv.link[0]);
      nv.id = mirror - nv.id;
      if (v == w) break;
      v = following;
    }
    node_[w].link[0] = before;
    node_[u].link[1] = after;
    if (before >= 0) node_[before].link[1] = w;
    else g.first = w;
    if (after >= 0) node_[after].link[0] = u;
    else g.last = u;
  }

  // Makes a the first node (along the tour) of its segment by moving the shorter of the two parts
  // into the neighbouring segment.
  void split_before(int a) {
    const int s = node_[a].parent;
    if (head(s) == a) return;
    const int before = std::abs(node_[a].id - node_[head(s)].id);  // nodes of s ahead of a
    scratch_.clear();
    if (2 * before <= seg_[s].size) {
      for (int v = head(s); v != a; v = next(v)) scratch_.push_back(v);
      const int t = seg_[s].prev;
      if (seg_[s].reversed) seg_[s].last = a;
      else seg_[s].first = a;
      seg_[s].size -= before;
      for (int v : scratch_) append(t, v);
      touched(t);
    } else {
      const int last = tail(s);
      const int new_tail = prev(a);
      for (int v = a;; v = next(v)) {
        scratch_.push_back(v);
        if (v == last) break;
      }
      const int t = seg_[s].next;
      if (seg_[s].reversed) seg_[s].first = new_tail;
      else seg_[s].last = new_tail;
      seg_[s].size -= static_cast<int>(scratch_.size());
      for (auto it = scratch_.rbegin(); it != scratch_.rend(); ++it) prepend(t, *it);
      touched(t);
    }
  }

  // v becomes the last node (along the tour) of segment t.
  void append(int t, int v) {
    Segment& g = seg_[t];
    node_[v].parent = t;
    if (!g.reversed) {
      node_[g.last].link[1] = v, node_[v].link[0] = g.last, node_[v].id = node_[g.last].id + 1, g.last = v;
    } else {
      node_[g.first].link[0] = v, node_[v].link[1] = g.first, node_[v].id = node_[g.first].id - 1, g.first = v;
    }
    ++g.size;
  }
  // v becomes the first node (along the tour) of segment t.
  void prepend(int t, int v) {
    Segment& g = seg_[t];
    node_[v].parent = t;
    if (!g.reversed) {
      node_[g.first].link[0] = v, node_[v].link[1] = g.first, node_[v].id = node_[g.first].id - 1, g.first = v;
    } else {
      node_[g.last].link[1] = v, node_[v].link[0] = g.last, node_[v].id = node_[g.last].id + 1, g.last = v;
    }
    ++g.size;
  }
  void touched(int t) {
    if (std::find(grown_.begin(), grown_.end(), t) == grown_.end()) grown_.push_back(t);
  }

  // Reverses the run of whole segments from `from` to `to` (along the tour) in place: each one's
  // links swap, its bit flips and its rank mirrors within the run's (cyclic) ranks.
  void reverse_segments(int from, int to) {
    const int nseg = static_cast<int>(seg_.size());
    const int left = seg_[from].prev, right = seg_[to].next;
    const int r0 = seg_[from].rank;
    const int span = (seg_[to].rank - r0 + nseg) % nseg;  // the run's ranks are r0 .. r0 + span
    for (int s = from;;) {
      Segment& g = seg_[s];
      const int following = g.next;
      std::swap(g.next, g.prev);
      g.reversed = !g.reversed;
      // rank' = r0 + span - (rank - r0) modulo nseg, without the two integer divisions per segment
      // of writing it with %: rank - r0 lies in 0..span once wrapped, so the result lies in
      // r0..r0 + span < 2 nseg.
      int offset = g.rank - r0;
      if (offset < 0) offset += nseg;
      const int rank = r0 + span - offset;
      g.rank = rank >= nseg ? rank - nseg : rank;
      if (s == to) break;
      s = following;
    }
    seg_[to].prev = left;
    seg_[from].next = right;
    seg_[left].next = to;
    seg_[right].prev = from;
  }

  // Splits segments grown past twice the group size in halves; rebuilds the whole list when the
  // splits have doubled the number of segments, or when ids drift far from zero.
  void rebalance() {
    bool rebuild = false;
    for (int t : grown_) {
      if (seg_[t].size > 2 * group_) split_half(t);
      if (std::abs(node_[seg_[t].first].id) > (1 << 29) || std::abs(node_[seg_[t].last].id) > (1 << 29)) rebuild = true;
    }
    grown_.clear();
    if (rebuild || static_cast<int>(seg_.size()) > 2 * base_segments_) build(order());
  }

  // The second half (along the tour) of segment t becomes a new segment after it.
  void split_half(int t) {
    const int m = seg_[t].size, keep = (m + 1) / 2;
    int v = head(t);
    for (int i = 1; i < keep; ++i) v = next(v);
    const int u = static_cast<int>(seg_.size());
    seg_.push_back(Segment{});
    Segment& g = seg_[t];
    Segment& h = seg_[u];
    h.reversed = g.reversed;
    h.size = m - keep;
    g.size = keep;
    if (!g.reversed) {
      h.first = node_[v].link[1], h.last = g.last, g.last = v;
      for (int x = h.first;; x = node_[x].link[1]) {
        node_[x].parent = u;
        if (x == h.last) break;
      }
    } else {
      h.last = node_[v].link[0], h.first = g.first, g.first = v;
      for (int x = h.first;; x = node_[x].link[1]) {
        node_[x].parent = u;
        if (x == h.last) break;
      }
    }
    h.prev = t;
    h.next = g.next;
    seg_[g.next].prev = u;
    g.next = u;
    // Ranks again 0.. along the ring from t's rank onwards (O(segments), like a flip).
    int r = g.rank;
    const int count = static_cast<int>(seg_.size());
    for (int s = u, k = 0; k < count - 1; s = seg_[s].next, ++k) seg_[s].rank = ++r % count;
  }

  int n_;
  int group_ = 8;
  int base_segments_ = 1;
  struct Node {
    int parent = 0;           // segment
    int id = 0;               // consecutive along the segment's internal orientation
    // The neighbours inside the segment in its internal orientation, prev then next (-1 at its
    // ends): an array, so that next and prev pick one by the segment's reversal bit instead of
    // branching on it.
    int link[2] = {-1, -1};
  };
  std::vector<Node> node_;
  std::vector<Segment> seg_;
  std::vector<int> scratch_, grown_;
};

}  // namespace vigil::tsp
