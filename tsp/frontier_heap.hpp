// Prim's frontier for the 1-tree bound's sparse iterations (one_tree.cpp): an indexed 4-ary
// min-heap of nodes ordered by (key, node), with decrease-key. Each entry holds its key beside
// its node, so a comparison reads one array instead of looking the key up by node (2-5 % of the
// bound's time on rw1621, lu980 and fnl4461, against keys read from the caller's array).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace vigil::tsp {

// Each node is in it at most once, instead of once per key decrease as in a lazy
// std::priority_queue. Its pops come in the same order as the lazy heap's accepted pops: an older
// entry of a node always has a strictly larger key, so the lazy heap's live entries are exactly
// these, and both take the least (key, node) pair; so the 1-tree bound's trees, degrees and values
// are the ones the lazy heap gave (tests/tsp_frontier_heap_test.cpp checks the pop order).
class FrontierHeap {
 public:
  explicit FrontierHeap(int n) : slot_(static_cast<std::size_t>(n), -1) {
    key_.reserve(static_cast<std::size_t>(n));
    node_.reserve(static_cast<std::size_t>(n));
  }
  bool empty() const { return node_.empty(); }
  // Inserts v with key k, or moves it up after its key dropped to k.
  void push_or_decrease(int v, double k) {
    int i = slot_[v];
    if (i < 0) {
      i = static_cast<int>(node_.size());
      node_.push_back(v);
      key_.push_back(k);
    }
    up(i, k, v);
  }
  // Removes and returns the node of least (key, node).
  int pop() {
    const int top = node_[0];
    slot_[top] = -1;
    const int v = node_.back();
    const double k = key_.back();
    node_.pop_back();
    key_.pop_back();
    if (!node_.empty()) down(k, v);
    return top;
  }

 private:
  static bool before(double ka, int a, double kb, int b) { return ka < kb || (ka == kb && a < b); }
  void place(int i, double k, int v) {
    key_[static_cast<std::size_t>(i)] = k;
    node_[static_cast<std::size_t>(i)] = v;
    slot_[v] = i;
  }
  void up(int i, double k, int v) {
    while (i > 0) {
      const int parent = (i - 1) / 4;
      const auto p = static_cast<std::size_t>(parent);
      if (!before(k, v, key_[p], node_[p])) break;
      place(i, key_[p], node_[p]);
      i = parent;
    }
    place(i, k, v);
  }
  // Sifts (k, v) down from the root.
  void down(double k, int v) {
    const int size = static_cast<int>(node_.size());
    int i = 0;
    while (true) {
      const int first = 4 * i + 1;
      if (first >= size) break;
      int best = first;
      const int last = std::min(first + 4, size);
      for (int c = first + 1; c < last; ++c)
        if (before(key_[static_cast<std::size_t>(c)], node_[static_cast<std::size_t>(c)],
                   key_[static_cast<std::size_t>(best)], node_[static_cast<std::size_t>(best)]))
          best = c;
      const auto b = static_cast<std::size_t>(best);
      if (!before(key_[b], node_[b], k, v)) break;
      place(i, key_[b], node_[b]);
      i = best;
    }
    place(i, k, v);
  }

  std::vector<double> key_;  // key_[i] is node_[i]'s key
  std::vector<int> node_;
  std::vector<int> slot_;  // node -> index in node_, -1 when absent
};

}  // namespace vigil::tsp
