#pragma once
// The DSMC simulation of the vibrated box (docs/physics.md §6): simulated disks of weight W = N / N_sim
// between the piston and the lid, periodic in x. One time step = exact streaming with wall bounces
// (WallStreamer), a counting sort into cells (CellSorter), the Enskog collision step
// (EnskogCollider), then the measurements. The run steps to the next trigger of core's run schedule
// (core/run/run_schedule.hpp; docs/dsmc.md, "Run schedule"): steps end on the stops (cycle ends,
// T_bed's samples, the closure windows' boundaries), the reads (profile samples, time series, the
// phase sample, movie frames) see the disks streamed to their exact times on a copy, the closure
// samples inside the run's own streaming. The grid is re-planned from the time-averaged profile
// (cell_layout) at cycle ends.
#include <optional>
#include <vector>

#include "core/run/run_clock.hpp"
#include "core/run/run_cycles.hpp"
#include "core/run/run_schedule.hpp"
#include "core/run/solver.hpp"
#include "dsmc/box_measurements.hpp"
#include "dsmc/box_samples.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_layout.hpp"
#include "dsmc/cell_sort.hpp"
#include "dsmc/enskog_collider.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/random_stream.hpp"
#include "dsmc/settings.hpp"
#include "dsmc/step_counters.hpp"
#include "dsmc/time_step_rule.hpp"
#include "dsmc/wall_streaming.hpp"

namespace vgas::dsmc {

class VibratedBox {
 public:
  // Throws InputError for knobs the level cannot honour.
  VibratedBox(const Scene& scene, const RunControl& control, Progress& progress);
  VibratedBox(const VibratedBox&) = delete;  // the measurements refer to the owned scene
  VibratedBox& operator=(const VibratedBox&) = delete;
  Result run();

  int simulated_disks() const { return static_cast<int>(p_.size()); }
  // The simulated disks (after run(): the final state), for tests.
  const ParticleArrays& particles() const { return p_; }
  double weight() const { return weight_; }

 private:
  template <bool Gravity, class Law, bool Spin>
  Result run_with(const Law& law);
  // What a cycle counts: the ledger's totals in simulated-disk units (BoxMeasurements weights them),
  // the streaming's checks, and the stored energy and z momentum at its start.
  struct CycleCounts {
    CycleTotals totals;
    StreamChecks checks;
    double start_energy = 0, start_momentum = 0;
  };
  // One time step from t_ to `end`; `bed_sample`: the step ends on one of T_bed's samples, taken
  // where the cycle's kinetic energy integral reads the disks (after streaming, before the collisions).
  template <bool Gravity, class Law, bool Spin>
  void step(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, const RunCycles& cycles, double end, bool bed_sample);
  // The streaming of one step, split at the closure test's kinetic samples that fall inside it, each
  // read at its exact time (exact flights: the same trajectory up to round-off).
  template <bool Gravity, bool Spin>
  void stream(CycleCounts& cycle, bool measuring);
  // The step's counters and the check on the time-step rule (its densest cell).
  template <class Law, bool Spin>
  void count_step(const EnskogCollider<Law, Spin>& collider, const CollisionTally& tally, bool measuring);
  // The reads due in [t_, end), each from the disks at its time (state_at), before the step moves them.
  template <bool Gravity, bool Spin>
  void read_until(double end, const RunCycles& cycles);
  // The disks at t in [t_, t_ + dt_]: the run's own at t_, else a copy streamed there from t_ (the
  // run's disks untouched: a read changes no measurement and no other read).
  template <bool Gravity, bool Spin>
  const ParticleArrays& state_at(double t);
  void read(const RunSchedule::Due& due, const ParticleArrays& at, const RunCycles& cycles);
  // The stop due at t_ (after the collisions of the step that ended there); true: the run is complete.
  template <class Law, bool Spin>
  bool meet_stop(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, RunCycles& cycles);
  template <class Law, bool Spin>
  bool end_cycle(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, RunCycles& cycles);
  template <class Law, bool Spin>
  void begin_cycle(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, bool measuring);

  void place_initial_disks();
  void sample_histogram();
  // After each step: the cell planner's profile, on its own cadence (vibrated_box.cpp).
  void feed_planner(bool cycle_ends);
  void plan_grid();
  void update_cell_density();
  double stored_energy() const;
  double momentum_z() const;
  void finish(Result& out);

  Scene scene_;
  const Settings settings_;  // the scene's [dsmc] knobs, looked up once
  // A copy, not a reference: callers pass temporaries (VibratedBox box(s, RunControl{}, quiet)) and
  // run() is called later; a reference dangled (ASan: stack-use-after-scope).
  const RunControl control_;
  Progress& progress_;
  int real_disks_;
  double weight_, diameter_, radius_, mass_, width_, z_lid_, period_, g_;
  // Core's run schedule split by how the run meets each trigger (docs/dsmc.md, "Run schedule"):
  // steps end on the stops, the reads see the disks at their times, the closure samples split the
  // streaming. Times within round-off of each other (1e-9 period) count as one.
  double same_;
  RunSchedule stops_, reads_, closure_samples_;
  double bed_weight_, profile_weight_;  // the seconds a T_bed or profile sample stands for
  ClosureSampler* closure_ = nullptr;  // owned by measurements_
  int columns_;
  ParticleArrays p_;
  ParticleArrays look_;  // the disks streamed to a read's time (state_at)
  std::optional<CellGrid> grid_;
  CellSorter sorter_;
  CellOccupancy occ_;
  std::vector<double> cell_density_;
  WallStreamer streamer_;
  RandomStream rng_;
  DensityHistogram histogram_;
  LayoutKnobs knobs_;
  BoxMeasurements measurements_;
  BoxSamples samples_;
  TimeStepRule time_step_;
  StepCounters counters_;

  double dt_ = 0, t_ = 0;
  double since_planner_sample_ = 0;
  Result result_;
  RunClock clock_;
};

}  // namespace vgas::dsmc
