#include "hydro/effective_restitution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hydro/quadrature.hpp"

namespace vgas::hydro {
namespace {

// int_0^inf x^k e^{-x^2/2} h(x) dx, split at the kink x0 (if any); the Gaussian makes x > x0 + 40
// irrelevant, so a finite upper limit replaces qagiu when the kink lies far out.
template <class H>
double gauss_moment(Quadrature& q, int k, double x0, H h) {
  auto f = [k, &h](double x) { return std::pow(x, k) * std::exp(-0.5 * x * x) * h(x); };
  const double cut = 40.0;
  if (!(x0 > 0) || x0 >= cut) return q.finite(f, 0.0, cut);
  return q.finite(f, 0.0, x0) + q.to_infinity(f, x0);
}

double kink_of(const RestitutionLaw& law, double speed) {
  if (auto v = std::get_if<VelocityDependentRestitution>(&law)) return v->v0 / speed;
  return -1.0;
}

}  // namespace

double rayleigh_inelasticity(const RestitutionLaw& law, double s) {
  if (auto c = std::get_if<ConstantRestitution>(&law)) return 1.0 - c->r * c->r;
  Quadrature q(1e-11);
  const auto& r = std::get<VelocityDependentRestitution>(law);
  return 0.5 * gauss_moment(q, 3, kink_of(law, s), [&](double x) {
           const double e = r(s * x);
           return 1.0 - e * e;
         });
}

double rayleigh_pressure_factor(const RestitutionLaw& law, double s) {
  if (auto c = std::get_if<ConstantRestitution>(&law)) return 1.0 + c->r;
  Quadrature q(1e-11);
  const auto& r = std::get<VelocityDependentRestitution>(law);
  return std::sqrt(2.0 / std::numbers::pi) *
         gauss_moment(q, 2, kink_of(law, s), [&](double x) { return 1.0 + r(s * x); });
}

double viscoelastic_inelasticity(const VelocityDependentRestitution& law, double s) {
  // 1 - r^2 ~ 2 (1 - r0)(v/v0)^(1/5); (1/2) int x^{3.2} e^{-x^2/2} dx * 2 = 2^{1.1} Gamma(2.1) = 2.2432.
  const double moment = std::pow(2.0, 1.1) * std::tgamma(2.1);
  return moment * (1.0 - law.r0) * std::pow(s / law.v0, 0.2);
}

EffectiveRestitution::EffectiveRestitution(const RestitutionLaw& law, double mass, ImpactScale scale)
    : mass_(mass), factor_(scale == ImpactScale::pair ? 2.0 : 1.0) {
  if (auto c = std::get_if<ConstantRestitution>(&law)) {
    eps_const_ = 1.0 - c->r * c->r;
    pf_const_ = 1.0 + c->r;
    return;
  }
  // Tabulate in x = ln(T/m); s = sqrt(factor e^x).
  const double f = factor_;
  eps_table_.emplace([&](double x) { return rayleigh_inelasticity(law, std::sqrt(f * std::exp(x))); }, log_lo,
                     log_hi, nodes_per_unit);
  pf_table_.emplace([&](double x) { return rayleigh_pressure_factor(law, std::sqrt(f * std::exp(x))); }, log_lo,
                    log_hi, nodes_per_unit);
}

double EffectiveRestitution::speed(double T) const { return std::sqrt(factor_ * T / mass_); }

double EffectiveRestitution::inelasticity(double T) const {
  if (!eps_table_) return eps_const_;
  return std::clamp((*eps_table_)(std::log(T / mass_)), 0.0, 1.0);
}
double EffectiveRestitution::restitution(double T) const { return std::sqrt(1.0 - inelasticity(T)); }
double EffectiveRestitution::pressure_factor(double T) const {
  if (!pf_table_) return pf_const_;
  return std::clamp((*pf_table_)(std::log(T / mass_)), 1.0, 2.0);
}
std::size_t EffectiveRestitution::clamped() const {
  return eps_table_ ? eps_table_->clamped() + pf_table_->clamped() : 0;
}

}  // namespace vgas::hydro
