// Homogeneous cooling of the Enskog DSMC gas (docs/physics.md §7).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <gsl/gsl_fit.h>
#include <gsl/gsl_integration.h>

#include "dsmc/periodic_box.hpp"

using namespace vgas;
using namespace vgas::dsmc;

namespace {

// van Noije & Ernst, 2D (docs/physics.md §6).
double a2_van_noije_ernst(double r) {
  return 16.0 * (1.0 - r) * (1.0 - 2.0 * r * r) / (57.0 - 25.0 * r + 30.0 * r * r * (1.0 - r));
}

struct Fit {
  double slope, slope_sd;
};
// Least squares y = c0 + c1 t with the residual scatter as the error estimate.
Fit linear_fit(const std::vector<double>& t, const std::vector<double>& y) {
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(t.data(), 1, y.data(), 1, t.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  return {c1, std::sqrt(cov11)};
}

}  // namespace

TEST_CASE("elastic periodic gas keeps its energy and momentum", "[dsmc][physics]") {
  PeriodicBoxSpec s;
  s.sim_disks = 20000;
  s.columns = 10, s.rows = 10;
  s.area_fraction = 0.2;
  PeriodicBox box(s);
  const double T0 = box.temperature();
  box.advance(0.1 / box.collision_frequency(), 200);
  CHECK(box.tally().collisions > 20000);
  CHECK(box.temperature() == Approx(T0).epsilon(1e-12));
  CHECK(std::abs(box.momentum_x()) < 1e-13);
  CHECK(std::abs(box.momentum_z()) < 1e-13);
  CHECK(box.tally().violations < box.tally().candidates * 1e-4);
}

namespace {

struct CoolingRun {
  double slope;     // d(T^-1/2)/dt, (J^-1/2 / s)
  double a2;        // time average over the scaling state
  double a2_err;    // its standard error within the run
  double chi, density;
};

// Free cooling from a Maxwellian: relax a2 for ~10 collisions per disk, then record T^(-1/2)(t)
// over `chunks` mean collision times.
CoolingRun cool(double r, std::uint64_t seed, int sims, int chunks) {
  PeriodicBoxSpec s;
  s.sim_disks = sims;
  s.area_fraction = 0.25;
  s.law = ConstantRestitution{r};
  s.seed = seed;
  s.stream = false;  // one cell: the gas is homogeneous by construction
  PeriodicBox box(s);
  auto chunk = [&box]() { box.advance(0.1 / box.collision_frequency(), 10); };  // ~1 collision per disk
  for (int k = 0; k < 10; ++k) chunk();  // a2 relaxes over ~10 collisions per disk
  const double T0 = box.temperature();
  std::vector<double> t, y, a2;
  (void)T0;
  for (int k = 0; k < chunks; ++k) {
    chunk();
    t.push_back(box.time());
    y.push_back(1.0 / std::sqrt(box.temperature()));
    a2.push_back(box.sonine_a2());
  }
  // a2 over the second half (the scaling state), with the standard error of that mean from the
  // scatter of the snapshots (one collision time apart).
  std::vector<double> late(a2.begin() + a2.size() / 2, a2.end());
  double mean = 0, var = 0;
  for (double v : late) mean += v;
  mean /= late.size();
  for (double v : late) var += (v - mean) * (v - mean);
  var /= late.size() - 1;
  return {linear_fit(t, y).slope, mean, std::sqrt(var / late.size()), box.chi(), box.real_density()};
}

}  // namespace

TEST_CASE("homogeneous cooling, constant r: Haff's law and the van Noije-Ernst a2", "[dsmc][physics][slow]") {
  const double d = 0.002, m = 3e-5;
  for (double r : {0.9, 0.8, 0.6}) {
    std::vector<double> slopes, a2s;
    double chi = 0, n = 0, within = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      auto run = cool(r, seed, 20000, 40);
      slopes.push_back(run.slope), a2s.push_back(run.a2);
      within += run.a2_err * run.a2_err;
      chi = run.chi, n = run.density;
    }
    auto mean_sd = [](const std::vector<double>& v) {
      double a = 0, b = 0;
      for (double x : v) a += x;
      a /= v.size();
      for (double x : v) b += (x - a) * (x - a);
      return std::pair{a, std::sqrt(b / (v.size() - 1) / v.size())};
    };
    const auto [slope, slope_err] = mean_sd(slopes);
    const auto [a2, a2_between] = mean_sd(a2s);
    const double a2_err = std::max(a2_between, std::sqrt(within) / a2s.size());
    const double a2_theory = a2_van_noije_ernst(r);
    // T(t) = T0/(1 + zeta0(T0) t/2)^2  <=>  T^(-1/2) grows linearly with slope zeta0(T) T^(-1/2) / 2.
    const double slope_theory =
        std::sqrt(std::numbers::pi) * (1 - r * r) * chi * n * d * (1 + 3 * a2_theory / 16) / (2 * std::sqrt(m));
    INFO("r = " << r << ": slope " << slope << " +- " << slope_err << " (theory " << slope_theory << "), a2 " << a2
                << " +- " << a2_err << " (theory " << a2_theory << ")");
    CHECK(std::abs(slope / slope_theory - 1) < 0.01);
    CHECK(std::abs(slope - slope_theory) < 4 * slope_err + 1e-3 * slope_theory);
    // van Noije-Ernst is the first Sonine approximation: within about 0.006 of the exact a2 for
    // r >= 0.6 (docs/physics.md §6), plus 3 measured standard errors. (Measured: the DSMC a2 lies
    // 0.002 ... 0.008 below it, see docs/dsmc.md.)
    CHECK(std::abs(a2 - a2_theory) < 0.006 + 3 * a2_err);
    CHECK(a2_err < 0.002);
  }
}

