#pragma once
// How a run starts (Scene::initial): disks on a jittered triangular lattice without overlap, in the
// bed (rows from the piston up) or spread over the whole box, Maxwellian velocities of scale
// `speed` with zero total x-momentum, and (rough disks) Maxwellian spins. Reproducible from the seed.
#include <random>
#include <vector>

#include "core/scene/scene.hpp"

namespace vgas::particles {

struct InitialDisks {
  std::vector<double> x, z, vx, vz, spin;
};

// Places scene.disk_count() disks between the piston surface at t = 0 and the lid.
// Throws InputError when they cannot be placed without overlap.
InitialDisks initial_disks(const Scene& scene, std::mt19937_64& rng);

// The velocity scale of the start: scene.initial.speed, or V/2, or 0.1 m/s for a piston at rest.
double initial_speed(const Scene& scene);

}  // namespace vgas::particles
