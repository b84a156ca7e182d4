// Garzó–Dufty at d = 2 and the Enskog equation of state (docs/physics.md §4).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/model/kinetic.hpp"
#include "hydro/constitutive.hpp"

using namespace vgas;
using namespace vgas::hydro;

TEST_CASE("Elastic limit of the thermal conductivity: kappa/kappa0 = 1/chi + 3 nu + (9/4 + 4/pi) nu^2 chi",
          "[hydro][constitutive]") {
  for (double nu : {0.0, 0.05, 0.3, 0.6, 0.75}) {
    const double chi = pair_correlation(nu);
    const auto g = garzo_dufty_2d(nu, chi, 1.0);
    CHECK(g.kappa_ratio == Approx(1.0 / chi + 3.0 * nu + (2.25 + 4.0 / std::numbers::pi) * nu * nu * chi).epsilon(1e-12));
    CHECK(g.mu_ratio == 0.0);  // no inelasticity, no density-gradient heat flux
  }
}

TEST_CASE("Inelastic Garzó–Dufty coefficients: finite, positive, mu carries heat up a T gradient",
          "[hydro][constitutive]") {
  for (double e : {0.0, 0.3, 0.7, 0.95, 0.999}) {
    for (double nu : {0.0, 0.2, 0.5, 0.8}) {
      const double chi = pair_correlation(nu);
      const auto g = garzo_dufty_2d(nu, chi, e);
      INFO("e = " << e << " nu = " << nu);
      // The denominators nu_kappa* - 2 zeta* and 2 nu_kappa* - 3 zeta* in closed form: never zero.
      CHECK(g.nu_kappa_star - 2 * g.zeta_star == Approx(chi * (1 + e) * (0.25 - (1 - e) / 16.0)).epsilon(1e-12));
      if (nu > 0) CHECK(g.kappa_ratio > 0);
      CHECK(g.mu_ratio >= 0);
      if (e >= 0.5) CHECK(g.mu_ratio > 0);
    }
  }
  // The floor of the kinetic conductivity acts only where its numerator would be negative
  // (e < 1/2, nu chi > 8 / (3 (1 + e)^2 (1 - 2e))).
  const double nu = 0.8, chi = pair_correlation(nu);
  REQUIRE(nu * chi > 8.0 / 3.0);
  CHECK(garzo_dufty_2d(nu, chi, 0.0).kappa_k_star == 0.0);
  CHECK(garzo_dufty_2d(nu, chi, 0.0).kappa_ratio == Approx(2.0 / std::numbers::pi * nu * nu * chi));
  CHECK(garzo_dufty_2d(0.05, pair_correlation(0.05), 0.0).kappa_k_star > 0.0);
  // Dilute: zeta* = (1 - e^2)/2, nu_kappa* = ((1 + e)/2)(1/2 + 15(1 - e)/8) (Garzó–Dufty, d = 2).
  const auto g = garzo_dufty_2d(0.0, 1.0, 0.95);
  CHECK(g.zeta_star == Approx(0.5 * (1 - 0.95 * 0.95)));
  CHECK(g.nu_kappa_star == Approx(0.975 * (0.5 + 15.0 / 8.0 * 0.05)));
  CHECK(g.kappa_k_star > 1.0);  // inelastic cooling raises kappa above its elastic value
}

TEST_CASE("Cooling rate is the Haff rate zeta0 = sqrt(pi)(1 - r^2) chi n d sqrt(T/m)", "[hydro][constitutive]") {
  const double m = 3e-5, d = 0.002, r = 0.8;
  GranularGas gas(m, d, ConstantRestitution{r}, false);
  const double n = 5e4, T = 1e-5;
  const double chi = pair_correlation(gas.area_fraction(n));
  CHECK(gas.transport(n, T).zeta == Approx(std::sqrt(std::numbers::pi) * (1 - r * r) * chi * n * d * std::sqrt(T / m)));
  GranularGas sonine(m, d, ConstantRestitution{r}, true);
  CHECK(sonine.transport(n, T).zeta / gas.transport(n, T).zeta == Approx(1.0 + 3.0 * sonine_a2_2d(r) / 16.0));
}

TEST_CASE("The equation of state is inverted exactly on both branches of chi, below close packing",
          "[hydro][constitutive]") {
  const double m = 3e-5, d = 0.002;
  for (const RestitutionLaw& law : {RestitutionLaw{ConstantRestitution{0.7}}, RestitutionLaw{VelocityDependentRestitution{}}}) {
    GranularGas gas(m, d, law, false);
    for (double T : {1e-12, 1e-6, 1e-3}) {
      for (double nu : {1e-8, 1e-3, 0.1, 0.4, 0.6899, 0.69, 0.6901, 0.75, 0.81, 0.8199, 0.819999}) {
        const double n = nu * 4.0 / (std::numbers::pi * d * d);
        const double p = gas.pressure(n, T);
        INFO("T = " << T << " nu = " << nu);
        CHECK(gas.number_density(p, T) == Approx(n).epsilon(1e-11));
      }
      // However large the pressure, the density stays below random close packing.
      CHECK(gas.area_fraction(gas.number_density(1e300, T)) < random_close_packing);
      CHECK(std::isfinite(pair_correlation(gas.area_fraction(gas.number_density(1e300, T)))));
    }
  }
}

TEST_CASE("Mean free path l = 1/(sqrt(8) n d chi)", "[hydro][constitutive]") {
  GranularGas gas(3e-5, 0.002, ConstantRestitution{0.9}, false);
  const double n = 1e4;
  CHECK(gas.mean_free_path(n) == Approx(1.0 / (std::sqrt(8.0) * n * 0.002 * pair_correlation(gas.area_fraction(n)))));
}

TEST_CASE("The kinetic part of the shear viscosity: Enskog's eta0 (1/chi + nu) when elastic, all of eta when dilute",
          "[hydro][constitutive]") {
  // The cycle model's walls see the velocity anisotropy n (T_z - T_x) = -2 eta_k du/dz (docs/hydro.md,
  // "The walls' normal temperature"): eta_k must be the kinetic part alone, which in 2D Enskog is
  // eta0 (1/chi)(1 + nu chi) of eta = eta0 [1/chi + 2 nu + (1 + 8/pi) nu^2 chi].
  const double m = 3e-5, d = 0.002, T = 1e-5;
  const GranularGas elastic(m, d, ConstantRestitution{1.0}, false);
  const double eta0 = std::sqrt(m * T / std::numbers::pi) / (2 * d);
  for (double nu : {0.01, 0.2, 0.5}) {
    const double n = nu * 4 / (std::numbers::pi * d * d), chi = pair_correlation(nu);
    const auto v = elastic.viscosities(elastic.transport(n, T), T);
    CHECK(v.eta_kinetic == Approx(eta0 * (1 / chi + nu)).epsilon(1e-12));
    CHECK(v.eta == Approx(eta0 * (1 / chi + 2 * nu + (1 + 8 / std::numbers::pi) * nu * nu * chi)).epsilon(1e-12));
  }
  const GranularGas inelastic(m, d, ConstantRestitution{0.7}, false);
  double previous_share = 1.0;
  for (double nu : {1e-6, 0.1, 0.3, 0.6}) {
    const auto v = inelastic.viscosities(inelastic.transport(nu * 4 / (std::numbers::pi * d * d), T), T);
    const double share = v.eta_kinetic / v.eta;
    INFO("nu " << nu << ": eta_k / eta " << share);
    if (nu < 1e-5) CHECK(share == Approx(1.0).epsilon(1e-4));
    CHECK(share <= previous_share);
    previous_share = share;
  }
}

