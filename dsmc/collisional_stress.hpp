#pragma once
// The collisional part of the normal stress p_zz on the profile grid (docs/dsmc.md, "Stress
// profile"): an Enskog collision moves momentum between two centres a diameter apart, and every
// plane between them carries the upper disk's gain of z momentum. Per bin: that flux averaged over
// the bin's height, per unit width and time, in real-disk units. With the kinetic part n T_z it
// is the whole normal stress, which momentum conservation makes flat without gravity (the lid
// pressure everywhere), so the middle of a box gives the bulk equation of state apart from its
// walls. Kept only when the scene measures profiles.
#include <algorithm>
#include <vector>

#include "core/run/result.hpp"

namespace vgas::dsmc {

class CollisionalStress {
 public:
  CollisionalStress(double z_lo, double z_hi, int bins, double width);

  // One collision: the heights of the two centres and the upper disk's gain of z momentum (N s,
  // simulated disk).
  void add(double z_a, double z_b, double upper_gain) {
    const double lo = z_a < z_b ? z_a : z_b, hi = z_a < z_b ? z_b : z_a;
    int b = bin_of(lo);
    const int last = bin_of(hi);
    for (; b <= last; ++b) {
      const double bin_lo = z_lo_ + b * dz_;
      const double overlap = std::min(hi, bin_lo + dz_) - std::max(lo, bin_lo);
      if (overlap > 0) current_[b] += upper_gain * overlap;
    }
  }
  // A measured cycle of `duration` seconds ended; `weight` real disks per simulated disk.
  void close_cycle(double duration, double weight);
  // The field "p_coll" (N/m) with its error, onto the time-averaged profile set.
  void fill(ProfileSet& p) const;

 private:
  int bin_of(double z) const {
    const int b = static_cast<int>((z - z_lo_) / dz_);
    return b < 0 ? 0 : (b >= bins_ ? bins_ - 1 : b);
  }
  static constexpr int max_blocks = 512;  // as the profiles' (core/run/profile_grid.hpp)
  double z_lo_, dz_, width_;
  int bins_;
  std::vector<double> current_;
  std::vector<std::vector<double>> blocks_;  // per block of cycles, per bin: flux x height x time
  std::vector<double> block_time_;
  int cycles_per_block_ = 1, cycles_in_block_ = 0;
  double block_duration_ = 0;
};

}  // namespace vgas::dsmc
