// r(v) averaged over a Maxwellian (docs/physics.md §4): the check values, the viscoelastic limit, the
// constant-r special case, and the ln T table against direct quadrature.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydro/effective_restitution.hpp"

using namespace vgas;
using namespace vgas::hydro;

namespace {
const VelocityDependentRestitution paper{0.95, 0.3};
double pair_speed(double T_over_m) { return std::sqrt(2.0 * T_over_m); }
}  // namespace

TEST_CASE("eps_eff reproduces the check values of docs/physics.md §4.3", "[hydro][restitution]") {
  // T/m (m^2/s^2) -> eps_eff, given to three digits: |difference| <= half a unit of the last digit.
  const std::vector<std::pair<double, double>> checks{{1e-6, 0.038}, {1e-4, 0.060}, {1e-3, 0.075}, {1e-2, 0.122},
                                                      {0.045, 0.315}, {0.1, 0.432}, {1.0, 0.679}};
  for (auto [T_over_m, expected] : checks) {
    INFO("T/m = " << T_over_m);
    CHECK(std::abs(rayleigh_inelasticity(paper, pair_speed(T_over_m)) - expected) <= 0.0005 + 1e-12);
  }
}

TEST_CASE("eps_eff tends to its viscoelastic limit 2.2432 (1 - r0)(s/v0)^(1/5)", "[hydro][restitution]") {
  // The next term of 1 - r^2 = 2 delta - delta^2 is relatively delta/2, delta = (1 - r0)(v/v0)^(1/5):
  // the ratio must approach 1 at that rate.
  double previous_gap = 1.0;
  for (double T_over_m : {1e-8, 1e-10, 1e-12, 1e-14}) {
    const double s = pair_speed(T_over_m);
    const double ratio = rayleigh_inelasticity(paper, s) / viscoelastic_inelasticity(paper, s);
    const double gap = std::abs(ratio - 1.0);
    INFO("T/m = " << T_over_m << " ratio " << ratio);
    CHECK(gap < 0.6 * (1.0 - paper.r0) * std::pow(s / paper.v0, 0.2) * 1.2);
    CHECK(gap < previous_gap);
    previous_gap = gap;
  }
  CHECK(std::pow(2.0, 1.1) * std::tgamma(2.1) == Approx(2.2432).epsilon(1e-4));
  // Cooling rate zeta T ~ sqrt(T) eps T ~ T^(8/5): d ln eps / d ln T -> 1/10.
  const double a = rayleigh_inelasticity(paper, pair_speed(1e-14)), b = rayleigh_inelasticity(paper, pair_speed(1e-13));
  CHECK(std::log(b / a) / std::log(10.0) == Approx(0.1).margin(0.003));
}

TEST_CASE("A constant r is the exact special case (no table, no quadrature)", "[hydro][restitution]") {
  for (double r : {1.0, 0.95, 0.7}) {
    EffectiveRestitution e(ConstantRestitution{r}, 3e-5, ImpactScale::pair);
    CHECK(e.constant());
    CHECK(e.inelasticity(1e-6) == 1.0 - r * r);
    CHECK(e.pressure_factor(1e-3) == 1.0 + r);
  }
  // The Rayleigh moments themselves are normalised: r0 = 1 with a yield speed far above s is elastic.
  const VelocityDependentRestitution elastic_below{1.0, 1e3};
  CHECK(rayleigh_pressure_factor(elastic_below, 1e-3) == Approx(2.0).epsilon(1e-9));
  CHECK(rayleigh_inelasticity(elastic_below, 1e-3) == Approx(0.0).margin(1e-12));
}

TEST_CASE("The ln T table agrees with direct quadrature", "[hydro][restitution]") {
  const double m = 3e-5;
  for (auto scale : {ImpactScale::pair, ImpactScale::wall}) {
    EffectiveRestitution table(paper, m, scale);
    CHECK_FALSE(table.constant());
    for (double T_over_m : {3.3e-9, 2e-6, 7e-4, 0.013, 0.2, 0.77, 3.1, 40.0}) {
      const double T = m * T_over_m, s = table.speed(T);
      INFO("T/m = " << T_over_m);
      CHECK(table.inelasticity(T) == Approx(rayleigh_inelasticity(paper, s)).epsilon(2e-5));
      CHECK(table.pressure_factor(T) == Approx(rayleigh_pressure_factor(paper, s)).epsilon(2e-6));
    }
    CHECK(table.clamped() == 0);
    // Outside the table the ends are used, and counted (never NaN).
    CHECK(std::isfinite(table.inelasticity(m * 1e-20)));
    CHECK(table.clamped() == 1);
  }
}

TEST_CASE("1 + e_p lies between 1 and 2 and tends to 2 for a cold gas", "[hydro][restitution]") {
  double previous = 2.0;
  for (double T_over_m : {1e-12, 1e-8, 1e-4, 1e-2, 1.0, 10.0}) {
    const double pf = rayleigh_pressure_factor(paper, pair_speed(T_over_m));
    CHECK(pf > 1.0);
    CHECK(pf < previous);
    previous = pf;
  }
  CHECK(rayleigh_pressure_factor(paper, pair_speed(1e-14)) == Approx(2.0).margin(0.01));
}
