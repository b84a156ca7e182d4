#pragma once
// What a DSMC run reads of its disks at a trigger's exact time and keeps as it is (docs/dsmc.md,
// "Run schedule"): the time series, the snapshots at the snapshot phase (core's SnapshotCadence) and
// the movie frames, each from the disks as streamed to that time (VibratedBox::state_at), in
// real-disk units where a value is extensive (the energy E).
#include <vector>

#include "core/model/piston.hpp"
#include "core/run/result.hpp"
#include "core/run/run_schedule.hpp"
#include "core/scene/scene.hpp"
#include "dsmc/particle_arrays.hpp"

namespace vgas::dsmc {

class BoxSamples {
 public:
  // `weight`: real disks per simulated disk.
  BoxSamples(const Scene& scene, double weight);

  // Trigger::series_sample: T_total, T_x, T_z (per simulated disk) and the stored energy E.
  void series(const ParticleArrays& at, double t);
  // Trigger::phase_sample in measured cycle `measured` (from 0): a snapshot when one is due.
  void phase(const ParticleArrays& at, double t, int measured);
  // Trigger::movie_frame: frame k at phase k / frames of the cycle after the transient.
  void movie_frame(const ParticleArrays& at, double t);
  // Into `out`, moved.
  void finish(Result& out);

 private:
  Snapshot snapshot(const ParticleArrays& at, double t, double phase) const;

  PistonMotion motion_;
  double weight_, mass_, g_, spin_inertia_;
  int frames_;
  double snapshot_phase_;
  SnapshotCadence cadence_;
  std::vector<Snapshot> snapshots_, movie_;
  TimeSeries series_;
};

}  // namespace vgas::dsmc
