// Exact checks of the cycle-resolved continuum model (docs/physics.md §5b), on the model and its
// integrator directly: an elastic gas with the piston at rest relaxes to the Enskog barometric
// profile (energy conserved); a homogeneous bed cools by Haff's law (constant r) and as t^(-5/3)
// (the viscoelastic branch of r(v)); a shock moves at the Rankine–Hugoniot speed. Each for the
// Navier–Stokes cycle model and for the anisotropic model (T_z, T_x apart), whose exact limits these
// are too; and the anisotropic model's own relaxation rate.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydro/cycle_integrator.hpp"
#include "hydro/quadrature.hpp"

using namespace vgas;
using namespace vgas::hydro;

namespace {

constexpr double m = 3e-5, d = 0.002;

struct Bed {
  GranularGas gas;
  CycleModel model;
  Bed(const RestitutionLaw& law, int cells, double mass_per_width, double z_lid, double g, bool anisotropic)
      : gas(m, d, law, false),
        model(gas, ParabolicPiston{0.0, 20.0}, LidWall(ConstantRestitution{1.0}, m), LidWall(ConstantRestitution{1.0}, m),
              MassGrid::graded(cells, 1.0), mass_per_width, z_lid, g, ArtificialViscosity{}, Settings::ClosureScale{},
              anisotropic) {}
  // Cells of equal height over [0, height] at temperature T(s) (s the normalised mass), at rest.
  std::vector<double> uniform(double height, const std::function<double(double)>& T) const {
    const int K = model.cells();
    std::vector<double> z(K + 1), u(K + 1, 0.0), t(K);
    for (int i = 0; i <= K; ++i) z[i] = height * i / K;
    for (int j = 0; j < K; ++j) t[j] = T((j + 0.5) / K);
    return model.state_from(z, u, t);
  }
};

IntegratorOptions tight(double speed) {
  IntegratorOptions o;
  o.tolerance = 1e-8;
  o.speed_scale = speed;
  o.height_scale = 0.1;
  return o;
}

}  // namespace

TEST_CASE("Cycle model: an elastic gas with the piston at rest relaxes to the Enskog barometric profile",
          "[hydro][physics]") {
  // 5 layers, barometric height T/(m g) = 10 mm; the lid far above (never reached). Start with a
  // uniform column 3x too high and a temperature bump: it falls, sloshes, and viscosity and
  // conduction bring it to rest at one temperature, with total energy conserved.
  const double g = 9.8, M_total = 5.0 / d, T_guess = m * g * 0.01;
  const bool anisotropic = GENERATE(false, true);
  Bed bed(ConstantRestitution{1.0}, 200, M_total, 1.0, g, anisotropic);
  std::vector<double> y = bed.uniform(0.15, [&](double s) { return T_guess * (1.0 + 0.5 * std::sin(M_PI * s)); });
  const double E0 = bed.model.energy(y.data());
  CycleIntegrator integrator(bed.model, tight(1.0));
  WallContact contact{true, false};
  integrator.advance(0.0, 40.0, y, contact);
  CHECK(bed.model.energy(y.data()) == Approx(E0).epsilon(1e-5));
  CHECK(contact.piston);
  CHECK_FALSE(contact.lid);

  // At rest, at one temperature.
  const int K = bed.model.cells();
  double T_mean = 0, u_max = 0, T_spread = 0;
  for (int j = 0; j < K; ++j) T_mean += bed.model.temperature(y.data(), j) / K;
  for (int j = 0; j < K; ++j) T_spread = std::max(T_spread, std::abs(bed.model.temperature(y.data(), j) / T_mean - 1));
  for (int i = 0; i <= K; ++i) u_max = std::max(u_max, std::abs(y[bed.model.u_index(i)]));
  INFO("T_mean/(m g) = " << T_mean / (m * g) << " m, spread " << T_spread << ", u_max " << u_max);
  CHECK(T_spread < 1e-4);
  CHECK(u_max < 1e-4 * std::sqrt(T_mean / m));

  // Heights against z(M) = int_0^M dM' / n(m g (M_total - M'), T): the cell midpoint rule is
  // second order; the isothermal top is at infinity, so compare below 90% of the mass.
  Quadrature q(1e-12);
  const auto z = bed.model.heights(y.data());
  double worst = 0;
  const double z90 = q.finite([&](double M) { return 1.0 / bed.gas.number_density(m * g * (M_total - M), T_mean); }, 0.0,
                              0.9 * M_total);
  for (int i = 0; i <= K * 9 / 10; ++i) {
    const double M = M_total * i / K;
    const double exact =
        i == 0 ? 0.0 : q.finite([&](double Mp) { return 1.0 / bed.gas.number_density(m * g * (M_total - Mp), T_mean); },
                                0.0, M);
    worst = std::max(worst, std::abs(z[i] - exact) / z90);
  }
  INFO("largest height error below 90% of the mass: " << worst << " of z(0.9 M)");
  CHECK(worst < 2e-4);
}

