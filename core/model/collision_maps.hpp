#pragma once
// The collision maps of docs/physics.md §2, written once for every level: smooth or rough disks,
// disk-disk and disk-wall (infinite mass), with any normal restitution law. Velocities are
// per-unit-mass changes (all disks have the same mass). `Rough` is a template parameter so that
// smooth runs carry no spin arithmetic.
// One convention: the unit normal n = (x1 - x2)/|x1 - x2| points from disk 2 to disk 1, the normal
// speed g_n = (v1 - v2).n < 0 when approaching, tangent t = (-n_z, n_x), and the rough parameters
// carry the RADIUS a (I = q m a^2). A level with another convention (DSMC draws s = -n and
// G = -g_n) converts at its call site.
namespace vgas {

struct Motion {
  double vx, vz;
  double spin;  // omega (rad/s); ignored for smooth disks
};

// Tangential parameters (docs/physics.md §2, rough disks): r_t, q (I = q m a^2) and the radius a.
struct RoughParams {
  double rt = -1.0, q = 0.5, radius = 0.001;
};

// The contact point's relative tangential speed g.t - a (w1 + w2) (rough disks).
inline double tangential_contact_speed(const Motion& a, const Motion& b, double tx, double tz, double radius) {
  return (a.vx - b.vx) * tx + (a.vz - b.vz) * tz - radius * (a.spin + b.spin);
}

// Disk 1 (a) against disk 2 (b), unit normal n = (x1 - x2)/|x1 - x2|, g_n = (v1 - v2).n < 0.
// `r` is the normal restitution to use; `tangential` false forces r_t = -1 (no tangential impulse,
// used by the TC model for an elastic collision).
template <bool Rough>
inline void collide_disks(Motion& a, Motion& b, double nx, double nz, double gn, double r, const RoughParams& rp,
                          bool tangential) {
  // Normal: Delta v1 = -((1 + r)/2) g_n n.
  const double jn = -0.5 * (1.0 + r) * gn;
  double dvx = jn * nx, dvz = jn * nz;
  if constexpr (Rough) {
    if (tangential) {
      // Tangent t = (-n_z, n_x); contact velocity g_t = g.t - a (w1 + w2).
      const double tx = -nz, tz = nx;
      const double gt = tangential_contact_speed(a, b, tx, tz, rp.radius);
      const double jt = -0.5 * (1.0 + rp.rt) * (rp.q / (1.0 + rp.q)) * gt;
      dvx += jt * tx;
      dvz += jt * tz;
      const double dw = -jt / (rp.q * rp.radius);  // -(a J.t)/I per unit mass
      a.spin += dw;
      b.spin += dw;
    }
  }
  a.vx += dvx;
  a.vz += dvz;
  b.vx -= dvx;
  b.vz -= dvz;
}

// A disk against a horizontal wall moving at vertical speed u; nz = +1 for the piston (normal
// into the gas, upward), -1 for the lid. gn = (v_z - u) n_z < 0 when approaching.
template <bool Rough>
inline void collide_wall(Motion& a, double nz, double u, double r, const RoughParams& rp, bool tangential) {
  const double gn = (a.vz - u) * nz;
  const double jn = -(1.0 + r) * gn;  // v_n' = u - r (v_n - u)
  a.vz += jn * nz;
  if constexpr (Rough) {
    if (tangential) {
      // Tangent t = (-n_z, 0); the wall has no spin and infinite mass (m/2 -> m).
      const double tx = -nz;
      const double gt = a.vx * tx - rp.radius * a.spin;
      const double jt = -(1.0 + rp.rt) * (rp.q / (1.0 + rp.q)) * gt;
      a.vx += jt * tx;
      a.spin += -jt / (rp.q * rp.radius);
    }
  }
}

}  // namespace vgas
