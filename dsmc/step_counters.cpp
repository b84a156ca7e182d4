#include "dsmc/step_counters.hpp"

#include <algorithm>

namespace vgas::dsmc {

void StepCounters::add_step(const CollisionTally& tally) {
  all.candidates += tally.candidates, all.collisions += tally.collisions;
  all.violations += tally.violations;
  ++steps;
}

void StepCounters::add_measured_step(const CollisionTally& tally, double dt, double disks, int occupied, double densest_per_disk) {
  shortest_step = std::min(shortest_step, dt), longest_step = std::max(longest_step, dt);
  measured.candidates += tally.candidates, measured.collisions += tally.collisions;
  measured.violations += tally.violations, measured.band_cells += tally.band_cells;
  ++measured_steps;
  occupied_cells += occupied;
  if (densest_per_disk >= 0) densest_cell_collisions += densest_per_disk, ++densest_cell_steps;
  max_collisions_per_disk_step = std::max(max_collisions_per_disk_step, 2.0 * tally.collisions / disks);
}

void StepCounters::add_cycle(const StreamChecks& checks) {
  rides += checks.rides;
  outside = std::max(outside, checks.outside);
}

void StepCounters::write(std::map<std::string, double>& dg, double dt, double disks, double diameter) const {
  const double ms = static_cast<double>(std::max<long long>(measured_steps, 1));
  dg["steps"] = static_cast<double>(steps);
  dg["steps_per_cycle"] = measured_steps / static_cast<double>(std::max(1, measured_cycles));  // mean over the measured cycles
  dg["time_step"] = dt;
  dg["time_step_min"] = measured_steps > 0 ? shortest_step : dt;
  dg["time_step_max"] = measured_steps > 0 ? longest_step : dt;
  // Counted apart from the time-step rule: the collisions per disk per step in each step's densest
  // cell (with at least min_per_cell disks).
  dg["densest_cell_collisions_per_disk_per_step"] =
      densest_cell_steps > 0 ? densest_cell_collisions / static_cast<double>(densest_cell_steps) : 0.0;
  dg["collisions"] = static_cast<double>(all.collisions);
  dg["candidates"] = static_cast<double>(all.candidates);
  dg["collisions_per_step"] = measured.collisions / ms;
  dg["candidates_per_step"] = measured.candidates / ms;
  dg["collisions_per_disk_per_step"] = 2.0 * measured.collisions / ms / disks;
  dg["max_collisions_per_disk_per_step"] = max_collisions_per_disk_step;
  dg["acceptance"] = measured.candidates > 0 ? static_cast<double>(measured.collisions) / measured.candidates : 0.0;
  dg["majorant_refreshes"] = static_cast<double>(steps);  // (chi n)_max and w_max: every step, every cell
  dg["majorant_violations"] = static_cast<double>(all.violations);
  // The share of the cell steps whose candidates were drawn by partner bands (dsmc/enskog_collider.hpp).
  dg["band_cell_share"] = occupied_cells > 0 ? measured.band_cells / occupied_cells : 0.0;
  dg["mean_cells"] = occupied_cells / ms;  // occupied cells per step
  dg["grid_rebuilds"] = static_cast<double>(rebuilds);
  dg["wall_rides"] = static_cast<double>(rides);
  dg["max_outside_over_d"] = outside / diameter;
}

}  // namespace vgas::dsmc
