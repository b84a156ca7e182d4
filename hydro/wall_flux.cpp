#include "hydro/wall_flux.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "hydro/quadrature.hpp"

namespace vgas::hydro {
namespace {

constexpr double sqrt2pi = 2.5066282746310002;

// A0(w) = <f(u - w)>, A1(w) = <u f(u - w)> for u uniform on [-V, V] and f the unit-density Maxwellian
// of scale sigma. Closed forms in erfc (no cancellation for w > V); a series when V << sigma.
struct TriangleKernels {
  double V, sigma;
  void operator()(double w, double& a0, double& a1) const {
    const double g = std::exp(-0.5 * w * w / (sigma * sigma)) / (sqrt2pi * sigma);
    if (V == 0.0) {
      a0 = g;
      a1 = 0.0;
      return;
    }
    const double ratio = V / sigma;
    if (ratio < 1e-3) {  // second order in V/sigma: f(w - u) ~ f - u f' + u^2 f''/2
      a0 = g * (1.0 + ratio * ratio / 6.0 * (w * w / (sigma * sigma) - 1.0));
      a1 = V * V * w / (3.0 * sigma * sigma) * g;
      return;
    }
    const double s2 = std::numbers::sqrt2 * sigma;
    a0 = (std::erfc((w - V) / s2) - std::erfc((w + V) / s2)) / (4.0 * V);
    const double em = std::exp(-0.5 * (w - V) * (w - V) / (sigma * sigma));
    const double ep = std::exp(-0.5 * (w + V) * (w + V) / (sigma * sigma));
    a1 = w * a0 + sigma / (2.0 * V * sqrt2pi) * (ep - em);
  }
};

}  // namespace

namespace {

// The kernels A0, A1 for either waveform at approach speed w.
struct PistonKernels {
  Waveform waveform;
  double V, sigma;
  Quadrature* inner;                              // sine, the reference: adaptive on the window
  const gsl_integration_glfixed_table* gl = nullptr;  // sine, for the tables: fixed Gauss–Legendre
  void operator()(double w, double& a0, double& a1) const {
    if (waveform == Waveform::parabolic || V == 0.0) {
      TriangleKernels{V, sigma}(w, a0, a1);
      return;
    }
    // Arcsine: u = V cos(phi), phi uniform on [0, pi]: A_k = (1/pi) int u^k f(u - w) dphi. In phi
    // the integrand is smooth (the arcsine singularity is gone), but f is a peak of width sigma:
    // integrate only over the window |u - w| < 12 sigma, where an adaptive rule cannot miss it.
    const double c_hi = std::min(1.0, (w + 12.0 * sigma) / V), c_lo = std::max(-1.0, (w - 12.0 * sigma) / V);
    a0 = a1 = 0.0;
    if (c_lo >= c_hi) return;
    const double phi_a = std::acos(c_hi), phi_b = std::acos(c_lo);
    auto g = [&](double phi) {
      const double u = V * std::cos(phi);
      return std::exp(-0.5 * (u - w) * (u - w) / (sigma * sigma)) / (sqrt2pi * sigma);
    };
    if (gl) {
      for (std::size_t j = 0; j < gl->n; ++j) {
        double phi, weight;
        gsl_integration_glfixed_point(phi_a, phi_b, j, &phi, &weight, gl);
        const double v = weight * g(phi);
        a0 += v;
        a1 += v * V * std::cos(phi);
      }
    } else {
      a0 = inner->finite(g, phi_a, phi_b);
      a1 = inner->finite([&](double phi) { return V * std::cos(phi) * g(phi); }, phi_a, phi_b);
    }
    a0 /= std::numbers::pi;
    a1 /= std::numbers::pi;
  }
};

// Where the integrands over w change character: the kink v0 of r(v), and w = V (the edge of the
// piston's velocity range) blurred over a few sigma.
std::vector<double> piston_breaks(const RestitutionLaw& wall_law, double V, double sigma) {
  std::vector<double> b{V, V - 5 * sigma, V + 5 * sigma, V - sigma, V + sigma};
  if (auto v = std::get_if<VelocityDependentRestitution>(&wall_law)) b.push_back(v->v0);
  return b;
}

}  // namespace

PistonPowerPerDensity piston_power_per_density(const RestitutionLaw& wall_law, Waveform waveform, double V,
                                               double mass, double T) {
  const double sigma = std::sqrt(T / mass);
  Quadrature q(1e-9), inner(1e-10);
  const PistonKernels kernels{waveform, V, sigma, &inner};
  const std::vector<double> breaks = piston_breaks(wall_law, V, sigma);
  const double top = V + 40.0 * sigma;
  PistonPowerPerDensity out;
  std::visit(
      [&](const auto& r) {
        out.work = q.finite(
            [&](double w) {
              double a0, a1;
              kernels(w, a0, a1);
              return w * w * (1.0 + r(w)) * a1;
            },
            0.0, top, breaks);
        out.loss = q.finite(
            [&](double w) {
              double a0, a1;
              kernels(w, a0, a1);
              const double e = r(w);
              return 0.5 * w * w * w * (1.0 - e * e) * a0;
            },
            0.0, top, breaks);
      },
      wall_law);
  out.work *= mass;
  out.loss *= mass;
  return out;
}

PistonPowerPerDensity piston_power_gauss_legendre(const RestitutionLaw& wall_law, Waveform waveform, double V,
                                                  double mass, double T, const void* gl_table) {
  // Both integrals in one pass of fixed Gauss–Legendre panels between the breaks (the integrands
  // are smooth on each panel); beyond V + 12 sigma the Maxwellian is below e^-72.
  const auto* table = static_cast<const gsl_integration_glfixed_table*>(gl_table);
  const double sigma = std::sqrt(T / mass);
  Quadrature inner(1e-10);
  gsl_integration_glfixed_table* window_rule = gsl_integration_glfixed_table_alloc(48);
  const PistonKernels kernels{waveform, V, sigma, &inner, window_rule};
  std::vector<double> pts{0.0, V + 12.0 * sigma};
  for (double b : piston_breaks(wall_law, V, sigma))
    if (b > 0 && b < pts[1]) pts.push_back(b);
  // The arcsine density grows like (V - w)^(-1/2) up to w ~ V - sigma: geometric panels towards V.
  if (waveform == Waveform::sine)
    for (double gap = 5.0 * sigma; gap < V; gap *= 3.0) pts.push_back(V - gap);
  std::sort(pts.begin(), pts.end());
  PistonPowerPerDensity out;
  std::visit(
      [&](const auto& r) {
        for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
          if (!(pts[k + 1] > pts[k])) continue;
          for (std::size_t j = 0; j < table->n; ++j) {
            double w, weight, a0, a1;
            gsl_integration_glfixed_point(pts[k], pts[k + 1], j, &w, &weight, table);
            kernels(w, a0, a1);
            const double e = r(w);
            out.work += weight * w * w * (1.0 + e) * a1;
            out.loss += weight * 0.5 * w * w * w * (1.0 - e * e) * a0;
          }
        }
      },
      wall_law);
  gsl_integration_glfixed_table_free(window_rule);
  out.work *= mass;
  out.loss *= mass;
  return out;
}

