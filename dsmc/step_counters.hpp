#pragma once
// The DSMC run's counters (as the particle engine's particles/event_counters.hpp): steps,
// collisions and candidates (all, and over the measured steps), the occupied cells and each measured
// step's densest cell, the step lengths, the grid rebuilds and the streaming's checks; and the
// diagnostics they give (docs/dsmc.md).
#include <map>
#include <string>

#include "dsmc/enskog_collider.hpp"
#include "dsmc/wall_streaming.hpp"

namespace vgas::dsmc {

struct StepCounters {
  long long steps = 0, measured_steps = 0;
  int measured_cycles = 0;
  long long rebuilds = 0;         // grid plans
  CollisionTally all, measured;   // candidates, collisions, majorant violations (and, measured, band cells)
  double occupied_cells = 0;      // summed over the measured steps
  // The check on the time-step rule: what the disks of each measured step's densest cell (by the
  // weighted density chi sees, not the contact layer a wall collects) did, summed.
  double densest_cell_collisions = 0;
  long long densest_cell_steps = 0;
  double max_collisions_per_disk_step = 0;
  double shortest_step = 1e300, longest_step = 0;  // over the measured steps
  long long rides = 0;  // StreamChecks, over all cycles
  double outside = 0;   // m, the largest

  // Every step's tally.
  void add_step(const CollisionTally& tally);
  // A measured step of length dt over `disks` simulated disks, `occupied` cells, and the
  // collisions per disk of its densest cell (negative: no cell had min_per_cell disks).
  void add_measured_step(const CollisionTally& tally, double dt, double disks, int occupied, double densest_per_disk);
  void add_cycle(const StreamChecks& checks);
  // steps, steps_per_cycle, the time step's range, collisions, candidates, acceptance, ..., into `dg`.
  void write(std::map<std::string, double>& dg, double dt, double disks, double diameter) const;
};

}  // namespace vgas::dsmc
