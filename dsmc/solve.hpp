#pragma once
// The dsmc level's entry point (DESIGN.md, "The one idea").
#include "core/solver.hpp"

namespace vgas::dsmc {

Result solve(const Scene& scene, const RunControl& control, Progress& progress);

}  // namespace vgas::dsmc
