#pragma once
// The memory a particle run needs, estimated from the scene before anything is allocated
// (issue 14: a huge box width ended in std::bad_alloc, or a cell count that overflowed an int).
// Terms: the cell grid (one int per cell: the head of its list), the per-disk state (disk, event
// plan, event tree node, cell links, spin and collision times: 182 B per disk measured at N = 200,
// grid included, diagnostics.bytes_per_disk; 256 B taken for margin; with neighbour lists 222-275 B
// measured, 384 B taken), and what [measure] keeps (core/run/memory_estimate.hpp).
#include "core/run/memory_estimate.hpp"
#include "core/scene/scene.hpp"

namespace vgas::particles {

// The cells of the grid the engine builds (as a double: it may exceed any integer type).
double grid_cells(const Scene& scene);

MemoryEstimate estimate_memory(const Scene& scene);

// Throws InputError naming the key that makes the run too large (box.width or the height for a grid
// of more cells than an int numbers; else the largest term's key) with the estimate and the
// machine's memory (`machine_bytes`, 0: unknown).
void refuse_if_too_large(const Scene& scene, double machine_bytes = physical_memory_bytes());

}  // namespace vgas::particles
