#pragma once
// Symmetric per-disk neighbour lists for the displacement-shell design (docs/particles.md,
// "Neighbour structures"). Each disk keeps an anchor (its position at its last rebuild) and stays
// inside the square |x - x_A|, |z - z_A| <= s until its shell-exit event; two disks can then touch
// only if their anchors' squares of half-side 2s, swept by a disk of diameter d, overlap, which is
// `could_touch`. One block of slots per disk, all blocks of one size, doubled when a list outgrows
// it (rare, deterministic): a proven bound (anchors are at least d - 2 sqrt(2) s apart) is 5-25
// times the typical list and cost a factor of cache misses at N = 10^4.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vgas::particles {

// The shell's half-side s for disks of diameter d in a box of width L [choice, docs/particles.md]:
// 0.25 d (measured at area fractions 0.6 and 0.7: 0.1 d rebuilt 1.3 lists per collision, 0.2-0.3 d
// within 5% of each other), and below (L - 2d) / 8 so that the nearest periodic image of a list
// partner is the one it can meet (it is within d + 4s of the disk until either leaves its shell).
inline double shell_for(double d, double L) { return std::min(0.25 * d, 0.999 * (L - 2.0 * d) / 8.0); }
// Cells for building lists: anchors that could touch are less than d + 2s apart in x and in z.
inline double list_cell_size(double d, double s) { return (d + 2.0 * s) * (1.0 + 1e-9); }

class NeighbourLists {
 public:
  NeighbourLists() = default;
  // `disks` disks of diameter d with shells of half-side s (s < d / (2 sqrt 2)).
  NeighbourLists(int disks, double d, double s) : d_(d), s_(s), cap_(8) {
    slot_.assign(static_cast<std::size_t>(disks) * cap_, -1);
    count_.assign(disks, 0);
  }
  // Whether two disks anchored dx, dz apart (minimum image) can meet while both stay in their shells.
  bool could_touch(double dx, double dz) const {
    const double ex = std::max(std::abs(dx) - 2.0 * s_, 0.0), ez = std::max(std::abs(dz) - 2.0 * s_, 0.0);
    return ex * ex + ez * ez < d_ * d_ * (1.0 + 1e-9);  // a margin far above round-off
  }
  int size(int i) const { return count_[i]; }
  const std::int32_t* begin(int i) const { return &slot_[static_cast<std::size_t>(i) * cap_]; }
  const std::int32_t* end(int i) const { return begin(i) + count_[i]; }
  void add(int i, int j) {
    if (count_[i] >= cap_) [[unlikely]] grow();
    slot_[static_cast<std::size_t>(i) * cap_ + count_[i]++] = j;
  }
  // Removes j from i's list (swap with the last entry).
  void remove(int i, int j) {
    std::int32_t* b = &slot_[static_cast<std::size_t>(i) * cap_];
    std::int32_t* e = b + count_[i];
    std::int32_t* it = std::find(b, e, j);
    if (it != e) *it = *(e - 1), --count_[i];
  }
  void clear(int i) { count_[i] = 0; }
  double shell() const { return s_; }
  int capacity() const { return cap_; }
  std::size_t bytes() const { return slot_.capacity() * sizeof(std::int32_t) + count_.capacity() * sizeof(std::int32_t); }

 private:
  void grow() {
    const int cap = 2 * cap_;
    std::vector<std::int32_t> slot(count_.size() * static_cast<std::size_t>(cap), -1);
    for (std::size_t i = 0; i < count_.size(); ++i)
      std::copy_n(&slot_[i * cap_], count_[i], &slot[i * cap]);
    slot_.swap(slot);
    cap_ = cap;
  }
  double d_ = 0, s_ = 0;
  int cap_ = 0;
  std::vector<std::int32_t> slot_;
  std::vector<std::int32_t> count_;
};

}  // namespace vgas::particles
