// The tour as a two-level doubly-linked list (Fredman, Johnson, McGeoch and Ostheimer, "Data
// structures for traveling salesmen", 1995; the representation of Concorde's linkern): segments of
// about sqrt(n) nodes, each with a reversal bit, so that a 2-opt flip costs O(sqrt n) instead of
// the array's O(n). chained_lk.cpp uses it above a measured size; the array stays below it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include <vector>

namespace vigil::tsp {

// Three choices make a step cheap (linkern's flip_two.c makes all three; when to move nodes, in
// the third, is our rule, README "Tour representation"):
// - A node's two links name its tour neighbours even across a segment boundary, so next and prev
//   are one lookup and the XOR of two bits, with no test for the segment's ends.
// - A reversal bit for the whole tour: a flip that reverses the complement instead (because it is
//   shorter) flips that bit too, so every flip reverses exactly a..b.
// - A flip inside one segment that would touch more nodes than lie outside it moves those outside
//   nodes into the neighbouring segments instead and flips the segment's bit.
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

  // link[0] and link[1] are a node's neighbours in its segment's internal orientation; the tour
  // reads a segment forward when its bit and the tour's agree.
  int next(int v) const {
    const Node& x = node_[v];
    return x.link[1 ^ seg_[x.parent].rev ^ reversed_];
  }
  int prev(int v) const {
    const Node& x = node_[v];
    return x.link[seg_[x.parent].rev ^ reversed_];
  }

  // True when b lies on the forward path from a to c (ends included).
  bool between(int a, int b, int c) const {
    if (reversed_) std::swap(a, c);  // keys ascend against the tour
    const std::int64_t ka = key(a), kb = key(b), kc = key(c);
    if (ka <= kc) return ka <= kb && kb <= kc;
    return kb >= ka || kb <= kc;
  }
  // A linear order of the nodes along the tour (from some fixed cut point): for sorting.
  bool precedes(int u, int v) const { return reversed_ ? key(v) < key(u) : key(u) < key(v); }