TEST_CASE("Cycle model: a homogeneous bed cools by Haff's law", "[hydro][physics]") {
  // No gravity, both walls at rest and in contact, elastic walls: the bed stays uniform and
  // dT/dt = -zeta T with zeta = zeta0 sqrt(T/T0): T = T0 / (1 + zeta0 t / 2)^2.
  const double r = 0.8, H = 0.05, M_total = 4.0 / d, T0 = m * 0.25;
  const bool anisotropic = GENERATE(false, true);
  Bed bed(ConstantRestitution{r}, 40, M_total, H, 0.0, anisotropic);
  std::vector<double> y = bed.uniform(H, [&](double) { return T0; });
  const double n0 = M_total / H, zeta0 = bed.gas.transport(n0, T0).zeta;
  CycleIntegrator integrator(bed.model, tight(std::sqrt(T0 / m)));
  WallContact contact{true, true};
  double t = 0;
  for (double t_next : {1.0 / zeta0, 10.0 / zeta0, 100.0 / zeta0}) {
    integrator.advance(t, t_next, y, contact);
    t = t_next;
    const double haff = T0 / std::pow(1.0 + 0.5 * zeta0 * t, 2);
    for (int j : {0, 20, 39}) {
      INFO("zeta0 t = " << zeta0 * t << ", cell " << j);
      CHECK(bed.model.temperature(y.data(), j) == Approx(haff).epsilon(1e-5));
    }
  }
  CHECK(contact.piston);
  CHECK(contact.lid);
}

TEST_CASE("Cycle model: a homogeneous bed with r(v) cools as t^(-5/3) at late times", "[hydro][physics]") {
  // Viscoelastic branch: eps_eff ~ T^(1/10), so zeta ~ T^(3/5) and T ~ t^(-5/3) once T/m << v0^2.
  const double H = 0.05, M_total = 4.0 / d, T0 = m * 1e-4;
  const bool anisotropic = GENERATE(false, true);
  Bed bed(VelocityDependentRestitution{0.95, 0.3}, 20, M_total, H, 0.0, anisotropic);
  std::vector<double> y = bed.uniform(H, [&](double) { return T0; });
  const double zeta0 = bed.gas.transport(M_total / H, T0).zeta;
  CycleIntegrator integrator(bed.model, tight(std::sqrt(T0 / m)));
  WallContact contact{true, true};
  const double t1 = 1e4 / zeta0, t2 = 1e5 / zeta0;
  integrator.advance(0.0, t1, y, contact);
  const double T1 = bed.model.temperature(y.data(), 10);
  integrator.advance(t1, t2, y, contact);
  const double T2 = bed.model.temperature(y.data(), 10);
  const double exponent = std::log(T2 / T1) / std::log(t2 / t1);
  INFO("T/m at t1: " << T1 / m << " m^2/s^2; local exponent " << exponent);
  CHECK(exponent == Approx(-5.0 / 3.0).epsilon(0.01));
}

