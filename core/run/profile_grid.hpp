#pragma once
// Profiles on a fixed z grid (docs/physics.md §3), accumulated from samples of disk states, with
// standard errors from batch means. Shared by the particle and DSMC levels.
//
// Usage: for each sampling instant, call add() once per disk with the weight (time) the sample
// stands for, and add_time() once with that weight; call next_batch() at the end of every
// measured cycle. Time-uniform averages follow from sampling at regular times.
//
// Errors (issue 13): the cycles are kept in blocks of equal length (one cycle per block until
// max_blocks are full, then neighbouring blocks are merged and the length doubles), and every
// error comes from the autocorrelation of the block series (core/stats/correlated_error.hpp), so the
// correlation between cycles is in the error whatever the run length.
#include <vector>

#include "core/run/result.hpp"

namespace vgas {

class ProfileAccumulator {
 public:
  // z grid of `bins` bins over [z_lo, z_hi]; `width` = L (for a number density per m^2); `mass` for
  // temperatures; `phase_bins` > 0 also keeps profiles per bin of the piston phase (0 = lowest).
  // `time_average` false (with phase bins): the time average's moments are not accumulated (T_bed's
  // grid needs the phase sets only; result()'s set 0 is then empty).
  ProfileAccumulator(double z_lo, double z_hi, int bins, double width, double mass, int phase_bins = 0,
                     bool time_average = true);

  void add(double z, double vx, double vz, double weight, double phase = 0.0) {
    const int b = bin_of(z);
    if (b < 0) return;
    if (time_average_) accumulate(sets_[0], b, vx, vz, weight);
    if (phase_bins_ > 0) accumulate(sets_[1 + phase_bin(phase)], b, vx, vz, weight);
  }
  void add_time(double weight, double phase = 0.0);
  void next_batch();  // a measured cycle ended (call at every whole-cycle boundary)
  // [choice] At most this many blocks per set: memory (4 x bins doubles each) stays bounded.
  static constexpr int max_blocks = 512;

  // [0]: time average; then one set per phase bin. Fields n, T, T_x, T_z, u_z with stderr.
  std::vector<ProfileSet> result() const;
  // T_bed = sum n T / sum n over the (z, phase) bins, T of each about that bin's own mean velocity
  // (docs/physics.md §3.4: the thermal part, the coherent oscillation with the piston removed);
  // with no phase bins, over the time-averaged z bins. Its error from the correlated block series.
  Estimate bed_temperature() const;

  int bins() const { return bins_; }
  int bin_of(double z) const {
    // Compare before truncating: a cast rounds toward zero, which would put z just below z_lo in bin 0.
    const double u = (z - z_lo_) * inv_dz_;
    return (u >= 0 && u < bins_) ? static_cast<int>(u) : -1;
  }

 private:
  struct Sums {  // per batch, per bin: weight-summed moments, in one allocation per block
    std::vector<double> data;  // w, vx2, vz, vz2, each over the bins
    std::size_t n() const { return data.size() / 4; }
    double& w(std::size_t b) { return data[b]; }
    double& vx2(std::size_t b) { return data[n() + b]; }
    double& vz(std::size_t b) { return data[2 * n() + b]; }
    double& vz2(std::size_t b) { return data[3 * n() + b]; }
    double w(std::size_t b) const { return data[b]; }
    double vx2(std::size_t b) const { return data[n() + b]; }
    double vz(std::size_t b) const { return data[2 * n() + b]; }
    double vz2(std::size_t b) const { return data[3 * n() + b]; }
  };
  struct Set {
    std::vector<Sums> batches;   // closed blocks of cycles_per_block_ cycles
    Sums current;
    std::vector<double> time;    // sampled time per closed block
    double current_time = 0;
    double phase_lo = 0, phase_hi = 1;
  };
  static void merge_neighbours(Set& s);
  static void accumulate(Set& s, int b, double vx, double vz, double w) {
    s.current.w(b) += w;
    s.current.vx2(b) += w * vx * vx;
    s.current.vz(b) += w * vz;
    s.current.vz2(b) += w * vz * vz;
  }
  int phase_bin(double phase) const {
    int k = static_cast<int>(phase * phase_bins_);
    return k < 0 ? 0 : (k >= phase_bins_ ? phase_bins_ - 1 : k);
  }
  Sums empty_sums() const;
  ProfileSet finish(const Set& s) const;

  double z_lo_, z_hi_, inv_dz_, width_, mass_;
  int bins_, phase_bins_;
  bool time_average_;
  int cycles_per_block_ = 1, cycles_in_block_ = 0;
  std::vector<Set> sets_;
};

// The grid T_bed is measured on at the particle and DSMC levels, whatever profiles the scene asks
// for, so that T_bed is one observable [choice, docs/physics.md §3.4]: z bins from the piston's
// lowest position to the lid, phase bins of the piston narrow enough that each bin's mean velocity
// is the mean flow at one phase (docs/validation/2026-12-23-tbed-phase-bins.md).
struct BedGrid {
  int z_bins, phase_bins;
};
// Both counting levels sample it at the run schedule's 16 T_bed samples per cycle, the same phases
// every cycle, one per phase bin (core/run/run_schedule.hpp): the particle level exactly,
inline constexpr BedGrid particle_bed_grid{60, 16};
// DSMC by ending steps on them (dsmc/vibrated_box.cpp). DSMC's z bins are coarser: fewer disks per
// bin (the bias of a bin's sample mean, §3.4).
inline constexpr BedGrid dsmc_bed_grid{30, 16};
ProfileAccumulator bed_temperature_grid(const BedGrid& grid, double z_lo, double z_hi, double width, double mass);

// Horizontal clustering (docs/physics.md §3): the coefficient of variation of disk counts in `columns`
// equal columns over x, divided by its value for independent uniform positions
// (sqrt(columns / N)), so 1 means "as uniform as random" and >> 1 a cluster; and the fraction
// of disks in the densest quarter of the columns (contiguous, periodic).
struct Clustering {
  double contrast = 0;
  double densest_quarter_fraction = 0;
};
Clustering clustering_measure(const std::vector<double>& x, double width, int columns);

// The contrast a measure on N_sim simulated disks implies for the N real ones (DSMC). For counts
// with column probabilities p_j, E[contrast^2] = 1 + (N - 1) c / (c - 1) sum_j (p_j - 1/c)^2: the
// density field's variation weighs N - 1 times, so on N_sim disks a cluster of the same shape reads
// far from 1 (Fig. 3b at sim_per_real = 12: 8.5 against the particles' 2.3). Hence
// 1 + (N - 1) / (N_sim - 1) (contrast^2 - 1), exact in expectation, at least 0 (N_sim < N).
double real_disk_contrast(double simulated_contrast, double simulated_disks, double real_disks);

// The measure's columns: about five diameters wide, at least 4 [choice, docs/particles.md]; both
// stochastic levels measure with it, and the DSMC cells must be as narrow to resolve it
// (dsmc/cell_columns.hpp).
int clustering_columns(double width, double diameter);

}  // namespace vgas
