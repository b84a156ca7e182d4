#pragma once
// The DSMC simulation of the vibrated box (docs/physics.md §6): simulated disks of weight W = N / N_sim
// between the piston and the lid, periodic in x. One time step = exact streaming with wall bounces
// (WallStreamer), a counting sort into cells (CellSorter), the Enskog collision step
// (EnskogCollider), then the measurements. The grid is re-planned from the time-averaged profile
// (cell_layout) and the time step re-chosen at cycle boundaries, so steps tile whole cycles.
#include <chrono>
#include <optional>
#include <vector>

#include "core/run/solver.hpp"
#include "dsmc/box_measurements.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_layout.hpp"
#include "dsmc/cell_sort.hpp"
#include "dsmc/closure_times.hpp"
#include "dsmc/enskog_collider.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/random_stream.hpp"
#include "dsmc/settings.hpp"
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
  // What a cycle counts: the ledger's totals in simulated-disk units (BoxMeasurements weights them)
  // and the streaming's checks.
  struct CycleCounts {
    CycleTotals totals;
    StreamChecks checks;
  };
  // One time step of length dt_; `bed_sample`: the step ends on one of T_bed's phases, sampled where
  // the cycle's kinetic energy integral reads the disks (after streaming, before the collisions).
  template <bool Gravity, class Law, bool Spin>
  void step(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, bool bed_sample = false);
  // The streaming of one step with the closure test's kinetic samples that fall inside it, each at its
  // exact time: the streaming is split there (exact flights: the same trajectory up to round-off).
  template <bool Gravity, bool Spin>
  void stream_with_closure_samples(CycleCounts& cycle);
  // The next step's length with `remaining` seconds left in the cycle, and whether it ends it.
  struct TimeStep {
    double dt;
    bool last;
  };
  TimeStep next_time_step(double remaining);

  void place_initial_disks();
  void sample_histogram();
  void plan_grid();
  void update_cell_density();
  double stored_energy() const;
  double momentum_z() const;
  void record_time_series();
  Snapshot snapshot_now() const;  // the simulated disks and the piston at t_
  void finish(Result& out);

  Scene scene_;
  const Settings settings_;  // the scene's [dsmc] knobs, looked up once
  // A copy, not a reference: callers pass temporaries (VibratedBox box(s, RunControl{}, quiet)) and
  // run() is called later; a reference dangled (ASan: stack-use-after-scope).
  const RunControl control_;
  Progress& progress_;
  int real_disks_;
  double weight_, diameter_, radius_, mass_, width_, z_lid_, period_, g_;
  // Where the steps of a cycle end (besides its end), as times after the cycle's start, ascending:
  // T_bed's phases (sampled after streaming, before the collisions) and, when the closure fields are
  // asked, the windows' boundaries (after the collisions); a boundary on the cycle's end is end_window_.
  struct Stop {
    double offset;
    bool bed;
    int window;  // the closure window starting here, or -1
  };
  std::vector<Stop> stops_;
  int end_window_ = -1;
  int bed_phases_ = 0;
  std::optional<ClosureTimes> closure_times_;  // [measure] closure only
  ClosureSampler* closure_ = nullptr;          // owned by measurements_
  int columns_;
  ParticleArrays p_;
  std::optional<CellGrid> grid_;
  CellSorter sorter_;
  CellOccupancy occ_;
  std::vector<double> cell_density_;
  WallStreamer streamer_;
  RandomStream rng_;
  DensityHistogram histogram_;
  LayoutKnobs knobs_;
  BoxMeasurements measurements_;

  double dt_ = 0, t_ = 0;
  long long steps_ = 0;
  double next_series_ = 0;
  CollisionTally collisions_, measured_collisions_;
  long long measured_steps_ = 0;
  double occupied_cells_sum_ = 0;
  long long rebuilds_ = 0;
  long long rides_ = 0;
  double outside_ = 0;
  long long steps_cap_hits_ = 0;  // measured steps at the shortest allowed
  double max_collisions_per_disk_step_ = 0;
  double histogram_rate_ = 0;  // collision frequency from the time-averaged profile (1/s)
  double expected_rate_ = 0;   // of the fastest cell in the last step: sets the time step (1/s)
  double rule_collisions_ = 0;  // the rule's rate times the step, summed over the measured steps
  long long rule_steps_ = 0;
  double shortest_step_ = 1e300, longest_step_ = 0;  // over the measured steps
  int cycles_measured_ = 0;
  double densest_cell_collisions_ = 0;  // summed over the measured steps (a check on the rule)
  long long densest_cell_steps_ = 0;
  bool measuring_ = false;
  Result result_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace vgas::dsmc