namespace {
// eps_eff(T) = 1/2 int_0^inf x^3 exp(-x^2/2) (1 - r(s x)^2) dx, s^2 = 2T/m (docs/physics.md §4), by GSL.
double effective_inelasticity(const VelocityDependentRestitution& law, double T_over_m) {
  struct P {
    VelocityDependentRestitution law;
    double s;
  } p{law, std::sqrt(2.0 * T_over_m)};
  gsl_function F{[](double x, void* q) {
                   auto* pp = static_cast<P*>(q);
                   const double r = pp->law(pp->s * x);
                   return 0.5 * x * x * x * std::exp(-0.5 * x * x) * (1 - r * r);
                 },
                 &p};
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
  double result, err;
  gsl_integration_qagiu(&F, 0.0, 1e-12, 1e-10, 200, w, &result, &err);
  gsl_integration_workspace_free(w);
  return result;
}
}  // namespace

TEST_CASE("homogeneous cooling, viscoelastic r(v): the T^(8/5) cooling law", "[dsmc][physics]") {
  // All impacts far below v0: 1 - r = delta w^(1/5) with delta = (1 - r0) v0^(-1/5) (docs/physics.md §6).
  const VelocityDependentRestitution law{0.9, 100.0};
  const double d = 0.002, m = 3e-5;
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    PeriodicBoxSpec s;
    s.sim_disks = 40000;
    s.area_fraction = 0.25;
    s.law = law;
    s.seed = seed;
    s.stream = false;
    PeriodicBox box(s);
    auto chunk = [&box]() { box.advance(0.1 / box.collision_frequency(), 10); };
    for (int k = 0; k < 5; ++k) chunk();
    const double t0 = box.time(), T0 = box.temperature();
    const double n = box.real_density(), chi = box.chi();
    // The prediction dT/dt = -zeta T with zeta = sqrt(pi) chi n d sqrt(T/m) eps_eff(T), integrated
    // by RK4 along the measured times (a2 dropped: |3 a2 / 16| < 0.2% here).
    double a2 = 0;  // the Sonine correction, measured along the run (as 3 a2 / 16 for constant r)
    auto rate = [&](double T) {
      return -std::sqrt(std::numbers::pi) * chi * n * d * std::sqrt(T / m) * effective_inelasticity(law, T / m) * T *
             (1 + 3 * a2 / 16);
    };
    double T_pred = T0, t_prev = t0, ratio_sum = 0;
    int ratio_n = 0;
    std::vector<double> t, y;
    while (box.temperature() > T0 / 20) {
      chunk();
      a2 = box.sonine_a2();
      const double h = box.time() - t_prev;
      const double k1 = rate(T_pred), k2 = rate(T_pred + 0.5 * h * k1), k3 = rate(T_pred + 0.5 * h * k2),
                   k4 = rate(T_pred + h * k3);
      T_pred += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t_prev = box.time();
      ratio_sum += box.temperature() / T_pred, ++ratio_n;
      t.push_back(box.time() - t0);
      y.push_back(std::pow(box.temperature(), -0.6));
    }
    ratios.push_back(ratio_sum / ratio_n);  // measured over predicted T, averaged along the run
    // The late-time law: T^(-3/5) linear in t, slope (3/5) B with B ~ 4.261 delta n d chi m^(-3/5)
    // (leading order in delta; the (1 - r)^2 term of 1 - r^2 lowers it by ~2% here).
    const double delta = (1 - law.r0) * std::pow(law.v0, -0.2);
    const double B = 4.261 * delta * n * d * chi * std::pow(m, -0.6);
    const Fit f = linear_fit(t, y);
    INFO("seed " << seed << ": slope of T^(-3/5) " << f.slope << " vs (3/5) B = " << 0.6 * B << "; T_end / T_pred "
                 << ratios.back() << ", a2 " << a2);
    CHECK(f.slope / (0.6 * B) == Approx(1.0).margin(0.035));
    // The exponent: T^(-1/alpha) is linear in t only for alpha = 5/3; curvature of the
    // alternatives alpha = 3/2 and 2 shows up in the residuals.
    auto residual = [&](double alpha) {
      std::vector<double> z;
      for (double v : y) z.push_back(std::pow(v, 1.0 / (0.6 * alpha)));
      double c0, c1, c00, c01, c11, sumsq;
      gsl_fit_linear(t.data(), 1, z.data(), 1, t.size(), &c0, &c1, &c00, &c01, &c11, &sumsq);
      return sumsq / (c0 * c0);
    };
    CHECK(residual(5.0 / 3.0) < residual(1.5));
    CHECK(residual(5.0 / 3.0) < residual(2.0));
  }
  for (double q : ratios) {
    INFO("<T / T_predicted> = " << q);
    CHECK(q == Approx(1.0).margin(0.01));
  }
}
