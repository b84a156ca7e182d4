#pragma once
// The cycle-resolved model's constitutive relations at given local fields (core/model/continuum_closures.hpp),
// for the closure test: the same GranularGas and walls the model integrates (hydro/cycle_model.cpp),
// without its artificial viscosity (a numerical device, not a closure).
#include "core/model/continuum_closures.hpp"
#include "core/scene/scene.hpp"

namespace vgas::hydro {

ContinuumClosures continuum_closures(const Scene& scene);

}  // namespace vgas::hydro
