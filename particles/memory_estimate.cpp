#include "particles/memory_estimate.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/scene_io.hpp"
#include "particles/cell_grid.hpp"
#include "particles/neighbour_choice.hpp"
#include "particles/neighbour_lists.hpp"

namespace vgas::particles {

MemoryEstimate estimate_memory(const Scene& s) {
  // The same grid as Engine builds (particles/engine.hpp: CellGrid over [-A/2, z_lid]).
  const bool lists = use_neighbour_lists(s);
  const double d = s.grains.diameter;
  const double size = lists ? list_cell_size(d, shell_for(d, s.box.width)) : cell_size_for(d, s.area_fraction());
  const double columns = std::max(3.0, std::floor(s.box.width / size));
  const double rows = std::max(1.0, std::floor((s.lid_height() + 0.5 * s.piston.stroke) / size));
  MemoryEstimate m;
  m.cells = columns * rows;
  m.disks = s.disk_count();
  m.grid_bytes = m.cells * sizeof(int);
  // Lists add anchors, marks and one block of slots per disk (222-275 B per disk measured in total).
  m.bytes = m.grid_bytes + (lists ? 384.0 : 256.0) * m.disks;
  return m;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

void refuse_if_too_large(const Scene& s) {
  const MemoryEstimate m = estimate_memory(s);
  const bool grid = m.grid_bytes > 0.5 * m.bytes;
  const std::string key = !grid ? "grains.layers" : s.box.width / s.lid_height() >= 1 ? "box.width"
                                                  : s.box.height ? "box.height" : "box.gap";
  const double gib = 1024.0 * 1024.0 * 1024.0;
  // Cells are numbered with an int.
  if (m.cells > static_cast<double>(std::numeric_limits<int>::max()))
    throw_scene_error(s, key,
                     fmt::format("the particle level's cell grid would have {:.3g} cells (about {:.3g} GiB); allowed: at "
                                 "most 2^31 - 1 cells", m.cells, m.bytes / gib));
  const double machine = physical_memory_bytes();
  if (machine > 0 && m.bytes > machine)
    throw_scene_error(s, key,
                     fmt::format("the particle level would need about {:.3g} GiB ({:.3g} grid cells, {:.3g} disks); this "
                                 "machine has {:.3g} GiB", m.bytes / gib, m.cells, m.disks, machine / gib));
}

}  // namespace vgas::particles
