#pragma once
// The memory a hydro run needs, estimated from the scene before anything is allocated (issue 14;
// the particle level's is particles/memory_estimate.hpp). Terms: the grid (3 unknowns per cell,
// with the SUNDIALS vectors and banded Jacobians of the steady and cycle-resolved solvers) and the
// profiles (per phase bin, as accumulated and as returned).
#include "core/run/memory_estimate.hpp"
#include "core/scene/scene.hpp"

namespace vgas::hydro {

MemoryEstimate estimate_memory(const Scene& scene);

// Throws InputError naming the largest term's key, with the estimate and `machine_bytes`
// (0: unknown), when the estimate exceeds the machine's memory.
void refuse_if_too_large(const Scene& scene, double machine_bytes = physical_memory_bytes());

}  // namespace vgas::hydro
