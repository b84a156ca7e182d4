#pragma once
// A disk bouncing off a wall of core/run/walls.hpp (docs/physics.md §2.4): the wall's collision map
// (core's collide_wall: v_n' = u - r(|v_n - u|)(v_n - u); for rough disks the wall version of the
// rough map) with the impulse and energy gain the wall records. The wall normal n points from the
// wall into the gas: +z for the piston, -z for the lid.
#include <optional>

#include "core/model/collision_maps.hpp"
#include "core/model/restitution.hpp"
#include "core/run/walls.hpp"
#include "core/scene/scene.hpp"

namespace vgas::dsmc {

struct WallBounceResult {
  double impulse_z;  // impulse given to the disk along z (N s, per simulated disk)
  double gain;       // the disk's change of kinetic (and rotational) energy (J)
};

// u = the wall's velocity (along z).
template <class Wall>
inline WallBounceResult bounce_off_wall(const Wall& wall, const BuiltinLaws::variant& law,
                                        const std::optional<RotationSpec>& rotation, double diameter, double mass,
                                        double u, double& vx, double& vz, double* spin) {
  const double gn = (vz - u) * Wall::normal;  // < 0 when approaching
  const double r = restitution(law, -gn);
  const bool rough = rotation && spin;
  // I / m for the rotational energy; the map itself takes the radius (core/model/collision_maps.hpp).
  const double radius = 0.5 * diameter, inertia = rough ? rotation->inertia * radius * radius : 0.0;
  const double e_before = 0.5 * mass * (vx * vx + vz * vz) + (rough ? 0.5 * mass * inertia * (*spin) * (*spin) : 0.0);
  Motion a{vx, vz, rough ? *spin : 0.0};
  if (rough)
    walls::collide<true>(wall, a, u, r, RoughParams{rotation->tangential, rotation->inertia, radius}, true);
  else
    walls::collide<false>(wall, a, u, r, RoughParams{}, false);
  const double J = mass * (a.vz - vz);
  vx = a.vx, vz = a.vz;
  if (rough) *spin = a.spin;
  const double e_after = 0.5 * mass * (vx * vx + vz * vz) + (rough ? 0.5 * mass * inertia * (*spin) * (*spin) : 0.0);
  return {J, e_after - e_before};
}

}  // namespace vgas::dsmc