  // Reverses the forward path a..b; afterwards the rest of the tour still reads forward. Returns
  // true only when a..b was the whole cycle (then nothing changed), so that the caller's contract
  // of the array tour (chained_lk.cpp: true means a..b still reads forward) holds.
  bool reverse_path(int a, int b) {
    if (a == b) return false;
    const int c = next(b);
    if (c == a) return true;
    const int d = prev(a);
    if (!within_one_segment(a, b, c, d)) {
      // Cut the segments so that a..b and its complement c..d are runs of whole segments. Each cut
      // moves nodes from one segment into its neighbour, which may bring a..b or c..d into one
      // segment.
      bool done = false;
      if (node_[d].parent == node_[a].parent) {
        split_before(a);
        done = within_one_segment(a, b, c, d);
      }
      if (!done && node_[c].parent == node_[b].parent) {
        split_before(c);
        done = within_one_segment(a, b, c, d);
      }
      if (!done) {
        const int sa = node_[a].parent, sb = node_[b].parent;
        const int nseg = static_cast<int>(seg_.size());
        int k = reversed_ ? seg_[sa].rank - seg_[sb].rank : seg_[sb].rank - seg_[sa].rank;
        if (k < 0) k += nseg;
        if (2 * (k + 1) <= nseg) {
          reverse_run(sa, sb);
        } else {
          reverse_run(node_[c].parent, node_[d].parent);
          reversed_ ^= 1;
        }
      }
    }
    if (rebuild_) build(order());
    return false;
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
  struct Node {
    int link[2] = {0, 0};  // neighbours in the segment's internal orientation (prev, next)
    int parent = 0;        // segment
    int id = 0;            // consecutive along the segment's internal orientation
  };
  struct Segment {
    int end[2] = {0, 0};  // first and last node in the internal orientation
    int adj[2] = {0, 0};  // neighbouring segments by rank (lower, higher), cyclically
    int rank = 0;         // position in the ring of segments
    int size = 0;
    int rev = 0;          // 1: the internal orientation runs against the ring of ranks
  };

  // 1 when the tour reads segment s against its internal orientation.
  int dir(int s) const { return seg_[s].rev ^ reversed_; }
  int head(int s) const { return seg_[s].end[dir(s)]; }
  int tail(int s) const { return seg_[s].end[1 ^ dir(s)]; }
  std::int64_t key(int v) const {
    const Node& x = node_[v];
    const Segment& s = seg_[x.parent];
    return (static_cast<std::int64_t>(s.rank) << 32) + (s.rev ? -x.id : x.id);
  }
  // x..y (forward) lies within one segment without leaving it.
  bool inside(int x, int y) const {
    const int s = node_[x].parent;
    if (s != node_[y].parent) return false;
    return dir(s) ? node_[x].id >= node_[y].id : node_[x].id <= node_[y].id;
  }

  // Reverses a..b when it or its complement c..d lies in one segment (the complement reversed,
  // then the tour's bit flipped, reverses a..b); the shorter when both do.
  bool within_one_segment(int a, int b, int c, int d) {
    const bool ab = inside(a, b), cd = inside(c, d);
    if (ab && (!cd || std::abs(node_[a].id - node_[b].id) <= std::abs(node_[c].id - node_[d].id))) {
      flip_inside(a, b);
      return true;
    }
    if (cd) {
      flip_inside(c, d);
      reversed_ ^= 1;
      return true;
    }
    return false;
  }

  void build(const std::vector<int>& order) {
    const int nseg = std::max(1, (n_ + group_ - 1) / group_);
    seg_.assign(static_cast<std::size_t>(nseg), Segment{});
    reversed_ = 0;
    rebuild_ = false;
    for (int s = 0; s < nseg; ++s) {
      Segment& g = seg_[s];
      const int lo = static_cast<int>(static_cast<std::int64_t>(s) * n_ / nseg);
      const int hi = static_cast<int>(static_cast<std::int64_t>(s + 1) * n_ / nseg);
      g.end[0] = order[lo];
      g.end[1] = order[hi - 1];
      g.rank = s;
      g.adj[0] = (s + nseg - 1) % nseg;
      g.adj[1] = (s + 1) % nseg;
      g.size = hi - lo;
      for (int i = lo; i < hi; ++i) {
        Node& x = node_[order[i]];
        x.parent = s;
        x.id = i - lo;
        x.link[0] = order[(i + n_ - 1) % n_];
        x.link[1] = order[(i + 1) % n_];
      }
    }
  }

  // Reverses x..y, which lies within one segment: in place when that touches fewer nodes than lie
  // outside it in the segment, else those move into the neighbouring segments and the segment's
  // bit flips.
  void flip_inside(int x, int y) {
    const int s = node_[x].parent;
    const int length = std::abs(node_[x].id - node_[y].id) + 1;
    if (seg_.size() >= 2 && 2 * length > seg_[s].size) {
      if (head(s) != x) move_head_part(s, x);
      if (tail(s) != y) move_tail_part(s, y);
      reverse_run(s, s);
      return;
    }
    Segment& g = seg_[s];
    const int u = dir(s) ? y : x, w = dir(s) ? x : y;  // the internal ends
    if (u == w) return;
    const int before = node_[u].link[0], after = node_[w].link[1];
    const int mirror = node_[u].id + node_[w].id;
    for (int v = u;;) {
      Node& nv = node_[v];
      const int following = nv.link[1];
      std::swap(nv.link[0], nv.link[1]);
      nv.id = mirror - nv.id;
      if (v == w) break;
      v = following;
    }
    node_[w].link[0] = before;
    node_[u].link[1] = after;
    // The slot of `before` that named u (its internal next, read in its own segment's orientation)
    // now names w; likewise for `after`.
    node_[before].link[1 ^ g.rev ^ seg_[node_[before].parent].rev] = w;
    node_[after].link[g.rev ^ seg_[node_[after].parent].rev] = u;
    if (g.end[0] == u) g.end[0] = w;
    if (g.end[1] == w) g.end[1] = u;
  }

  // Makes a the first node (along the tour) of its segment by moving the shorter of the two parts
  // into the neighbouring segment.
  void split_before(int a) {
    const int s = node_[a].parent;
    if (head(s) == a) return;
    const int before = std::abs(node_[a].id - node_[head(s)].id);  // nodes of s ahead of a
    if (2 * before <= seg_[s].size) move_head_part(s, a);
    else move_tail_part(s, prev(a));
  }

  // The nodes of segment s before x (along the tour) become the last ones of the segment before s.
  void move_head_part(int s, int x) {
    const int t = seg_[s].adj[reversed_];
    const int moved = move_nodes(s, head(s), x, 1 ^ dir(s), t, 1 ^ dir(t));
    seg_[s].end[dir(s)] = x;
    moved_into(t, moved, s);
  }

  // The nodes of segment s after y (along the tour) become the first ones of the segment after s.
  void move_tail_part(int s, int y) {
    const int t = seg_[s].adj[1 ^ reversed_];
    const int moved = move_nodes(s, tail(s), y, dir(s), t, dir(t));
    seg_[s].end[1 ^ dir(s)] = y;
    moved_into(t, moved, s);
  }

  // Moves the nodes of s from its end `first` up to `stop` (excluded), following their link
  // `step`, onto the end `e` of segment t one by one: each gets t as parent and the next id past
  // t's end, and swaps its links when t's internal orientation differs from s's. Returns how many.
  int move_nodes(int s, int first, int stop, int step, int t, int e) {
    const int delta = e ? 1 : -1;
    const bool turn = seg_[s].rev != seg_[t].rev;
    int moved = 0;
    for (int v = first; v != stop; ++moved) {
      Node& nv = node_[v];
      const int following = nv.link[step];
      nv.parent = t;
      nv.id = node_[seg_[t].end[e]].id + delta;
      if (turn) std::swap(nv.link[0], nv.link[1]);
      seg_[t].end[e] = v;
      v = following;
    }
    return moved;
  }

  // Segments are not split or merged between rebuilds; a segment grown past four times the group
  // size, or ids drifted far from zero, rebuild the list after the flip (O(n), rare).
  void moved_into(int t, int moved, int s) {
    seg_[t].size += moved;
    seg_[s].size -= moved;
    if (seg_[t].size > 4 * group_ || std::abs(node_[seg_[t].end[0]].id) > (1 << 29) ||
        std::abs(node_[seg_[t].end[1]].id) > (1 << 29))
      rebuild_ = true;
  }

  // Reverses the run of whole segments from `from` to `to` (along the tour), not the whole ring:
  // the four links at its two boundaries change, and each segment's bit flips, its neighbours swap
  // and its rank mirrors within the run's (cyclic) ranks.
  void reverse_run(int from, int to) {
    const int lo = reversed_ ? to : from, hi = reversed_ ? from : to;  // by ascending rank
    const int left = seg_[lo].adj[0], right = seg_[hi].adj[1];
    // Ends by rank: ring-first of lo and right, ring-last of hi and left.
    const int lo_first = seg_[lo].end[seg_[lo].rev], hi_last = seg_[hi].end[1 ^ seg_[hi].rev];
    const int left_last = seg_[left].end[1 ^ seg_[left].rev], right_first = seg_[right].end[seg_[right].rev];
    node_[left_last].link[1 ^ seg_[left].rev] = hi_last;
    node_[hi_last].link[1 ^ seg_[hi].rev] = left_last;
    node_[lo_first].link[seg_[lo].rev] = right_first;
    node_[right_first].link[seg_[right].rev] = lo_first;
    const int nseg = static_cast<int>(seg_.size());
    const int r0 = seg_[lo].rank;
    int span = seg_[hi].rank - r0;  // the run's ranks are r0 .. r0 + span
    if (span < 0) span += nseg;
    for (int s = lo;;) {
      Segment& g = seg_[s];
      const int following = g.adj[1];
      std::swap(g.adj[0], g.adj[1]);
      g.rev ^= 1;
      // rank' = r0 + span - (rank - r0) modulo nseg, without integer divisions: rank - r0 lies in
      // 0..span once wrapped, so the result lies in r0..r0 + span < 2 nseg.
      int offset = g.rank - r0;
      if (offset < 0) offset += nseg;
      const int rank = r0 + span - offset;
      g.rank = rank >= nseg ? rank - nseg : rank;
      if (s == hi) break;
      s = following;
    }
    seg_[hi].adj[0] = left;
    seg_[lo].adj[1] = right;
    seg_[left].adj[1] = hi;
    seg_[right].adj[0] = lo;
  }

  int n_;
  int group_ = 8;
  int reversed_ = 0;  // 1: the tour runs against the ring of ranks
  bool rebuild_ = false;
  std::vector<Node> node_;
  std::vector<Segment> seg_;
};

}  // namespace vigil::tsp
