#pragma once
// The particles level's entry point (DESIGN.md, "The one idea").
#include "core/solver.hpp"

namespace vgas::particles {

Result solve(const Scene& scene, const RunControl& control, Progress& progress);

}  // namespace vgas::particles
