#pragma once
// Boundary conditions from kinetic theory (PHYSICS.md §4, "Wall fluxes"). The gas at a wall is a
// Maxwellian of density n_w and temperature T_w [choice: the contact value chi n_w is not used];
// the wall's restitution law is the scene's wall_law(). Each wall owns the boundary row of the
// energy equation (hydro_model.hpp asks it for the power it delivers into the gas).
#include <optional>
#include <variant>

#include "core/scene.hpp"
#include "hydro/effective_restitution.hpp"
#include "hydro/log_table.hpp"

namespace vgas::hydro {

// Per unit density (n_w = 1): the piston's cycle-averaged work on the gas and its inelastic loss,
//   work = (m/2) int_0^inf 2 w^2 (1 + r(w)) A1(w) dw,  loss = (m/2) int_0^inf w^3 (1 - r(w)^2) A0(w) dw,
// with A_k(w) = < u^k f(u - w) > over the piston velocity u (triangle wave: uniform on [-V, V];
// sine wave: arcsine on [-V, V]). <Pi> = work - loss is PHYSICS.md's (1/2V) int Pi(u) du.
struct PistonPowerPerDensity {
  double work = 0, loss = 0;
  double net() const { return work - loss; }
};
// V = the waveform's maximum speed; the waveform's velocity over a cycle sets the kernels.
PistonPowerPerDensity piston_power_per_density(const RestitutionLaw& wall_law, const PistonMotion& piston,
                                               double mass, double T);  // adaptive (the reference)
// The same by fixed Gauss–Legendre panels between the breaks (for the table); gl_table is a
// gsl_integration_glfixed_table*.
PistonPowerPerDensity piston_power_gauss_legendre(const RestitutionLaw& wall_law, const PistonMotion& piston,
                                                  double mass, double T, const void* gl_table);

// The vibrating bottom wall, time averaged: power into the gas <Pi>(n_w, T_w), tabulated in ln T.
class PistonWall {
 public:
  PistonWall(const RestitutionLaw& wall_law, const PistonMotion& piston, double mass);
  double power_into_gas(double n, double T) const { return n * per_density(T).net(); }
  PistonPowerPerDensity per_density(double T) const;
  double max_speed() const { return V_; }

 private:
  double mass_, V_;
  LogTable work_, loss_;  // normalised by m (sigma + V)^3, sigma = sqrt(T/m)
};

// The lid at rest: loss D = (m/2) int_0^inf w^3 f(w)(1 - r(w)^2) dw = n T sqrt(T/(2 pi m)) eps_wall(T),
// and the mean impulse per collision Delta I = m sigma sqrt(pi/2) (1 + e_p,wall(T)).
class LidWall {
 public:
  LidWall(const RestitutionLaw& wall_law, double mass);
  // A lid obeying the disks' law: shares their tables.
  LidWall(const EffectiveRestitution& disk_law, double mass);
  double power_into_gas(double n, double T) const { return -loss(n, T); }
  double loss(double n, double T) const;
  double impulse_per_collision(double T) const;
  double collision_rate(double n, double T) const;  // per unit length, n sigma / sqrt(2 pi)

 private:
  double mass_;
  EffectiveRestitution law_;
};

// A thermal wall at temperature T_w (used by tests: the Enskog barometric profile of an elastic gas).
struct IsothermalWall {
  double temperature;
};

using BottomWall = std::variant<PistonWall, IsothermalWall>;
using TopWall = std::variant<LidWall, IsothermalWall>;

}  // namespace vgas::hydro
