#pragma once
// Entry points of the engine: one explicit instantiation per combination of effects (compiled in
// engine_<flight>_<spin>[_lists].cpp, eight files so that the build can use several cores), and the
// dispatcher that picks the one a scene asks for.
#include "core/restitution.hpp"
#include "core/solver.hpp"

namespace vgas::particles {

template <class Effects>
Result run_engine(const Scene& scene, const RunControl& control, Progress& progress);

// Chooses the instantiation from the scene (gravity, rotation, TC, the two restitution laws).
Result run_selected_engine(const Scene& scene, const RunControl& control, Progress& progress);

}  // namespace vgas::particles

// Instantiates the eight (TC x disk law x wall law) engines of one flight policy, spin choice and
// neighbour structure.
#define VGAS_PARTICLES_INSTANTIATE(FLIGHT, ROUGH, LISTS)                                                     \
  namespace vgas::particles {                                                                         \
  template <class E>                                                                                  \
  Result run_engine(const Scene& s, const RunControl& c, Progress& p) {                               \
    return Engine<E>(s, c, p).run();                                                                  \
  }                                                                                                   \
  template Result run_engine<Effects<FLIGHT, ROUGH, false, ConstantRestitution, ConstantRestitution, LISTS>>( \
      const Scene&, const RunControl&, Progress&);                                                    \
  template Result run_engine<Effects<FLIGHT, ROUGH, false, ConstantRestitution,                        \
                                     VelocityDependentRestitution, LISTS>>(const Scene&, const RunControl&,  \
                                                                    Progress&);                       \
  template Result run_engine<Effects<FLIGHT, ROUGH, false, VelocityDependentRestitution,               \
                                     ConstantRestitution, LISTS>>(const Scene&, const RunControl&, Progress&); \
  template Result run_engine<Effects<FLIGHT, ROUGH, false, VelocityDependentRestitution,               \
                                     VelocityDependentRestitution, LISTS>>(const Scene&, const RunControl&,  \
                                                                    Progress&);                       \
  template Result run_engine<Effects<FLIGHT, ROUGH, true, ConstantRestitution, ConstantRestitution, LISTS>>(  \
      const Scene&, const RunControl&, Progress&);                                                    \
  template Result run_engine<Effects<FLIGHT, ROUGH, true, ConstantRestitution,                         \
                                     VelocityDependentRestitution, LISTS>>(const Scene&, const RunControl&,  \
                                                                    Progress&);                       \
  template Result run_engine<Effects<FLIGHT, ROUGH, true, VelocityDependentRestitution,                \
                                     ConstantRestitution, LISTS>>(const Scene&, const RunControl&, Progress&); \
  template Result run_engine<Effects<FLIGHT, ROUGH, true, VelocityDependentRestitution,                \
                                     VelocityDependentRestitution, LISTS>>(const Scene&, const RunControl&,  \
                                                                    Progress&);                       \
  }
