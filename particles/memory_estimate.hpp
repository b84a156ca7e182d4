#pragma once
// The memory a particle run needs, estimated from the scene before anything is allocated
// (issue 14: a huge box width ended in std::bad_alloc, or a cell count that overflowed an int).
// Two terms: the cell grid (one int per cell: the head of its list) and the per-disk state
// (disk, event plan, event tree node, cell links, spin and collision times: 182 B per disk
// measured at N = 200, grid included, diagnostics.bytes_per_disk; 256 B taken for margin; with
// neighbour lists 222-275 B measured, 384 B taken).
#include <string>

#include "core/scene.hpp"

namespace vgas::particles {

struct MemoryEstimate {
  double cells = 0;      // of the grid (as a double: it may exceed any integer type)
  double disks = 0;
  double bytes = 0;      // total
  double grid_bytes = 0;
};

MemoryEstimate estimate_memory(const Scene& scene);

// The machine's physical memory in bytes (0 if unknown).
double physical_memory_bytes();

// Throws InputError naming the key that makes the run too large (box.width or the height for the
// grid, grains.layers for the disks) with the estimate and the machine's memory.
void refuse_if_too_large(const Scene& scene);

}  // namespace vgas::particles
