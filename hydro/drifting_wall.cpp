#include "hydro/drifting_wall.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hydro/quadrature.hpp"

namespace vgas::hydro {

DriftingWallFlux drifting_wall_flux(const RestitutionLaw& law, double mass, double n, double T, double u) {
  DriftingWallFlux out;
  if (!(n > 0) || !(T > 0)) return out;
  const double sigma = std::sqrt(T / mass);
  const double top = std::max(u, 0.0) + 12.0 * sigma;  // the Gaussian is below 1e-31 beyond
  const double norm = n / (std::sqrt(2.0 * std::numbers::pi) * sigma);
  auto f = [&](double w) { return norm * std::exp(-0.5 * (w - u) * (w - u) / (sigma * sigma)); };
  std::vector<double> breaks = law.kinks();
  if (u > 0) breaks.push_back(u);
  Quadrature q(1e-9);
  out.rate = q.finite([&](double w) { return w * f(w); }, 0.0, top, breaks);
  out.loss = 0.5 * mass * q.finite([&](double w) {
    const double r = law(w);
    return w * w * w * f(w) * (1.0 - r * r);
  }, 0.0, top, breaks);
  return out;
}

}  // namespace vgas::hydro
