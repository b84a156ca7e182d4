#include "hydro/piston_wall.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/scene/errors.hpp"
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

// A sine piston's velocity u = V cos(phi), phi uniform on [0, pi]: arcsine on [-V, V].
// A_k = (1/pi) int u^k f(u - w) dphi. In phi the integrand is smooth (the arcsine singularity is
// gone), but f is a peak of width sigma: integrate only over the window |u - w| < 12 sigma, where
// an adaptive rule cannot miss it.
struct ArcsineKernels {
  double V, sigma;
  Quadrature* inner;                              // the reference: adaptive on the window
  const gsl_integration_glfixed_table* gl = nullptr;  // for the tables: fixed Gauss–Legendre
  // Each kernel costs an inner quadrature: a coarser table (still smooth in ln T).
  static constexpr double table_nodes_per_unit = 2.0;
  void operator()(double w, double& a0, double& a1) const {
    if (V == 0.0) {
      TriangleKernels{V, sigma}(w, a0, a1);
      return;
    }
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
  // The arcsine density grows like (V - w)^(-1/2) up to w ~ V - sigma: geometric panels towards V.
  void add_panels(std::vector<double>& pts) const {
    for (double gap = 5.0 * sigma; gap < V; gap *= 3.0) pts.push_back(V - gap);
  }
};

// What the time average over the drive needs from each waveform: the distribution of its velocity
// over one cycle, as the kernels A0, A1. A new waveform adds its overload here (docs/architecture.md).
TriangleKernels kernels_for(const ParabolicPiston&, double V, double sigma, Quadrature*,
                            const gsl_integration_glfixed_table*) {
  return {V, sigma};
}
ArcsineKernels kernels_for(const SinePiston&, double V, double sigma, Quadrature* inner,
                           const gsl_integration_glfixed_table* gl) {
  return {V, sigma, inner, gl};
}

// Where the integrands over w change character: the kinks of the wall's r(v), and w = V (the edge
// of the piston's velocity range) blurred over a few sigma.
std::vector<double> piston_breaks(const RestitutionLaw& wall_law, double V, double sigma) {
  std::vector<double> b{V, V - 5 * sigma, V + 5 * sigma, V - sigma, V + sigma};
  for (double kink : wall_law.kinks()) b.push_back(kink);
  return b;
}

}  // namespace

PistonPowerPerDensity piston_power_per_density(const RestitutionLaw& wall_law, const PistonMotion& piston, double mass,
                                               double T) {
  const double V = piston_max_speed(piston);
  const double sigma = std::sqrt(T / mass);
  Quadrature q(1e-9), inner(1e-10);
  const std::vector<double> breaks = piston_breaks(wall_law, V, sigma);
  const double top = V + 40.0 * sigma;
  const auto& r = wall_law;
  PistonPowerPerDensity out;
  std::visit(
      [&](const auto& waveform) {
        const auto kernels = kernels_for(waveform, V, sigma, &inner, nullptr);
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
      piston);
  out.work *= mass;
  out.loss *= mass;
  return out;
}

PistonPowerPerDensity piston_power_gauss_legendre(const RestitutionLaw& wall_law, const PistonMotion& piston,
                                                  double mass, double T, const void* gl_table) {
  // Both integrals in one pass of fixed Gauss–Legendre panels between the breaks (the integrands
  // are smooth on each panel); beyond V + 12 sigma the Maxwellian is below e^-72.
  const auto* table = static_cast<const gsl_integration_glfixed_table*>(gl_table);
  const double V = piston_max_speed(piston);
  const double sigma = std::sqrt(T / mass);
  Quadrature inner(1e-10);
  gsl_integration_glfixed_table* window_rule = gsl_integration_glfixed_table_alloc(48);
  std::vector<double> pts{0.0, V + 12.0 * sigma};
  for (double b : piston_breaks(wall_law, V, sigma))
    if (b > 0 && b < pts[1]) pts.push_back(b);
  const auto& r = wall_law;
  PistonPowerPerDensity out;
  std::visit(
      [&](const auto& waveform) {
        const auto kernels = kernels_for(waveform, V, sigma, &inner, window_rule);
        if constexpr (requires { kernels.add_panels(pts); }) kernels.add_panels(pts);
        std::sort(pts.begin(), pts.end());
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
      piston);
  gsl_integration_glfixed_table_free(window_rule);
  out.work *= mass;
  out.loss *= mass;
  return out;
}

namespace {
// How finely the piston's tables sample ln T: the waveform's kernels may ask for fewer nodes.
double table_nodes_per_unit(const PistonMotion& piston) {
  return std::visit(
      [](const auto& waveform) {
        using K = decltype(kernels_for(waveform, 0.0, 1.0, nullptr, nullptr));
        if constexpr (requires { K::table_nodes_per_unit; }) return K::table_nodes_per_unit;
        else return EffectiveRestitution::nodes_per_unit;
      },
      piston);
}
}  // namespace

PistonWall::PistonWall(const RestitutionLaw& wall_law, const PistonMotion& piston, double mass)
    : mass_(mass), V_(piston_max_speed(piston)) {
  const double V = V_;
  // Below T/m = 1e-10 V^2 the gas is cold next to the piston and the normalised values no longer
  // change (V >> sigma limit), so the table may stop there: clamping is exact to O(sigma/V).
  const double lo = V > 0 ? std::max(EffectiveRestitution::log_lo, std::log(1e-10 * V * V)) : EffectiveRestitution::log_lo;
  const double hi = EffectiveRestitution::log_hi;
  const double per_unit = table_nodes_per_unit(piston);
  std::vector<PistonPowerPerDensity> values;
  auto scale = [this](double x) {
    const double s = std::sqrt(std::exp(x)) + V_;
    return mass_ * s * s * s;
  };
  // Compute each node once for both tables.
  gsl_integration_glfixed_table* gl = gsl_integration_glfixed_table_alloc(24);
  auto compute = [&](double x) {
    values.push_back(piston_power_gauss_legendre(wall_law, piston, mass, mass * std::exp(x), gl));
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

}  // namespace vgas::hydro
