#pragma once
// Entry points of the engine: the engines of one flight policy, spin choice and neighbour structure
// (compiled in engine_<flight>_<spin>[_lists].cpp, eight files so that the build can use several
// cores), and the dispatcher that picks the one a scene asks for.
#include "core/model/restitution.hpp"
#include "core/run/solver.hpp"

namespace vgas::particles {

// Runs the engine for the scene's TC choice and disk restitution law (each law of BuiltinLaws; the
// wall law, any of them, is chosen at run time inside): defined in particles/engine_laws.hpp,
// instantiated by the macro below.
template <class Flight, bool Rough, bool Lists>
Result run_engines(const Scene& scene, const RunControl& control, Progress& progress);

// Chooses the instantiation from the scene (gravity, rotation, neighbour structure, TC, the disk law).
Result run_selected_engine(const Scene& scene, const RunControl& control, Progress& progress);

}  // namespace vgas::particles

// Instantiates the (TC x disk law) engines of one flight policy, spin choice and neighbour
// structure; the laws come from the one list in core/model/restitution_laws.hpp.
#define VGAS_PARTICLES_INSTANTIATE(FLIGHT, ROUGH, LISTS)                                             \
  template vgas::Result vgas::particles::run_engines<vgas::particles::FLIGHT, ROUGH, LISTS>(          \
      const vgas::Scene&, const vgas::RunControl&, vgas::Progress&);
