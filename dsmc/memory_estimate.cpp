#include "dsmc/memory_estimate.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "dsmc/settings.hpp"

namespace vgas::dsmc {

MemoryEstimate estimate_memory(const Scene& s) {
  MemoryEstimate m;
  // dsmc/vibrated_box.cpp refuses more than 5e7 simulated disks itself.
  const double sims = std::max(1.0, std::round(settings(s).sim_per_real * s.disk_count()));
  // Per simulated disk: 2 x (x, z, vx, vz, spin) for the sort, its cell index, and the cells'
  // start, count, density and area at >= 2 disks per cell. Peak RSS measured from 200 to 2e5
  // simulated disks (default scene): +124 B per disk, 2 snapshots (32 B) included; 128 B taken
  // [choice], the snapshots counted apart.
  m.add("dsmc.sim_per_real", fmt::format("{:.3g} simulated disks", sims), 128.0 * sims);
  // Each column lists the columns within one diameter (dsmc/cell_grid.cpp), ints, twice for growth.
  if (settings(s).cells_x > 1) {
    const double columns = settings(s).cells_x;
    const double span = std::ceil(s.grains.diameter / (s.box.width / columns));
    const double listed = std::min(columns, 2 * span + 1);
    m.add("dsmc.cells_x", fmt::format("{:.3g} cell columns listing {:.3g} neighbours each", columns, listed),
          columns * listed * sizeof(int) * 2);
  }
  // At most one time-series sample per step, at most 100 x steps_per_period steps per cycle.
  const double cycles = s.run.transient + longest_measurement(s);
  double samples = 0;
  if (s.measure.time_series)
    samples = std::min(cycles * s.period() / s.measure.time_series->interval, cycles * 100.0 * settings(s).steps_per_period);
  add_measurement_terms(s, sims, samples, dsmc_bed_grid, m);
  return m;
}

void refuse_if_too_large(const Scene& s, double machine_bytes) {
  refuse_above_memory(s, "the DSMC level", estimate_memory(s), machine_bytes);
}

}  // namespace vgas::dsmc