PistonWall::PistonWall(const RestitutionLaw& wall_law, Waveform waveform, double V, double mass)
    : mass_(mass), V_(V) {
  // Below T/m = 1e-10 V^2 the gas is cold next to the piston and the normalised values no longer
  // change (V >> sigma limit), so the table may stop there: clamping is exact to O(sigma/V).
  const double lo = V > 0 ? std::max(EffectiveRestitution::log_lo, std::log(1e-10 * V * V)) : EffectiveRestitution::log_lo;
  const double hi = EffectiveRestitution::log_hi;
  // Sine kernels cost an inner quadrature each: a coarser table (still smooth in ln T).
  const double per_unit = waveform == Waveform::sine ? 2.0 : EffectiveRestitution::nodes_per_unit;
  std::vector<PistonPowerPerDensity> values;
  auto scale = [this](double x) {
    const double s = std::sqrt(std::exp(x)) + V_;
    return mass_ * s * s * s;
  };
  // Compute each node once for both tables.
  gsl_integration_glfixed_table* gl = gsl_integration_glfixed_table_alloc(24);
  auto compute = [&](double x) {
    values.push_back(piston_power_gauss_legendre(wall_law, waveform, V, mass, mass * std::exp(x), gl));
    return values.back().work / scale(x);
  };
  work_ = LogTable(compute, lo, hi, per_unit);
  gsl_integration_glfixed_table_free(gl);
  std::size_t k = 0;
  loss_ = LogTable([&](double x) { return values[k++].loss / scale(x); }, lo, hi, per_unit);
}

PistonPowerPerDensity PistonWall::per_density(double T) const {
  const double x = std::log(T / mass_);
  const double s = std::sqrt(T / mass_) + V_;
  const double scale = mass_ * s * s * s;
  return {work_(x) * scale, std::max(0.0, loss_(x)) * scale};
}

LidWall::LidWall(const RestitutionLaw& wall_law, double mass) : mass_(mass), law_(wall_law, mass, ImpactScale::wall) {}
LidWall::LidWall(const EffectiveRestitution& disk_law, double mass) : mass_(mass), law_(disk_law, ImpactScale::wall) {}

double LidWall::loss(double n, double T) const {
  return n * T * std::sqrt(T / (2.0 * std::numbers::pi * mass_)) * law_.inelasticity(T);
}
double LidWall::impulse_per_collision(double T) const {
  return mass_ * std::sqrt(T / mass_) * std::sqrt(std::numbers::pi / 2.0) * law_.pressure_factor(T);
}
double LidWall::collision_rate(double n, double T) const { return n * std::sqrt(T / mass_) / sqrt2pi; }

}  // namespace vgas::hydro
