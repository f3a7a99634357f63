// Prim's frontier for the 1-tree bound's sparse iterations (one_tree.cpp): an indexed 4-ary
// min-heap of nodes ordered by (key, node), with decrease-key. The keys live in the caller's
// array, which the heap reads but never writes.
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
  explicit FrontierHeap(int n) : slot_(static_cast<std::size_t>(n), -1) { heap_.reserve(static_cast<std::size_t>(n)); }
  bool empty() const { return heap_.empty(); }
  // Inserts v, or moves it up after its key dropped to k; the caller has already set key[v] = k.
  void push_or_decrease(int v, double k, const std::vector<double>& key) {
    int i = slot_[v];
    if (i < 0) {
      i = static_cast<int>(heap_.size());
      heap_.push_back(v);
    }
    up(i, k, v, key);
  }
  int pop(const std::vector<double>& key) {
    const int top = heap_[0];
    slot_[top] = -1;
    const int last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) down(last, key);
    return top;
  }

 private:
  static bool before(double ka, int a, double kb, int b) { return ka < kb || (ka == kb && a < b); }
  void place(int i, int v) {
    heap_[static_cast<std::size_t>(i)] = v;
    slot_[v] = i;
  }
  void up(int i, double k, int v, const std::vector<double>& key) {
    while (i > 0) {
      const int parent = (i - 1) / 4;
      const int pv = heap_[static_cast<std::size_t>(parent)];
      if (!before(k, v, key[pv], pv)) break;
      place(i, pv);
      i = parent;
    }
    place(i, v);
  }
  // Sifts v down from the root.
  void down(int v, const std::vector<double>& key) {
    const int size = static_cast<int>(heap_.size());
    const double k = key[v];
    int i = 0;
    while (true) {
      const int first = 4 * i + 1;
      if (first >= size) break;
      int best = first;
      const int last = std::min(first + 4, size);
      for (int c = first + 1; c < last; ++c) {
        const int cv = heap_[static_cast<std::size_t>(c)], bv = heap_[static_cast<std::size_t>(best)];
        if (before(key[cv], cv, key[bv], bv)) best = c;
      }
      const int bv = heap_[static_cast<std::size_t>(best)];
      if (!before(key[bv], bv, k, v)) break;
      place(i, bv);
      i = best;
    }
    place(i, v);
  }

  std::vector<int> heap_;  // nodes
  std::vector<int> slot_;  // node -> index in heap_, -1 when absent
};

}  // namespace vigil::tsp
