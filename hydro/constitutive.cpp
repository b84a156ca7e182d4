#include "hydro/constitutive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/model/kinetic.hpp"

namespace vgas::hydro {

GarzoDuftyStar garzo_dufty_2d(double nu, double chi, double e) {
  GarzoDuftyStar g{};
  const double ope = 1.0 + e;
  g.zeta_star = 0.5 * chi * (1.0 - e * e);
  g.nu_kappa_star = 0.5 * ope * chi * (0.5 + 15.0 / 8.0 * (1.0 - e));
  // nu_kappa* - 2 zeta* = chi (1 + e)(1/4 - (1 - e)/16) > 0 for every e in [0, 1]: no singularity.
  // [choice] For e < 1/2 the numerator 1 + (3/8)(1 + e)^2 nu chi (2e - 1) turns negative in a dense
  // gas (nu chi > 8/3 at e = 0): a negative conductivity, where the expansion has left its range. It
  // is floored at 0, leaving the (positive) collisional conductivity.
  const double numerator = std::max(0.0, 1.0 + 3.0 / 8.0 * ope * ope * nu * chi * (2.0 * e - 1.0));
  g.kappa_k_star = 0.5 * numerator / (g.nu_kappa_star - 2.0 * g.zeta_star);
  // 2 nu_kappa* - 3 zeta* = chi (1 + e)(1/2 + 3 (1 - e)/8) > 0 as well.
  g.mu_k_star = 2.0 * g.zeta_star * g.kappa_k_star / (2.0 * g.nu_kappa_star - 3.0 * g.zeta_star);
  const double collisional = 1.0 + 0.75 * ope * nu * chi;
  g.kappa_ratio = g.kappa_k_star * collisional + 2.0 / std::numbers::pi * ope * nu * nu * chi;
  // [choice] dense mu: the kinetic part times the same collisional-transfer factor as kappa_k
  // (Garzó–Dufty's mu has this structure; their extra O(nu chi (1 - e)) terms are dropped).
  g.mu_ratio = g.mu_k_star * collisional;
  return g;
}

double sonine_a2_2d(double e) {
  return 16.0 * (1.0 - e) * (1.0 - 2.0 * e * e) / (57.0 - 25.0 * e + 30.0 * e * e * (1.0 - e));
}

GranularGas::GranularGas(double mass, double diameter, const RestitutionLaw& law, bool sonine)
    : mass_(mass), diameter_(diameter), restitution_(law, mass, ImpactScale::pair), sonine_(sonine) {}

double GranularGas::area_fraction(double n) const { return area_fraction_of(n, diameter_); }

double GranularGas::pressure(double n, double T) const {
  const double nu = area_fraction(n);
  return enskog_pressure(n, T, nu, restitution_.pressure_factor(T));
}

double GranularGas::number_density(double p, double T) const {
  // Solve nu (1 + c nu chi(nu)) = a with a = p pi d^2 / (4 T), c = 1 + e_p; the left side rises
  // monotonically from 0 to infinity on [0, nu_c), so the root is unique.
  const double c = restitution_.pressure_factor(T);
  const double a = p * std::numbers::pi * diameter_ * diameter_ / (4.0 * T);
  const double to_n = 4.0 / (std::numbers::pi * diameter_ * diameter_);
  if (!(a > 0)) return 0.0;
  const double nuf = freezing_fraction, nuc = random_close_packing;
  auto lhs = [c](double nu) { return nu * enskog_compressibility(nu, c); };
  if (a >= lhs(nuf)) {
    // Above freezing chi = C / (nu_c - nu): with delta = nu_c - nu the equation is the quadratic
    // (1 - cC) delta^2 + (a - nu_c + 2 c C nu_c) delta - c C nu_c^2 = 0, solved without cancellation.
    const double C = dense_chi_coefficient();
    const double A = 1.0 - c * C, B = a - nuc + 2.0 * c * C * nuc, Cq = -c * C * nuc * nuc;
    const double disc = std::sqrt(B * B - 4.0 * A * Cq);
    // The positive root; B > 0 here (a >= lhs(nu_f) > nu_c), so use the form without cancellation.
    double delta = (2.0 * (-Cq)) / (B + disc);
    // Keep nu a few ulps below nu_c even for absurd pressures, so chi stays finite.
    delta = std::min(std::max(delta, 1e-15), nuc - nuf);
    return to_n * (nuc - delta);
  }
  // Below freezing: safeguarded Newton on [0, nu_f] with the analytic derivative of
  // nu + c nu^2 chi_H(nu) (chi_H: Henderson's chi, core/model/kinetic.hpp), from the second-virial guess.
  double lo = 0, hi = nuf, nu = std::min(2.0 * a / (1.0 + std::sqrt(1.0 + 4.0 * c * a)), 0.9 * nuf);
  for (int it = 0; it < 60; ++it) {
    const double chi = henderson_chi(nu), dchi = henderson_chi_slope(nu);
    const double f = nu * (1.0 + c * nu * chi) - a;
    if (f > 0) hi = nu; else lo = nu;
    const double df = 1.0 + c * (2.0 * nu * chi + nu * nu * dchi);
    double next = nu - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    // Quadratic convergence: a step of 1e-13 leaves an error of ~1e-26, below round-off.
    const bool done = std::abs(next - nu) <= 1e-13 * nu;
    nu = next;
    if (done) break;
  }
  return to_n * nu;
}

double GranularGas::mean_free_path(double n) const {
  return enskog_mean_free_path(n, diameter_, pair_correlation(area_fraction(n)));
}

LocalTransport GranularGas::transport(double n, double T) const {
  LocalTransport t;
  t.nu = area_fraction(n);
  t.chi = pair_correlation(t.nu);
  const double eps = restitution_.inelasticity(T);
  t.e = std::sqrt(1.0 - eps);
  const double thermal_speed = std::sqrt(T / mass_);
  // zeta = sqrt(pi) chi n d sqrt(T/m) eps_eff (x (1 + 3 a2/16) with the Sonine correction)
  t.zeta = std::sqrt(std::numbers::pi) * t.chi * n * diameter_ * thermal_speed * eps;
  if (sonine_) t.zeta *= 1.0 + 3.0 * sonine_a2_2d(t.e) / 16.0;
  const auto g = garzo_dufty_2d(t.nu, t.chi, t.e);
  const double kappa0 = (2.0 / diameter_) * std::sqrt(T / (std::numbers::pi * mass_));
  t.kappa = kappa0 * g.kappa_ratio;
  t.mu = T * kappa0 / n * g.mu_ratio;
  return t;
}

GranularGas::Viscosities GranularGas::viscosities(const LocalTransport& at, double T) const {
  const double e = at.e, ope = 1.0 + e, nuchi = at.nu * at.chi;
  const double eta0 = std::sqrt(mass_ * T / std::numbers::pi) / (2.0 * diameter_);
  const double nu_eta_star = 0.125 * at.chi * (7.0 - 3.0 * e) * ope;
  const double zeta_star = 0.5 * at.chi * (1.0 - e * e);
  // nu_eta* - zeta*/2 = chi (1 + e)(5 - e)/8 > 0 for every e in [0, 1]. [choice] As for kappa_k*,
  // the numerator (negative for e < 1/3 in a dense gas) is floored at 0.
  const double eta_k_star = std::max(0.0, 1.0 - 0.25 * ope * (1.0 - 3.0 * e) * nuchi) / (nu_eta_star - 0.5 * zeta_star);
  const double gamma_star = 8.0 / std::numbers::pi * at.nu * nuchi * ope;
  const double eta = eta0 * (eta_k_star * (1.0 + 0.5 * ope * nuchi) + 0.5 * gamma_star);
  return {eta, eta0 * gamma_star, eta0 * eta_k_star};
}

}  // namespace vgas::hydro
