// Kinetic-theory wall fluxes (docs/physics.md §4): the piston's averaged power against its limits and
// against the formula's own double integral, the lid's loss and impulse.
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "hydro/quadrature.hpp"
#include "hydro/wall_flux.hpp"

using namespace vgas;
using namespace vgas::hydro;

namespace {
constexpr double m = 3e-5;

// Pi(u) of docs/physics.md §4.5 for a unit-density Maxwellian, by direct quadrature.
double power_at(const RestitutionLaw& law, double u, double T) {
  const double sigma = std::sqrt(T / m);
  Quadrature q(1e-11);
  auto f = [&](double v) { return std::exp(-0.5 * v * v / (sigma * sigma)) / (std::sqrt(2 * std::numbers::pi) * sigma); };
  auto integrand = [&](double w) {
    const double r = restitution(law, w);
    return w * f(u - w) * (2 * u * w * (1 + r) - (1 - r * r) * w * w);
  };
  std::vector<double> breaks{0.3, std::max(u, 0.0)};
  const double top = std::max(u, 0.0) + 40 * sigma;
  return 0.5 * m * q.finite(integrand, 0.0, top, breaks);
}

// Waveforms of maximum speed V (1 Hz; only V and the shape of the velocity enter the fluxes).
PistonMotion parabolic(double V) { return ParabolicPiston{V / 4.0, 1.0}; }
PistonMotion sine(double V) { return SinePiston{V / std::numbers::pi, 1.0}; }

// The piston wall's tabulated work and loss per unit density against the direct evaluation.
void check_table_against_direct(const RestitutionLaw& law, const PistonMotion& waveform,
                                std::initializer_list<double> temperatures_over_m, double tolerance) {
  PistonWall wall(law, waveform, m);
  for (double T_over_m : temperatures_over_m) {
    const double T = m * T_over_m;
    const auto direct = piston_power_per_density(law, waveform, m, T);
    const auto table = wall.per_density(T);
    INFO("T/m = " << T_over_m);
    CHECK(table.work == Approx(direct.work).epsilon(tolerance));
    CHECK(table.loss == Approx(direct.loss).epsilon(tolerance));
  }
}
}  // namespace

TEST_CASE("Elastic piston, V << sqrt(T/m): <Pi> = (2/3) sqrt(2/pi) n sqrt(m T) V^2", "[hydro][walls]") {
  const double T = m * 1.0;  // sigma = 1 m/s
  for (double V : {1e-2, 3e-2}) {
    const auto p = piston_power_per_density(ConstantRestitution{1.0}, parabolic(V), m, T);
    const double limit = 2.0 / 3.0 * std::sqrt(2.0 / std::numbers::pi) * std::sqrt(m * T) * V * V;
    CHECK(p.loss == 0.0);
    // Corrections are O((V/sigma)^2) relative.
    CHECK(p.net() == Approx(limit).epsilon(2.0 * V * V));
  }
}

TEST_CASE("Elastic piston, V >> sqrt(T/m): <Pi> -> m n (V^3/4 + (T/m) V/2)", "[hydro][walls]") {
  double previous_gap = 1.0;
  for (double V : {10.0, 30.0, 100.0}) {
    const double T = m * 1.0;
    const auto p = piston_power_per_density(ConstantRestitution{1.0}, parabolic(V), m, T);
    const double limit = m * (V * V * V / 4.0 + (T / m) * V / 2.0);
    const double gap = std::abs(p.net() / limit - 1.0);
    INFO("V/sigma = " << V << " gap " << gap);
    CHECK(gap < previous_gap);
    CHECK(gap < 1.0 / (V * V));  // the limit holds to O((sigma/V)^2) or better
    previous_gap = gap;
  }
}

TEST_CASE("The triangle-wave reduction equals (1/2V) int Pi(u) du of docs/physics.md §4.5", "[hydro][walls]") {
  const RestitutionLaw law = VelocityDependentRestitution{0.95, 0.3};
  Quadrature outer(1e-9);
  for (double T_over_m : {0.02, 0.5, 4.0}) {
    const double T = m * T_over_m, V = 2.0;
    const double direct = outer.finite([&](double u) { return power_at(law, u, T); }, -V, V, {0.0, 0.3, -0.3}) / (2 * V);
    const auto p = piston_power_per_density(law, parabolic(V), m, T);
    INFO("T/m = " << T_over_m);
    CHECK(p.net() == Approx(direct).epsilon(1e-7));
  }
}

TEST_CASE("The sine waveform averages Pi(u) over the arcsine distribution", "[hydro][walls]") {
  const RestitutionLaw law = ConstantRestitution{0.9};
  Quadrature outer(1e-9);
  const double V = 1.5;
  // A warm gas, and a cold one (sigma = V/1500: the kernel's peak is narrow and must not be missed).
  for (double T_over_m : {0.3, 1e-6}) {
    const double T = m * T_over_m;
    const double direct =
        outer.finite([&](double phi) { return power_at(law, V * std::cos(phi), T); }, 0.0, std::numbers::pi) /
        std::numbers::pi;
    INFO("T/m = " << T_over_m);
    CHECK(piston_power_per_density(law, sine(V), m, T).net() == Approx(direct).epsilon(1e-6));
  }
}

TEST_CASE("The sine piston table agrees with the adaptive (qaws) reference", "[hydro][walls]") {
  const RestitutionLaw law = VelocityDependentRestitution{0.95, 0.3};
  // Cold (qaws) and warm (midpoint rule) kernels.
  check_table_against_direct(law, sine(2.5), {1e-6, 2e-3, 0.05, 0.8, 6.0}, 1e-4);
}

TEST_CASE("A piston at rest is a lid: its loss is D and it does no work", "[hydro][walls]") {
  const RestitutionLaw law = VelocityDependentRestitution{0.95, 0.3};
  LidWall lid(law, m);
  for (double T_over_m : {1e-6, 1e-3, 0.09, 1.0}) {
    const double T = m * T_over_m;
    const auto p = piston_power_per_density(law, parabolic(0.0), m, T);
    INFO("T/m = " << T_over_m);
    CHECK(p.work == 0.0);
    CHECK(p.loss == Approx(lid.loss(1.0, T)).epsilon(3e-5));  // lid: from the ln T table
  }
  // Constant r: D = (1 - r^2) n T sqrt(T/(2 pi m)).
  LidWall c(ConstantRestitution{0.7}, m);
  const double n = 1e4, T = 2e-6;
  CHECK(c.loss(n, T) == Approx(0.51 * n * T * std::sqrt(T / (2 * std::numbers::pi * m))));
}

TEST_CASE("Lid: elastic impulse times collision rate is the ideal-gas pressure n T", "[hydro][walls]") {
  LidWall lid(ConstantRestitution{1.0}, m);
  const double n = 3e4, T = 5e-6;
  CHECK(lid.collision_rate(n, T) * lid.impulse_per_collision(T) == Approx(n * T).epsilon(1e-14));
  // With r(v): Delta I = m sigma sqrt(pi/2)(1 + e_p,wall), between the plastic and elastic values.
  LidWall rv(VelocityDependentRestitution{}, m);
  const double I = rv.impulse_per_collision(T), elastic = lid.impulse_per_collision(T);
  CHECK(I < elastic);
  CHECK(I > 0.5 * elastic);
}

TEST_CASE("The piston table agrees with direct quadrature", "[hydro][walls]") {
  const RestitutionLaw law = VelocityDependentRestitution{0.95, 0.3};
  check_table_against_direct(law, parabolic(2.0), {1e-7, 1e-3, 0.07, 0.6, 5.0}, 1e-5);
}
