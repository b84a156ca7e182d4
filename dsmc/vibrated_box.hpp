#pragma once
// The DSMC simulation of the vibrated box (docs/physics.md §6): simulated disks of weight W = N / N_sim
// between the piston and the lid, periodic in x. One time step = exact streaming with wall bounces
// (WallStreamer), a counting sort into cells (CellSorter), the Enskog collision step
// (EnskogCollider), then the measurements. The grid is re-planned from the time-averaged profile
// (cell_layout) and the time step re-chosen at cycle boundaries, so steps tile whole cycles.
#include <chrono>
#include <optional>
#include <vector>

#include "core/solver.hpp"
#include "dsmc/box_measurements.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_layout.hpp"
#include "dsmc/cell_sort.hpp"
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
  // One time step of length dt_; returns the peak local collision frequency seen.
  template <bool Gravity, class Law, bool Spin>
  double step(EnskogCollider<Law, Spin>& collider, SimulatedCycleTotals& cycle);
  // Steps for `time` seconds of a gas whose peak local collision frequency is `rate`.
  int steps_for(double time, double rate);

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
  int columns_;
  ParticleArrays p_;
  std::optional<CellGrid> grid_;
  CellSorter sorter_;
  CellOccupancy occ_;
  std::vector<double> cell_density_, cell_area_;
  WallStreamer streamer_;
  RandomStream rng_;
  DensityHistogram histogram_;
  LayoutKnobs knobs_;
  BoxMeasurements measurements_;

  int steps_per_cycle_ = 200;
  double dt_ = 0, t_ = 0;
  long long steps_ = 0;
  double next_series_ = 0;
  CollisionTally collisions_, measured_collisions_;
  long long measured_steps_ = 0;
  double occupied_cells_sum_ = 0;
  long long rebuilds_ = 0;
  long long sticks_ = 0;
  double outside_ = 0;
  int steps_cap_hits_ = 0;
  double max_collisions_per_disk_step_ = 0;
  double histogram_rate_ = 0;  // collision frequency from the time-averaged profile (1/s)
  double peak_rate_ = 0;       // peak local collision frequency of the last cycle (1/s)
  long long refinements_ = 0;  // cycles whose steps were refined on the way
  bool measuring_ = false;
  Result result_;
  std::chrono::steady_clock::time_point wall_start_;
};

}  // namespace vgas::dsmc
