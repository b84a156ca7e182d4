#pragma once
// The flux onto a wall at rest of a Maxwellian gas drifting toward it (docs/closure.md, "The terms"):
// with f(w) = n sqrt(m / (2 pi T)) exp(-m (w - u)^2 / (2 T)) the distribution of the velocity w
// toward the wall, the contacts per length and time int_0^inf w f dw and the inelastic loss
// (m/2) int_0^inf w^3 f (1 - r(w)^2) dw. At u = 0 these are LidWall's collision rate and loss D(n, T);
// a bed thrown against a wall arrives with u of the order of the piston speed, far above the
// thermal speed, and loses far more than D.
#include "core/model/restitution.hpp"

namespace vgas::hydro {

struct DriftingWallFlux {
  double rate = 0;  // contacts per length and time (1/(m s))
  double loss = 0;  // W/m
};

// n in 1/m^2, T in J, u in m/s (positive: toward the wall).
DriftingWallFlux drifting_wall_flux(const RestitutionLaw& wall_law, double mass, double n, double T, double u);

}  // namespace vgas::hydro
