#pragma once
// The engine's measurement operations (HOOMD-style: created from the scene's [measure], called by
// the run loop when their trigger in core/run/run_schedule.hpp is due): the T_bed grid and the profiles,
// the time series, the snapshots and the clustering measure at the snapshot phase, and the movie
// frames. They read every disk brought to the sample time (DisksAt, filled by the engine), so they
// are compiled once rather than once per instantiation of Engine<E>.
#include <optional>
#include <vector>

#include "core/run/closure_sampler.hpp"
#include "core/run/profile_grid.hpp"
#include "core/run/result.hpp"
#include "core/run/run_schedule.hpp"
#include "core/scene/scene.hpp"
#include "core/stats/batch_means.hpp"
#include "particles/disk_state.hpp"

namespace vgas::particles {

class Samplers {
 public:
  // References: the scene outlives the engine that owns these (engine_entry.hpp).
  Samplers(const Scene& scene, const EngineConstants& constants);

  // Trigger::bed_sample and Trigger::profile_sample, measured cycles only. The one sampler the engine
  // feeds itself, disk by disk (16 samples of every disk per cycle, 80 with profiles: as many as the
  // events of a cycle at n = 3, too many to copy the disks into a DisksAt first, which cost 1% of the
  // instructions):
  //   auto s = samplers.bed_sample(t);  for each disk: s.add(z, vx, vz);  s.close();
  // A bed sample feeds the T_bed grid (core/run/profile_grid.hpp: particle_bed_grid) alone, a profile
  // sample the asked-for profiles alone: T_bed is the same observable whatever profiles are asked.
  struct GridSample {
    ProfileAccumulator& grid;
    double weight, phase;
    void add(double z, double vx, double vz) { grid.add(z, vx, vz, weight, phase); }
    void close() { grid.add_time(weight, phase); }
  };
  GridSample bed_sample(double t);
  GridSample profile_sample(double t);  // only with [measure] profiles (the schedule has none without)
  // Trigger::series_sample (all cycles); `spin` is empty for smooth disks.
  void sample_series(const DisksAt& at, const std::vector<double>& spin);
  // Trigger::phase_sample, measured cycles only (in measured cycle `measured`, from 0): a snapshot
  // when SnapshotCadence says one is due, and the clustering measure.
  void sample_phase(const DisksAt& at, double piston_z, int measured);
  // Trigger::movie_frame: frame k at phase k / frames, as scheduled (exact times).
  void take_movie_frame(const DisksAt& at, double piston_z);
  // The closure test's fields (core/run/closure_sampler.hpp), when [measure] closure asks for them; the
  // engine feeds it at its triggers and at every collision.
  ClosureSampler* closure() { return closure_ ? &*closure_ : nullptr; }
  // At each cycle end, after the ledger took the cycle.
  void end_cycle(bool measuring);
  // T_bed over the measured cycles so far (closed blocks), for a precision target on it.
  Estimate bed_temperature() const { return bed_.bed_temperature(); }
  // The clustering contrast over the measured cycles so far, for a precision target on it.
  Estimate clustering_contrast() const { return cluster_contrast_.size() ? cluster_contrast_.mean() : Estimate{}; }
  // T_bed, the profiles, the clustering means, snapshots, movie and time series into `out`;
  // `measured` when the ledger holds at least one cycle.
  void finish(Result& out, bool measured);

 private:
  Snapshot snapshot(const DisksAt& at, double phase, double piston_z) const;

  const Scene& scene_;
  EngineConstants c_;
  double bed_weight_, profile_weight_;  // the seconds a sample stands for (core/run/run_schedule.hpp)
  SnapshotCadence cadence_;
  ProfileAccumulator bed_;  // the internal T_bed grid, always
  std::optional<ProfileAccumulator> profiles_;  // the asked-for profiles
  std::optional<ClosureSampler> closure_;
  CycleSeries cluster_contrast_, cluster_quarter_;
  std::vector<double> cluster_contrast_cycle_, cluster_quarter_cycle_;
  std::vector<Snapshot> snapshots_, movie_;
  TimeSeries series_;
};

}  // namespace vgas::particles
