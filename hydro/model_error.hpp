#pragma once
// The continuum level's model error as measured against the exact particles: the closure study's
// 24 scenes (r = 0.9, 0.7 and r(v); n = 1, 2, 4, 6; 15 and 30 Hz; docs/validation/
// 2026-12-24-closure-study.md, docs/closure-tables.md), quoted for the studied regime nearest a
// scene, so that a continuum result's stated error (the solver's) is never shown without it.
#include <string>

#include "core/scene/scene.hpp"

namespace vgas::hydro {

// One line: the nearest studied regime and the measured P of the particles and of the model the
// scene runs (cycle or anisotropic); empty for the steady model (not in the map).
std::string measured_model_error(const Scene& scene);

}  // namespace vgas::hydro
