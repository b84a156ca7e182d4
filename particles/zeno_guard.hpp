#pragma once
// The Zeno / collapse guard (issue 3): counts collisions per disk within the current cycle; when a
// disk exceeds the scene's bound (run.max_events_per_disk_cycle), or the whole box exceeds the bound
// times N, the run stops with a message that names the cause and where it happened.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace vgas::particles {

class ZenoGuard {
 public:
  ZenoGuard(double bound_per_disk, int disks)
      : bound_(bound_per_disk > 4e9 ? 4000000000u : static_cast<std::uint32_t>(bound_per_disk)),
        total_bound_(bound_per_disk * disks),
        count_(disks, 0) {}
  // Counts one collision of disk i; true when the bound is broken.
  bool count(int i) {
    ++total_;
    return ++count_[i] > bound_ || static_cast<double>(total_) > total_bound_;
  }
  void new_cycle() {
    std::fill(count_.begin(), count_.end(), 0u);
    total_ = 0;
  }
  std::size_t bytes() const { return count_.capacity() * sizeof(std::uint32_t); }

  // What went wrong, from the disk that broke the bound: the kind of its last collision and its gaps
  // to the piston and the lid say whether it is pinned to a wall or caught in an inelastic collapse
  // among disks, and where.
  std::string diagnose_disk(int i, double x, double z, double piston_gap, double lid_gap, double d, double t,
                            double period, bool at_wall) const;  // zeno_guard.cpp (a cold path)

 private:
  std::uint32_t bound_;
  double total_bound_;
  std::vector<std::uint32_t> count_;
  long long total_ = 0;
};

}  // namespace vgas::particles
