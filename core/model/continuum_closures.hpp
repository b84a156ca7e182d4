#pragma once
// A continuum level's constitutive relations evaluated at given local fields: what the closure
// test (compare/closure_test.hpp, docs/closure.md) compares with the fields it measures at a
// counting level. Declared by the continuum level in its descriptor (core/run/level_descriptor.hpp),
// so that compare/ never includes the level.
#include <functional>
#include <string>

namespace vgas {

// The fields at one height and phase: number density (1/m^2), temperature (J, the isotropic
// T = (T_x + T_z)/2 a Navier–Stokes model carries) and their gradients along z.
struct LocalState {
  double n = 0, T = 0;
  double dn_dz = 0, dT_dz = 0, du_dz = 0;
};

// SI units; per unit area for the volume rates.
struct ClosureValues {
  double pressure = 0;            // p(n, T) (N/m)
  double kinetic_pressure = 0;    // n T: the part carried by the disks' motion
  double stress_zz = 0;           // the normal stress along z: p - (eta + gamma) du/dz
  double stress_xx = 0;           // across: p + (eta - gamma) du/dz
  double heat_flux = 0;           // -kappa dT/dz - mu dn/dz (W/m, upwards)
  double cooling = 0;             // zeta n T (W/m^2)
  double pair_rate = 0;           // the Enskog collisions per area and time, n^2 chi d sqrt(pi T / m)
  double loss_per_pair = 0;       // cooling / pair_rate: the mean loss of a colliding pair (J)
  double g1 = 0, g2 = 0, g3 = 0;  // the moments of the colliding pairs' normal speed (Rayleigh, s^2 = 2T/m)
};

// A wall in contact with gas of density n and temperature T (in the wall's frame).
struct WallValues {
  double loss = 0;  // the inelastic loss D(n, T) (W/m)
  double rate = 0;  // contacts per length and time
};

struct ContinuumClosures {
  std::string model;  // the model whose relations these are (e.g. "cycle")
  std::function<ClosureValues(const LocalState&)> bulk;
  std::function<WallValues(double n, double T)> piston, lid;
  // A candidate wall condition: the flux of the gas drifting toward the wall at u (m/s) in its frame.
  std::function<WallValues(double n, double T, double u)> piston_drifting, lid_drifting;
  // The mean loss of a colliding pair if the pairs' normal speeds were Rayleigh at temperature T:
  // read at the T that the measured <g_n^2> implies, it separates the speed distribution's shape
  // from its scale.
  std::function<double(double T)> loss_per_pair_at;
};

}  // namespace vgas
