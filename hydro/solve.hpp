#pragma once
// The hydro level's entry point (docs/architecture.md, "The one idea").
#include "core/run/solver.hpp"

namespace vgas::hydro {

Result solve(const Scene& scene, const RunControl& control, Progress& progress);

}  // namespace vgas::hydro
