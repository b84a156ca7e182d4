#pragma once
// The binary collision maps of PHYSICS.md §2 as used by the DSMC collision step, written for the
// DSMC convention: the partner j sits at x_i + d s (s a unit vector), and G = (v_i - v_j).s > 0 is
// the approaching normal speed. (In §2's notation n = (x_i - x_j)/d = -s and g_n = -G.)
// Each map returns the kinetic energy lost (J, per simulated pair).
#include "core/scene.hpp"

namespace vgas::dsmc {

// Smooth disks: dv_i = -dv_j = -((1 + r(G))/2) G s.
template <class Law>
inline double collide_smooth(const Law& law, double mass, double sx, double sz, double G, double& vxi, double& vzi,
                             double& vxj, double& vzj) {
  const double r = law(G);
  const double f = 0.5 * (1.0 + r) * G;
  vxi -= f * sx, vzi -= f * sz;
  vxj += f * sx, vzj += f * sz;
  return 0.25 * mass * (1.0 - r * r) * G * G;
}

// Rough disks (PHYSICS.md §2, "Rough disks"), spins w_i, w_j; tangent t = (-n_z, n_x) with n = -s.
struct RoughContact {
  double tangential;  // r_t
  double inertia;     // q, I = q m (d/2)^2
  double diameter;
};
template <class Law>
inline double collide_rough(const Law& law, const RoughContact& c, double mass, double sx, double sz, double G,
                            double& vxi, double& vzi, double& wi, double& vxj, double& vzj, double& wj) {
  const double nx = -sx, nz = -sz;
  const double tx = -nz, tz = nx;
  const double half_d = 0.5 * c.diameter;
  const double gx = vxi - vxj, gz = vzi - vzj;
  const double gn = -G;
  const double gt = (gx - half_d * (wi + wj) * tx) * tx + (gz - half_d * (wi + wj) * tz) * tz;
  const double r = law(G);
  const double kt = c.inertia / (1.0 + c.inertia);
  // J / m, the impulse on disk i per unit mass.
  const double jn = -0.5 * (1.0 + r) * gn;
  const double jt = -0.5 * (1.0 + c.tangential) * kt * gt;
  const double jx = jn * nx + jt * tx, jz = jn * nz + jt * tz;
  vxi += jx, vzi += jz;
  vxj -= jx, vzj -= jz;
  // dw = -(d/2) (J.t) / I = -(d/2) m jt / (q m d^2/4) = -2 jt / (q d)
  const double dw = -2.0 * jt / (c.inertia * c.diameter);
  wi += dw, wj += dw;
  return 0.25 * mass * ((1.0 - r * r) * gn * gn + kt * (1.0 - c.tangential * c.tangential) * gt * gt);
}

}  // namespace vgas::dsmc
