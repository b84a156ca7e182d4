#pragma once
// A disk bouncing off the piston or the lid (PHYSICS.md §2, "Wall"): v_n' = u - r(|v_n - u|)(v_n - u)
// for smooth disks; for rough disks the wall version of the rough map (m/2 -> m, w1 + w2 -> w).
// The wall normal n points from the wall into the gas: +z for the piston, -z for the lid.
#include <optional>

#include "core/restitution.hpp"
#include "core/scene.hpp"

namespace vgas::dsmc {

struct WallBounceResult {
  double impulse_z;   // impulse given to the disk along z (N s, per simulated disk)
  double work;        // work done by the wall on the disk (J)
  double loss;        // energy dissipated (J): work - change of the disk's kinetic energy
};

// normal_z = +1 (piston) or -1 (lid); u = the wall's velocity (along z).
inline WallBounceResult bounce_off_wall(const RestitutionLaw& law, const std::optional<RotationSpec>& rotation,
                                        double diameter, double mass, double normal_z, double u, double& vx,
                                        double& vz, double* spin) {
  const double gn = (vz - u) * normal_z;  // < 0 when approaching
  const double r = restitution(law, -gn);
  const double e_before = 0.5 * mass * (vx * vx + vz * vz);
  if (!rotation || !spin) {
    const double vz_new = u - r * (vz - u);
    const double J = mass * (vz_new - vz);
    vz = vz_new;
    const double e_after = 0.5 * mass * (vx * vx + vz * vz);
    return {J, J * u, J * u - (e_after - e_before)};
  }
  // Rough: t = (-n_z, n_x) = (-normal_z, 0); contact velocity g - (d/2) w t.
  const double q = rotation->inertia, rt = rotation->tangential;
  const double inertia = q * mass * 0.25 * diameter * diameter;
  const double tx = -normal_z;
  const double half_d = 0.5 * diameter;
  const double rot_before = 0.5 * inertia * (*spin) * (*spin);
  const double gt = (vx - half_d * (*spin) * tx) * tx;
  const double jn = -(1.0 + r) * gn;                       // J_n / m
  const double jt = -(1.0 + rt) * (q / (1.0 + q)) * gt;    // J_t / m
  vx += jt * tx;
  vz += jn * normal_z;
  *spin += -half_d * mass * jt / inertia;
  const double Jz = mass * jn * normal_z;
  const double e_after = 0.5 * mass * (vx * vx + vz * vz) + 0.5 * inertia * (*spin) * (*spin);
  return {Jz, Jz * u, Jz * u - (e_after - e_before - rot_before)};
}

}  // namespace vgas::dsmc
