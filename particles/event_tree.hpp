#pragma once
// The event queue: a complete binary tournament tree over the disks (one pending event per disk).
// Each leaf holds a disk's next event time; each inner node the earliest of its two children, so
// the earliest event is at the root and changing one disk's time costs log2(N) comparisons, with no
// allocation and no removals (stale events are recognised by invalidation counters instead).
#include <cstdint>
#include <limits>
#include <vector>

namespace vgas::particles {

class EventTree {
 public:
  explicit EventTree(int size) {
    leaves_ = 1;
    while (leaves_ < size) leaves_ *= 2;
    node_.assign(2 * static_cast<std::size_t>(leaves_), Node{std::numeric_limits<double>::infinity(), 0});
    for (int i = 0; i < leaves_; ++i) node_[leaves_ + i].id = i;
    for (int k = leaves_ - 1; k >= 1; --k) node_[k] = node_[2 * k];
  }
  int top() const { return node_[1].id; }
  double top_time() const { return node_[1].time; }
  void set(int id, double time) {
    std::size_t k = static_cast<std::size_t>(leaves_ + id);
    node_[k].time = time;
    while (k > 1) {
      const std::size_t parent = k >> 1;
      // The winner's index without a branch on the times (the sibling is k ^ 1; ties keep k).
      const std::size_t w = k ^ static_cast<std::size_t>(node_[k ^ 1u].time < node_[k].time);
      const Node winner = node_[w];
      // Nothing above changes once a parent keeps its winner (same disk, same time).
      if (winner.id == node_[parent].id && winner.time == node_[parent].time) break;
      node_[parent] = winner;
      k = parent;
    }
  }
  double time(int id) const { return node_[leaves_ + id].time; }
  std::size_t bytes() const { return node_.capacity() * sizeof(Node); }

 private:
  struct Node {
    double time;
    std::int32_t id;
  };
  int leaves_;
  std::vector<Node> node_;
};

}  // namespace vgas::particles
