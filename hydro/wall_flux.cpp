#include "hydro/wall_flux.hpp"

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

PistonPowerPerDensity piston_power_per_density(const RestitutionLaw& wall_law, Waveform waveform, double V,
                                               double mass, double T) {
  const double sigma = std::sqrt(T / mass);
  Quadrature q(1e-9), inner(1e-10);
  std::vector<double> breaks{V, V - 5 * sigma, V + 5 * sigma, V - sigma, V + sigma};
  if (auto v = std::get_if<VelocityDependentRestitution>(&wall_law)) breaks.push_back(v->v0);
  const double top = V + 40.0 * sigma;
  auto kernels = [&](double w, double& a0, double& a1) {
    if (waveform == Waveform::parabolic || V == 0.0) {
      TriangleKernels{V, sigma}(w, a0, a1);
      return;
    }
    // Arcsine: u = V cos(phi), density 1 / (pi sqrt(V^2 - u^2)) on [-V, V] (GSL qaws).
    auto f = [&](double u) { return std::exp(-0.5 * (u - w) * (u - w) / (sigma * sigma)) / (sqrt2pi * sigma); };
    a0 = inner.arcsine_weighted(f, -V, V) / std::numbers::pi;
    a1 = inner.arcsine_weighted([&](double u) { return u * f(u); }, -V, V) / std::numbers::pi;
  };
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

PistonWall::PistonWall(const RestitutionLaw& wall_law, Waveform waveform, double V, double mass)
    : mass_(mass), V_(V) {
  const double lo = EffectiveRestitution::log_lo, hi = EffectiveRestitution::log_hi;
  // Sine kernels cost an inner quadrature each: a coarser table (still smooth in ln T).
  const double per_unit = waveform == Waveform::sine ? 2.0 : EffectiveRestitution::nodes_per_unit;
  std::vector<PistonPowerPerDensity> values;
  auto scale = [this](double x) {
    const double s = std::sqrt(std::exp(x)) + V_;
    return mass_ * s * s * s;
  };
  // Compute each node once for both tables.
  auto compute = [&](double x) {
    values.push_back(piston_power_per_density(wall_law, waveform, V, mass, mass * std::exp(x)));
    return values.back().work / scale(x);
  };
  work_ = LogTable(compute, lo, hi, per_unit);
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

double LidWall::loss(double n, double T) const {
  return n * T * std::sqrt(T / (2.0 * std::numbers::pi * mass_)) * law_.inelasticity(T);
}
double LidWall::impulse_per_collision(double T) const {
  return mass_ * std::sqrt(T / mass_) * std::sqrt(std::numbers::pi / 2.0) * law_.pressure_factor(T);
}
double LidWall::collision_rate(double n, double T) const { return n * std::sqrt(T / mass_) / sqrt2pi; }

}  // namespace vgas::hydro
