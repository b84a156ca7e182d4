#include "particles/memory_estimate.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/scene/scene_error.hpp"
#include "particles/cell_grid.hpp"
#include "particles/neighbour_choice.hpp"
#include "particles/neighbour_lists.hpp"

namespace vgas::particles {

double grid_cells(const Scene& s) {
  // The same grid as Engine builds (particles/engine.hpp: CellGrid over [-A/2, z_lid]).
  const double d = s.grains.diameter;
  const double size = use_neighbour_lists(s) ? list_cell_size(d, shell_for(d, s.box.width)) : cell_size_for(d, s.area_fraction());
  const double columns = std::max(3.0, std::floor(s.box.width / size));
  const double rows = std::max(1.0, std::floor((s.lid_height() + 0.5 * s.piston.stroke) / size));
  return columns * rows;
}

// The key that sets the grid's size: the box's longer side.
static std::string grid_key(const Scene& s) {
  return s.box.width / s.lid_height() >= 1 ? "box.width" : s.box.height ? "box.height" : "box.gap";
}

MemoryEstimate estimate_memory(const Scene& s) {
  MemoryEstimate m;
  const double cells = grid_cells(s), disks = s.disk_count();
  m.add(grid_key(s), fmt::format("{:.3g} grid cells", cells), cells * sizeof(int));
  // Lists add anchors, marks and one block of slots per disk (222-275 B per disk measured in total).
  m.add("grains.layers", fmt::format("{:.3g} disks", disks), (use_neighbour_lists(s) ? 384.0 : 256.0) * disks);
  const double run_time = (s.run.transient + longest_measurement(s)) * s.period();
  add_measurement_terms(s, disks, s.measure.time_series ? run_time / s.measure.time_series->interval : 0, particle_bed_grid, m);
  return m;
}

void refuse_if_too_large(const Scene& s, double machine_bytes) {
  const MemoryEstimate m = estimate_memory(s);
  // Cells are numbered with an int.
  const double cells = grid_cells(s);
  if (cells > static_cast<double>(std::numeric_limits<int>::max()))
    throw_scene_error(s, grid_key(s),
                      fmt::format("the particle level's cell grid would have {:.3g} cells (about {}); allowed: at most 2^31 - 1 "
                                  "cells", cells, format_bytes(m.bytes())));
  refuse_above_memory(s, "the particle level", m, machine_bytes);
}

}  // namespace vgas::particles
