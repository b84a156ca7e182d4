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
    // The winner climbing the path is kept in registers (no reload of the node just stored), and
    // picked without a branch on the times; ties keep the node on the path, as always.
    Node cur{time, node_[k].id};
    while (k > 1) {
      const Node sib = node_[k ^ 1u];
      const bool take = sib.time < cur.time;
      const Node winner{take ? sib.time : cur.time, take ? sib.id : cur.id};
      Node& parent = node_[k >> 1];
      // Nothing above changes once a parent keeps its winner (same disk, same time).
      if (winner.id == parent.id && winner.time == parent.time) break;
      parent = winner;
      cur = winner;
      k >>= 1;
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
