#pragma once
// The binary collision maps of docs/physics.md §2 (core/model/collision_maps.hpp) at the DSMC collision step's
// call site, which draws the partner j at x_i + d s (s a unit vector) with G = (v_i - v_j).s > 0 the
// approaching normal speed: in core's convention n = (x_i - x_j)/d = -s and g_n = -G.
// Each map returns the kinetic energy lost (J, per simulated pair).
#include "core/model/collision_maps.hpp"
#include "core/scene/scene.hpp"

namespace vgas::dsmc {

// Smooth disks: dv_i = -dv_j = -((1 + r(G))/2) G s.
template <class Law>
inline double collide_smooth(const Law& law, double mass, double sx, double sz, double G, double& vxi, double& vzi,
                             double& vxj, double& vzj) {
  const double r = law(G);
  Motion a{vxi, vzi, 0.0}, b{vxj, vzj, 0.0};
  collide_disks<false>(a, b, -sx, -sz, -G, r, RoughParams{}, false);
  vxi = a.vx, vzi = a.vz, vxj = b.vx, vzj = b.vz;
  return 0.25 * mass * (1.0 - r * r) * G * G;
}

// Rough disks (docs/physics.md §2.5), spins w_i, w_j; `rough` holds r_t, q and the radius.
template <class Law>
inline double collide_rough(const Law& law, const RoughParams& rough, double mass, double sx, double sz, double G,
                            double& vxi, double& vzi, double& wi, double& vxj, double& vzj, double& wj) {
  const double r = law(G);
  Motion a{vxi, vzi, wi}, b{vxj, vzj, wj};
  const double gt = tangential_contact_speed(a, b, sz, -sx, rough.radius);  // t = (-n_z, n_x), n = -s
  collide_disks<true>(a, b, -sx, -sz, -G, r, rough, true);
  vxi = a.vx, vzi = a.vz, wi = a.spin, vxj = b.vx, vzj = b.vz, wj = b.spin;
  const double kt = rough.q / (1.0 + rough.q);
  return 0.25 * mass * ((1.0 - r * r) * G * G + kt * (1.0 - rough.rt * rough.rt) * gt * gt);
}

}  // namespace vgas::dsmc
