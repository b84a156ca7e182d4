#pragma once
// The dsmc level's entry point (docs/architecture.md, "The one idea").
#include "core/run/solver.hpp"

namespace vgas::dsmc {

Result solve(const Scene& scene, const RunControl& control, Progress& progress);
// InputError naming restitution.law or wall_restitution.law when the scene names a law this level
// is not compiled for (`vgas check` and solve call it before anything runs).
void refuse_unusable_laws(const Scene& scene);

}  // namespace vgas::dsmc
