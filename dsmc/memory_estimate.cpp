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
  // The reads at exact times (profiles, time series, snapshots, clustering, movie frames) see a
  // copy of the disks streamed there (dsmc/vibrated_box.hpp): x, z, vx, vz and the spin.
  const MeasureSpec& ms = s.measure;
  if (ms.profiles || ms.time_series || ms.snapshots || ms.clustering || ms.movie_frames > 0)
    m.add("dsmc.sim_per_real", fmt::format("a copy of {:.3g} simulated disks for the reads", sims), (s.rotation ? 40.0 : 32.0) * sims);
  // One time-series sample per interval, at its exact time.
  const double run_time = (s.run.transient + longest_measurement(s)) * s.period();
  const double samples = s.measure.time_series ? run_time / s.measure.time_series->interval : 0;
  add_measurement_terms(s, sims, samples, dsmc_bed_grid, m);
  return m;
}

void refuse_if_too_large(const Scene& s, double machine_bytes) {
  refuse_above_memory(s, "the DSMC level", estimate_memory(s), machine_bytes);
}

}  // namespace vgas::dsmc