namespace {

// The reflected shock of an elastic Enskog gas (n1, T1) moving at -U onto a wall at rest: in the
// wall frame the gas behind it is at rest and the shock moves up at D. Jump conditions (mass,
// momentum, enthalpy per disk h = T + p/n, internal energy T per disk in 2D):
//   n1 (U + D) = n2 D,   p2 - p1 = m n1 (U + D) U,   h1 + m (U + D)^2 / 2 = h2 + m D^2 / 2.
// For a trial n2 the first two give D and p2, the equation of state T2; the third is solved for n2
// by bisection.
struct ShockState {
  double n2, T2, D;
};
ShockState rankine_hugoniot(const GranularGas& gas, double n1, double T1, double U) {
  const double p1 = gas.pressure(n1, T1);
  auto at = [&](double n2, double& T2, double& D) {
    D = n1 * U / (n2 - n1);
    const double p2 = p1 + m * n1 * (U + D) * U;
    T2 = p2 / gas.pressure(n2, 1.0);  // elastic: p is linear in T
    return (T1 + p1 / n1 + 0.5 * m * (U + D) * (U + D)) - (T2 + p2 / n2 + 0.5 * m * D * D);
  };
  double lo = n1 * (1 + 1e-9), hi = 0.8 * 4 / (M_PI * d * d), T2 = 0, D = 0;
  const double f_lo = at(lo, T2, D);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if ((at(mid, T2, D) > 0) == (f_lo > 0)) lo = mid; else hi = mid;
  }
  const double n2 = 0.5 * (lo + hi);
  at(n2, T2, D);
  return {n2, T2, D};
}

// Height where n crosses the mean of its two plateaus, searching down from the top of the
// compressed region (linear interpolation between the cells).
double shock_height(const CycleModel& model, const std::vector<double>& y, double n_half) {
  const auto z = model.heights(y.data());
  for (int j = model.cells() - 1; j > 0; --j) {
    const double a = model.number_density(y.data(), j - 1), b = model.number_density(y.data(), j);
    if (a >= n_half && b < n_half) {
      const double za = 0.5 * (z[j - 1] + z[j]), zb = 0.5 * (z[j] + z[j + 1]);
      return za + (a - n_half) / (a - b) * (zb - za);
    }
  }
  return std::nan("");
}

}  // namespace

TEST_CASE("Cycle model: a shock in an elastic Enskog gas moves at the Rankine-Hugoniot speed", "[hydro][physics]") {
  // Area fraction 0.2 (chi = 1.43), T1/m = 0.04 m^2/s^2, falling at U = 1 m/s (Mach ~ 3.5) onto the
  // piston at rest; no gravity, the lid far away. The shock (a few mean free paths thick, ~2 mm,
  // resolved by 0.5 mm cells) is measured between 0.05 s and 0.15 s, before the rarefaction from
  // the free top (its head at ~1.4 m/s downwards) reaches it.
  const double nu1 = 0.2, n1 = nu1 * 4 / (M_PI * d * d), T1 = m * 0.04, U = 1.0, height = 0.6;
  const int K = 1200;
  const bool anisotropic = GENERATE(false, true);
  INFO((anisotropic ? "anisotropic" : "Navier-Stokes") << " model");
  Bed bed(ConstantRestitution{1.0}, K, n1 * height, 10.0, 0.0, anisotropic);
  std::vector<double> z(K + 1), u(K + 1, -U), T(K, T1);
  for (int i = 0; i <= K; ++i) z[i] = height * i / K;
  u[0] = 0.0;  // the bottom edge is on the piston
  std::vector<double> y = bed.model.state_from(z, u, T);
  IntegratorOptions o;
  o.tolerance = 1e-7;
  o.speed_scale = U;
  o.height_scale = height;
  CycleIntegrator integrator(bed.model, o);
  WallContact contact{true, false};
  const ShockState rh = rankine_hugoniot(bed.gas, n1, T1, U);
  const double n_half = 0.5 * (n1 + rh.n2);
  integrator.advance(0.0, 0.05, y, contact);
  const double z1 = shock_height(bed.model, y, n_half);
  integrator.advance(0.05, 0.15, y, contact);
  const double z2 = shock_height(bed.model, y, n_half);
  const double D = (z2 - z1) / 0.10;
  // The plateau behind the shock, half way down to the piston.
  const auto heights = bed.model.heights(y.data());
  int behind = 0;
  while (heights[behind + 1] < 0.5 * z2) ++behind;
  const double n2 = bed.model.number_density(y.data(), behind), T2 = bed.model.temperature(y.data(), behind);
  INFO("RH: D = " << rh.D << " m/s, n2/n1 = " << rh.n2 / n1 << ", T2/T1 = " << rh.T2 / T1 << "; measured D = " << D
                  << ", n2/n1 = " << n2 / n1 << ", T2/T1 = " << T2 / T1);
  CHECK(D == Approx(rh.D).epsilon(0.01));
  CHECK(n2 == Approx(rh.n2).epsilon(0.01));
  CHECK(T2 == Approx(rh.T2).epsilon(0.01));
  CHECK(contact.piston);
}

