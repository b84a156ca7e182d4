#pragma once
// What a DSMC run of the vibrated box measures (docs/physics.md §3), in REAL-disk units: every simulated
// total is multiplied by the weight W = N / N_sim. Per-cycle totals go to core's CycleLedger (lid
// rate, impulse, pressure, piston force, powers, T_total, the balances, as at the particle level); profiles,
// snapshots, time series and clustering are kept only when the scene's [measure] lists them
// (T_bed is always measured on core's internal grid of z and phase bins, dsmc_bed_grid); the
// profiles carry the collisional stress p_coll too (dsmc/collisional_stress.hpp); the closure test's
// fields (core/run/closure_sampler.hpp) when [measure] closure asks, with the weight W applied at the end.
#include <optional>
#include <vector>

#include "core/run/closure_sampler.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/run/profile_grid.hpp"
#include "core/run/result.hpp"
#include "core/stats/batch_means.hpp"
#include "dsmc/collisional_stress.hpp"
#include "dsmc/particle_arrays.hpp"

namespace vgas::dsmc {

class BoxMeasurements {
 public:
  BoxMeasurements(const Scene& scene, double weight);

  // One cycle's totals in simulated-disk units: the ledger gets them times the weight W.
  void add_cycle(const CycleTotals& simulated);
  std::size_t cycles() const { return ledger_.cycles(); }
  // An observable of the cycle ledger, T_bed or the clustering contrast so far, for the stopping
  // rule's precision target.
  Estimate observable(const std::string& name) const;

  // A sampling instant of the asked-for profiles standing for `weight_time` seconds.
  void sample_profiles(const ParticleArrays& p, double phase, double weight_time);
  // One of T_bed's fixed phases (the run steps onto them), standing for `weight_time` seconds.
  void sample_bed(const ParticleArrays& p, double phase, double weight_time);
  void next_profile_batch() {
    bed_.next_batch();
    if (profiles_) profiles_->next_batch();
  }
  void sample_clustering(const ParticleArrays& p);
  // The collisions' share of the stress profile, where the collider books them (nullptr when the
  // scene measures no profiles).
  CollisionalStress* collisional_stress() { return stress_ ? &*stress_ : nullptr; }

  // The closure test's fields (nullptr when the scene does not ask for them): the collider and the
  // streamer book the collisions and wall contacts; the run calls these at the windows' boundaries
  // (every disk at phase k / phase_windows) and at the kinetic samples (`weight_time` seconds each,
  // the piston's surface height and velocity then).
  ClosureSampler* closure() { return closure_ ? &*closure_ : nullptr; }
  void closure_boundary(const ParticleArrays& p, int window, bool measuring);
  void closure_sample(const ParticleArrays& p, double weight_time, double piston_z, double piston_v);

  // Observables, power, balances and the optional measurements into `out`.
  void fill(Result& out) const;

 private:
  LedgerBox ledger_box() const;

  const Scene& scene_;
  double weight_;
  ProfileAccumulator bed_;  // the internal T_bed grid (core/run/profile_grid.hpp: dsmc_bed_grid), always
  std::optional<ProfileAccumulator> profiles_;  // the asked-for profiles
  std::optional<CollisionalStress> stress_;
  std::optional<ClosureSampler> closure_;
  CycleLedger ledger_;
  CycleSeries cluster_contrast_, cluster_quarter_;
};

}  // namespace vgas::dsmc
