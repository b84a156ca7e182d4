#pragma once
// Where the cell rows go (docs/physics.md §6.3, "Cell size <~ l/3 of the local mean free path where the gas
// is dense, >= 20 simulated disks per occupied cell"): a fine histogram of the time-averaged density
// and kinetic energy over z, and the planner that turns it into graded row edges. The grid is
// rebuilt from it as the profile settles (every cycle early in the transient, then now and then).
#include <algorithm>
#include <vector>

namespace vgas::dsmc {

class DensityHistogram {
 public:
  DensityHistogram(double z_lo, double z_hi, int bins);
  int bins() const { return static_cast<int>(count_.size()); }
  double z_lo() const { return z_lo_; }
  double bin_width() const { return dz_; }
  // One sampling instant: the disks (call add per disk), then the piston's exclusion height (centres
  // cannot be below it) so that partly covered bins are averaged over the time they are open.
  void add(double z, double v2) {
    const int b = static_cast<int>((z - z_lo_) * inv_dz_);
    if (b < 0 || b >= bins()) return;
    count_[b] += 1, v2_[b] += v2;
  }
  void close_sample(double lowest_centre);
  void clear();
  double samples() const { return samples_; }
  // Mean simulated disks per sample in bin b (over the time the bin is open), and <v^2> there.
  // The open time counts as at least a tenth of the samples [choice]: the bin at the bottom of the
  // piston's stroke is open only a sliver of the cycle, and a disk riding the piston there would
  // otherwise fake a density of 1/sliver (seen: a histogram collision rate of 3e13/s, which
  // capped every cycle's steps at 100 x steps_per_period). While such a bin is open, the
  // collider measures its rate itself (CollisionTally::peak_rate) and refines the steps.
  double mean_count(int b) const {
    const double open = std::max(open_[b], min_open_share * samples_);
    return open > 0 ? count_[b] / open : 0.0;
  }
  static constexpr double min_open_share = 0.1;
  double mean_v2(int b) const { return count_[b] > 0 ? v2_[b] / count_[b] : 0.0; }

 private:
  double z_lo_, dz_, inv_dz_;
  std::vector<double> count_, v2_, open_;
  double samples_ = 0;
};

struct LayoutKnobs {
  double cell_per_mfp = 0.33;  // row height / local mean free path
  int min_per_cell = 20;       // simulated disks per cell (statistics win over resolution)
  int columns = 1;
  double diameter = 0.002, mass = 3e-5;
  double weight = 0.25;  // real disks per simulated disk
  double width = 0.2;    // m
  double gravity = 0;    // m/s^2 (limits rows to a quarter of the local scale height T/(m g))
  double max_row_fraction = 0.125;  // no row taller than this fraction of the box
};

// Row edges (on the histogram's bin edges) from the time-averaged profile.
std::vector<double> plan_row_edges(const DensityHistogram& h, const LayoutKnobs& k);

// The shortest local Enskog collision time 1 / (2 n d chi sqrt(pi T / m)) over the rows.
double shortest_collision_time(const DensityHistogram& h, const std::vector<double>& edges, const LayoutKnobs& k);

}  // namespace vgas::dsmc