TEST_CASE("Anisotropic cycle model: a uniform gas at rest relaxes T_z - T_x at p / eta and cools at zeta",
          "[hydro][physics]") {
  // No gradients, no flow, walls apart: dT_z/dt = -zeta T_z - nu (T_z - T_x) and
  // dT_x/dt = -zeta T_x + nu (T_z - T_x), so d(T_z - T_x)/dt = -(2 nu + zeta)(T_z - T_x) = -(p / eta)(T_z - T_x)
  // and d((T_z + T_x)/2)/dt = -zeta T: the rates the model's Navier–Stokes limit is built on,
  // checked from the right-hand side at area fractions 0.05 and 0.4, r = 0.7 and 1.
  for (double r : {1.0, 0.7})
    for (double nu : {0.05, 0.4}) {
      const double n = nu * 4 / (M_PI * d * d), H = 0.02, M_total = n * H, T = m * 0.1;
      Bed bed(ConstantRestitution{r}, 10, M_total, 1.0, 0.0, true);
      std::vector<double> y = bed.uniform(H, [&](double) { return T; });
      const double a = std::log(3.0);  // T_z = 3 T_x
      for (int j = 0; j < bed.model.cells(); ++j) y[bed.model.anisotropy_index(j)] = a;
      std::vector<double> ydot(y.size());
      REQUIRE(bed.model.rhs(0.0, y.data(), ydot.data(), WallContact{false, false}));
      const int j = 5;  // an interior cell: no edge flux
      const auto [Tz, Tx] = bed.model.temperatures_zx(y.data(), j);
      CHECK(Tz == Approx(1.5 * T).epsilon(1e-12));
      CHECK(Tx == Approx(0.5 * T).epsilon(1e-12));
      // T_z = 2 T s, T_x = 2 T (1 - s) with s = 1 / (1 + e^-a): the chain rule.
      const double dT = ydot[bed.model.theta_index(j)] * T, da = ydot[bed.model.anisotropy_index(j)];
      const double sg = 1 / (1 + std::exp(-a));
      const double dTz = 2 * dT * sg + 2 * T * sg * (1 - sg) * da, dTx = 2 * dT * (1 - sg) - 2 * T * sg * (1 - sg) * da;
      const LocalTransport tr = bed.gas.transport(n, T);
      const double p_over_eta = bed.gas.pressure(n, T) / bed.gas.viscosities(tr, T).eta;
      INFO("r = " << r << ", area fraction " << nu << ": p/eta = " << p_over_eta << " 1/s, zeta = " << tr.zeta << " 1/s");
      CHECK((dTz - dTx) / (Tz - Tx) == Approx(-p_over_eta).epsilon(1e-9));
      CHECK(dT / T == Approx(-tr.zeta).margin(1e-9 * p_over_eta));
      // The edges' stress: the gas at rest pushes its free edges out at P_zz = p + n (T_z - T_x)/2.
      const double stress = bed.gas.pressure(n, T) + 0.5 * n * (Tz - Tx);
      CHECK(ydot[bed.model.u_index(0)] == Approx(-stress / (m * bed.model.node_mass()[0])).epsilon(1e-9));
    }
}
