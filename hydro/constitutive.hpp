#pragma once
// Constitutive relations of a 2D gas of inelastic disks (docs/physics.md §4): Garzó–Dufty (1999) at
// d = 2 with the Sonine a2 dropped (or kept in the cooling rate when [hydro] sonine = true), the
// Enskog chi of core/model/kinetic.hpp (Henderson, diverging at random close packing), and r(v) through
// e -> e_eff(T) and, in the pressure, (1 + e) -> 1 + e_p(T).
#include "hydro/effective_restitution.hpp"

namespace vgas::hydro {

// Everything the steady equations need at one point (n, T). SI units; T in J.
struct LocalTransport {
  double nu = 0;       // area fraction
  double chi = 1;      // pair correlation at contact
  double e = 1;        // e_eff(T)
  double zeta = 0;     // cooling rate (1/s): Gamma = n T zeta
  double kappa = 0;    // q = -kappa dT/dz - mu dn/dz  (1/s)
  double mu = 0;       // (J m^2 / s)
};

// Dimensionless Garzó–Dufty pieces at d = 2 (tests check them separately).
struct GarzoDuftyStar {
  double zeta_star, nu_kappa_star, kappa_k_star, mu_k_star;
  double kappa_ratio;  // kappa / kappa0
  double mu_ratio;     // mu / (T kappa0 / n)
};
GarzoDuftyStar garzo_dufty_2d(double nu, double chi, double e);
// van Noije & Ernst's 2D Sonine coefficient (docs/physics.md §6).
double sonine_a2_2d(double e);

class GranularGas {
 public:
  GranularGas(double mass, double diameter, const RestitutionLaw& law, bool sonine);

  double mass() const { return mass_; }
  double diameter() const { return diameter_; }
  const EffectiveRestitution& restitution() const { return restitution_; }

  double area_fraction(double n) const;
  // p = n T [1 + (1 + e_p) nu chi]
  double pressure(double n, double T) const;
  // The inverse of the equation of state: the unique n with pressure(n, T) = p; nu < nu_c always.
  double number_density(double p, double T) const;
  LocalTransport transport(double n, double T) const;
  // The shear and bulk viscosities eta and gamma (kg/s) from a transport() at (n, T) (docs/physics.md
  // §4.4): in 2D with u = u_z(z) e_z, P_zz = p - (eta + gamma) du/dz and P_xx = p + (eta - gamma) du/dz.
  struct Viscosities {
    double eta, gamma;
    double eta_kinetic;  // the kinetic part of eta: the velocity anisotropy n (T_z - T_x) = -2 eta_kinetic du/dz
  };
  Viscosities viscosities(const LocalTransport& at, double T) const;
  // Local mean free path l = 1 / (sqrt(8) n d chi).
  double mean_free_path(double n) const;

 private:
  double mass_, diameter_;
  EffectiveRestitution restitution_;
  bool sonine_;
};

}  // namespace vgas::hydro
