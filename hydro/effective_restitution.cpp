#include "hydro/effective_restitution.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hydro/quadrature.hpp"

namespace vgas::hydro {
namespace {

// int_0^inf x^k e^{-x^2/2} h(x) dx, split at the law's kinks x = v_kink / s; the Gaussian makes
// x > 40 irrelevant, so a finite upper limit replaces qagiu when no kink lies below it.
template <class H>
double gauss_moment(Quadrature& q, int k, const std::vector<double>& kinks, H h) {
  auto f = [k, &h](double x) { return (k == 3 ? x * x * x : x * x) * std::exp(-0.5 * x * x) * h(x); };
  const double cut = 40.0;
  std::vector<double> x{0.0};
  for (double kink : kinks)
    if (kink > 0 && kink < cut) x.push_back(kink);
  std::sort(x.begin() + 1, x.end());
  if (x.size() == 1) return q.finite(f, 0.0, cut);
  double sum = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) sum += q.finite(f, x[i], x[i + 1]);
  return sum + q.to_infinity(f, x.back());
}

// The law's kinks in units of the speed scale s.
std::vector<double> scaled_kinks(const RestitutionLaw& law, double speed) {
  std::vector<double> out = law.kinks();
  for (double& v : out) v /= speed;
  return out;
}

}  // namespace

// A closed form when the law has one (ConstantRestitution: 1 - r^2 and 1 + r), else quadrature.
double rayleigh_inelasticity(const RestitutionLaw& law, double s, double rel_tol) {
  if (auto closed = law.rayleigh_inelasticity(s)) return *closed;
  Quadrature q(rel_tol);
  return 0.5 * gauss_moment(q, 3, scaled_kinks(law, s), [&](double x) {
           const double e = law(s * x);
           return 1.0 - e * e;
         });
}

double rayleigh_pressure_factor(const RestitutionLaw& law, double s, double rel_tol) {
  if (auto closed = law.rayleigh_pressure_factor(s)) return *closed;
  Quadrature q(rel_tol);
  return std::sqrt(2.0 / std::numbers::pi) *
         gauss_moment(q, 2, scaled_kinks(law, s), [&](double x) { return 1.0 + law(s * x); });
}

double viscoelastic_inelasticity(const VelocityDependentRestitution& law, double s) {
  return law.viscoelastic_inelasticity(s);
}

namespace {

// eps and 1 + e_p together by fixed Gauss–Legendre panels (for the tables): breaks at the kink and
// across the Gaussian, which is below e^-98 beyond x = 14.
std::pair<double, double> rayleigh_pair_gauss_legendre(const RestitutionLaw& r, double s,
                                                       const gsl_integration_glfixed_table* table) {
  std::vector<double> pts{0.0, 1.0, 2.0, 3.0, 4.5, 6.5, 9.0, 14.0};
  for (double x0 : scaled_kinks(r, s))
    if (x0 > 0 && x0 < 14.0) pts.push_back(x0);
  std::sort(pts.begin(), pts.end());
  double eps = 0, pf = 0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    for (std::size_t j = 0; j < table->n; ++j) {
      double x, w;
      gsl_integration_glfixed_point(pts[k], pts[k + 1], j, &x, &w, table);
      const double g = std::exp(-0.5 * x * x), e = r(s * x);
      eps += w * x * x * x * g * (1.0 - e * e);
      pf += w * x * x * g * (1.0 + e);
    }
  }
  return {0.5 * eps, std::sqrt(2.0 / std::numbers::pi) * pf};
}

struct RayleighNodes {
  std::vector<std::pair<double, double>> values;
  RayleighNodes(const RestitutionLaw& law) {
    gsl_integration_glfixed_table* gl = gsl_integration_glfixed_table_alloc(16);
    const std::size_t n = static_cast<std::size_t>(std::ceil((EffectiveRestitution::log_hi - EffectiveRestitution::log_lo) *
                                                             EffectiveRestitution::nodes_per_unit)) + 1;
    for (std::size_t i = 0; i < n; ++i) {
      const double y = EffectiveRestitution::log_lo +
                       (EffectiveRestitution::log_hi - EffectiveRestitution::log_lo) * double(i) / double(n - 1);
      values.push_back(rayleigh_pair_gauss_legendre(law, std::sqrt(std::exp(y)), gl));
    }
    gsl_integration_glfixed_table_free(gl);
  }
};

LogTable table_of(const RayleighNodes& nodes, bool second) {
  std::size_t k = 0;
  return LogTable([&](double) { const auto& v = nodes.values[k++]; return second ? v.second : v.first; },
                  EffectiveRestitution::log_lo, EffectiveRestitution::log_hi, EffectiveRestitution::nodes_per_unit);
}

}  // namespace

RayleighTables::RayleighTables(const RestitutionLaw& law) {
  const RayleighNodes nodes(law);
  inelasticity = table_of(nodes, false);
  pressure_factor = table_of(nodes, true);
}

EffectiveRestitution::EffectiveRestitution(const RestitutionLaw& law, double mass, ImpactScale scale)
    : mass_(mass), factor_(scale == ImpactScale::pair ? 2.0 : 1.0) {
  // A constant law's averages are its closed forms at any speed: no table. Otherwise tabulate them
  // by quadrature split at the law's kinks.
  if (law.constant()) {
    eps_const_ = rayleigh_inelasticity(law, 1.0);
    pf_const_ = rayleigh_pressure_factor(law, 1.0);
    return;
  }
  tables_ = std::make_shared<const RayleighTables>(law);
}

EffectiveRestitution::EffectiveRestitution(const EffectiveRestitution& same_law, ImpactScale scale)
    : EffectiveRestitution(same_law) {
  factor_ = scale == ImpactScale::pair ? 2.0 : 1.0;
}

double EffectiveRestitution::speed(double T) const { return std::sqrt(factor_ * T / mass_); }

double EffectiveRestitution::inelasticity(double T) const {
  if (!tables_) return eps_const_;
  return std::clamp(tables_->inelasticity(std::log(factor_ * T / mass_)), 0.0, 1.0);
}
double EffectiveRestitution::restitution(double T) const { return std::sqrt(1.0 - inelasticity(T)); }
double EffectiveRestitution::pressure_factor(double T) const {
  if (!tables_) return pf_const_;
  return std::clamp(tables_->pressure_factor(std::log(factor_ * T / mass_)), 1.0, 2.0);
}
std::size_t EffectiveRestitution::clamped() const {
  return tables_ ? tables_->inelasticity.clamped() + tables_->pressure_factor.clamped() : 0;
}

}  // namespace vgas::hydro
