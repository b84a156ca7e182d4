#pragma once
// Whether a scene can have a steady state at all: a moving piston feeds energy in every cycle, so
// something must dissipate it (inelastic disks, an inelastic wall, or rough disks with |r_t| < 1).
// Without dissipation the bed heats without bound (Fermi acceleration): averages grow with the
// run's length. The particle and DSMC levels still run such a scene (its trajectories are exact and
// useful, e.g. against an oracle) but flag the Result incomplete; the continuum level, which solves
// for the steady or periodic state itself, refuses it.
#include <optional>
#include <string>

#include "core/run/result.hpp"
#include "core/scene/scene.hpp"

namespace vgas {

// True when some collision loses energy.
bool scene_dissipates(const Scene& scene);

// Why the scene has no steady state (the piston moves and nothing dissipates), or nothing.
std::optional<std::string> no_steady_state(const Scene& scene);

// Flags a Result of such a scene incomplete, saying why (the averages are of a transient).
void flag_if_no_steady_state(const Scene& scene, Result& result);

}  // namespace vgas
