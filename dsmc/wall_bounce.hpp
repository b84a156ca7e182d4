#pragma once
// A disk bouncing off the piston or the lid (docs/physics.md §2.4): core's collide_wall
// (v_n' = u - r(|v_n - u|)(v_n - u); for rough disks the wall version of the rough map) with the
// impulse, work and loss DSMC's tallies need. The wall normal n points from the wall into the gas:
// +z for the piston, -z for the lid.
#include <optional>

#include "core/collision_maps.hpp"
#include "core/restitution.hpp"
#include "core/scene.hpp"

namespace vgas::dsmc {

struct WallBounceResult {
  double impulse_z;   // impulse given to the disk along z (N s, per simulated disk)
  double work;        // work done by the wall on the disk (J)
  double loss;        // energy dissipated (J): work - change of the disk's kinetic energy
};

// normal_z = +1 (piston) or -1 (lid); u = the wall's velocity (along z).
inline WallBounceResult bounce_off_wall(const BuiltinLaws::variant& law, const std::optional<RotationSpec>& rotation,
                                        double diameter, double mass, double normal_z, double u, double& vx,
                                        double& vz, double* spin) {
  const double gn = (vz - u) * normal_z;  // < 0 when approaching
  const double r = restitution(law, -gn);
  const bool rough = rotation && spin;
  // I / m for the rotational energy; the map itself takes the radius (core/collision_maps.hpp).
  const double radius = 0.5 * diameter, inertia = rough ? rotation->inertia * radius * radius : 0.0;
  const double e_before = 0.5 * mass * (vx * vx + vz * vz) + (rough ? 0.5 * mass * inertia * (*spin) * (*spin) : 0.0);
  Motion a{vx, vz, rough ? *spin : 0.0};
  if (rough)
    collide_wall<true>(a, normal_z, u, r, RoughParams{rotation->tangential, rotation->inertia, radius}, true);
  else
    collide_wall<false>(a, normal_z, u, r, RoughParams{}, false);
  const double J = mass * (a.vz - vz);
  vx = a.vx, vz = a.vz;
  if (rough) *spin = a.spin;
  const double e_after = 0.5 * mass * (vx * vx + vz * vz) + (rough ? 0.5 * mass * inertia * (*spin) * (*spin) : 0.0);
  return {J, J * u, J * u - (e_after - e_before)};
}

}  // namespace vgas::dsmc
