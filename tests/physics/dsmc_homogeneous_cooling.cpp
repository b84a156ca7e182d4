// Homogeneous cooling of the Enskog DSMC gas (PHYSICS.md §6, "Checks").
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <gsl/gsl_fit.h>

#include "dsmc/periodic_box.hpp"

using namespace vgas;
using namespace vgas::dsmc;

namespace {

// van Noije & Ernst, 2D (PHYSICS.md §6).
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
  double chi, density;
};

// Free cooling from a Maxwellian: relax a2 for `relax` collisions per disk, then record
// T^(-1/2)(t) until T has fallen by `decay`.
CoolingRun cool(double r, std::uint64_t seed, int sims, double decay) {
  PeriodicBoxSpec s;
  s.sim_disks = sims;
  s.area_fraction = 0.25;
  s.law = ConstantRestitution{r};
  s.seed = seed;
  s.stream = false;  // one cell: the gas is homogeneous by construction
  PeriodicBox box(s);
  auto chunk = [&box]() { box.advance(0.1 / box.collision_frequency(), 10); };  // ~1 collision per disk
  for (int k = 0; k < 5; ++k) chunk();
  const double T0 = box.temperature();
  std::vector<double> t, y;
  double a2_sum = 0;
  int a2_n = 0;
  while (box.temperature() > T0 / decay) {
    chunk();
    t.push_back(box.time());
    y.push_back(1.0 / std::sqrt(box.temperature()));
    a2_sum += box.sonine_a2(), ++a2_n;
  }
  return {linear_fit(t, y).slope, a2_sum / a2_n, box.chi(), box.real_density()};
}

}  // namespace

TEST_CASE("homogeneous cooling, constant r: Haff's law and the van Noije-Ernst a2", "[dsmc][physics]") {
  const double d = 0.002, m = 3e-5;
  for (double r : {0.9, 0.8, 0.6}) {
    std::vector<double> slopes, a2s;
    double chi = 0, n = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      auto run = cool(r, seed, 50000, 30.0);
      slopes.push_back(run.slope), a2s.push_back(run.a2);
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
    const auto [a2, a2_err] = mean_sd(a2s);
    const double a2_theory = a2_van_noije_ernst(r);
    // T(t) = T0/(1 + zeta0(T0) t/2)^2  <=>  T^(-1/2) grows linearly with slope zeta0(T) T^(-1/2) / 2.
    const double slope_theory =
        std::sqrt(std::numbers::pi) * (1 - r * r) * chi * n * d * (1 + 3 * a2_theory / 16) / (2 * std::sqrt(m));
    INFO("r = " << r << ": slope " << slope << " +- " << slope_err << " (theory " << slope_theory << "), a2 " << a2
                << " +- " << a2_err << " (theory " << a2_theory << ")");
    CHECK(std::abs(slope / slope_theory - 1) < 0.01);
    CHECK(std::abs(slope - slope_theory) < 4 * slope_err + 1e-3 * slope_theory);
    CHECK(std::abs(a2 - a2_theory) < 0.006);
    CHECK(std::abs(a2 - a2_theory) < 4 * a2_err + 0.003);
  }
}
