#pragma once
// Whether a scene can have a steady state at all: a moving piston feeds energy in every cycle, so
// something must dissipate it (inelastic disks, an inelastic wall, or rough disks with |r_t| < 1).
// Without dissipation the bed heats without bound (Fermi acceleration) and every level would report
// a P that grows with the run's length; each level refuses such a scene before it starts.
#include "core/scene.hpp"

namespace vgas {

// True when some collision loses energy.
bool scene_dissipates(const Scene& scene);

// Throws InputError naming [restitution] when the piston moves and nothing dissipates.
void require_steady_state_possible(const Scene& scene, const char* level);

}  // namespace vgas
