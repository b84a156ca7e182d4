#pragma once
// What a DSMC run of the vibrated box measures (PHYSICS.md §3), in REAL-disk units: every simulated
// total is multiplied by the weight W = N / N_sim. Per-cycle totals give batch means over whole
// cycles (lid rate, impulse, pressure, piston force, powers, T_total, the balances); profiles,
// snapshots, time series and clustering are kept only when the scene's [measure] lists them
// (profiles are always accumulated on a coarse internal grid for T_bed).
#include <optional>
#include <vector>

#include "core/batch_means.hpp"
#include "core/profile_grid.hpp"
#include "core/result.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/wall_streaming.hpp"

namespace vgas::dsmc {

// One cycle's totals in simulated-disk units.
struct CycleTotals {
  WallTally walls;
  double disk_loss = 0;         // J
  double kinetic_integral = 0;  // time integral of the translational kinetic energy (J s)
  double energy_change = 0;     // stored (kinetic + rotational + potential) energy, end minus start (J)
  double momentum_change = 0;   // total z momentum, end minus start (N s)
  double duration = 0;          // s
};

class BoxMeasurements {
 public:
  BoxMeasurements(const Scene& scene, double weight, int sim_disks);

  void add_cycle(const CycleTotals& c);
  std::size_t cycles() const { return lid_impulse_.size(); }
  Estimate pressure() const;  // so far, for the rel_error stopping rule

  // A sampling instant for profiles / T_bed standing for `weight_time` seconds.
  void sample_profiles(const ParticleArrays& p, double phase, double weight_time);
  void next_profile_batch() { profiles_.next_batch(); }
  void sample_clustering(const ParticleArrays& p);

  // Observables, power, balances and the optional measurements into `out`.
  void fill(Result& out) const;

 private:
  const Scene& scene_;
  double weight_;
  int sim_disks_;
  bool user_profiles_;
  ProfileAccumulator profiles_;
  CycleSeries lid_impulse_, lid_hits_, piston_impulse_, piston_work_, loss_disks_, loss_lid_, loss_piston_,
      kinetic_integral_, momentum_change_, energy_change_, duration_;
  CycleSeries cluster_contrast_, cluster_quarter_;
};

}  // namespace vgas::dsmc
