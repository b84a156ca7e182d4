#pragma once
// The memory a DSMC run needs, estimated from the scene before anything is allocated (issue 14;
// the particle level's is particles/memory_estimate.hpp). Terms: the simulated disks (two sets of
// arrays for the cell sort, the sort's cell index, the cells' counts and densities), the cell
// columns' neighbour lists (dsmc.cells_x columns, each listing the columns within one diameter),
// and what [measure] keeps (core/run/memory_estimate.hpp).
#include "core/run/memory_estimate.hpp"
#include "core/scene/scene.hpp"

namespace vgas::dsmc {

MemoryEstimate estimate_memory(const Scene& scene);

// Throws InputError naming the largest term's key, with the estimate and `machine_bytes`
// (0: unknown), when the estimate exceeds the machine's memory.
void refuse_if_too_large(const Scene& scene, double machine_bytes = physical_memory_bytes());

}  // namespace vgas::dsmc
