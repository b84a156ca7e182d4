#include "hydro/memory_estimate.hpp"

#include <fmt/core.h>

#include "hydro/settings.hpp"

namespace vgas::hydro {

// Bytes per cell, all solvers and their workspaces together: 3 unknowns, each with ~16 band entries
// per Jacobian and a few dozen SUNDIALS work vectors (CVODES, IDA, KINSOL with Anderson). Peak RSS
// measured from 200 to 2e4 cells (default scene): +1.64 kB per cell steady, +1.72 kB cycle-resolved;
// 4 kB taken [choice].
constexpr double bytes_per_cell = 4096;

MemoryEstimate estimate_memory(const Scene& s) {
  MemoryEstimate m;
  const double cells = settings(s).cells;
  m.add("hydro.cells", fmt::format("{:.3g} cells", cells), bytes_per_cell * cells);
  // Profiles (hydro/cycle_profiles.hpp): 4 sums per bin and set; the Result's sets hold z and 5
  // fields with their errors, twice when written (the HDF5 image is built in memory).
  const double bins = s.measure.profiles ? s.measure.profiles->bins : 60;
  const double sets = 1.0 + (s.measure.profiles ? s.measure.profiles->phase_bins : 0);
  m.add("measure.profiles", fmt::format("profiles of {:.3g} bins x {:.3g} phase sets", bins, sets),
        sets * bins * sizeof(double) * (4 + 11 * 2));
  return m;
}

void refuse_if_too_large(const Scene& s, double machine_bytes) {
  refuse_above_memory(s, "the hydro level", estimate_memory(s), machine_bytes);
}

}  // namespace vgas::hydro
