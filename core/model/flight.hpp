#pragma once
// Ballistic flight under gravity and its exact contacts with the piston and the lid (docs/physics.md §1).
// A disk's centre follows z(tau) = z + v tau - g tau^2 / 2; it touches a wall when its centre is at
// d/2 from the wall's surface. Contacts are returned as absolute times; "none" is +infinity.
//
// Contact convention, shared by every level: a disk touching a wall (gap <= contact_tolerance) and
// approaching it collides now; touching and receding gets no event at the present time.
#include <limits>

#include "core/model/piston.hpp"

namespace vgas {

inline constexpr double no_contact = std::numeric_limits<double>::infinity();

struct Flight {
  double t;  // time of the state
  double z;  // centre height at t
  double v;  // vertical velocity at t
  double g;  // gravity (>= 0, pointing down)
  double position(double at) const {
    const double tau = at - t;
    return z + v * tau - 0.5 * g * tau * tau;
  }
  double velocity(double at) const { return v - g * (at - t); }
};

// Smallest tau in [0, tau_max] at which the gap s(tau) = c0 + c1 tau + c2 tau^2 closes, i.e.
// s(tau) = 0 with s'(tau) < 0. A touching gap (|c0| <= tol) that is closing counts as tau = 0;
// a touching gap that is opening does not; if it peaks below zero (never opens) the contact is at the
// peak, where it starts closing. An overlapping closing gap (c0 < -tol) also gives 0.
// Roots are computed without cancellation. Returns +inf if none.
double first_closing_root(double c0, double c1, double c2, double tau_max, double tol);

// The gap tolerance for "touching": a tiny multiple of the length scale.
inline double contact_tolerance(double diameter) { return 1e-10 * diameter; }

// Earliest contact of the disk of radius `radius` with the lid (surface at z_lid), in [f.t, t_max].
double next_lid_contact(const Flight& f, double radius, double z_lid, double t_max);

// Earliest contact with the piston surface in [f.t, t_max]. Exact for the parabolic waveform
// (one quadratic per constant-acceleration segment); for the sine waveform, a bracketed root search
// (GSL Brent) on sub-intervals where the gap is monotone, exact to round-off.
double next_piston_contact(const Flight& f, double radius, const ParabolicPiston& p, double t_max);
double next_piston_contact(const Flight& f, double radius, const SinePiston& p, double t_max);
double next_piston_contact(const Flight& f, double radius, const PistonMotion& p, double t_max);

}  // namespace vgas
