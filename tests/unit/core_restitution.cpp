// The restitution laws (docs/physics.md §2, McNamara & Falcon Eq. 1).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/model/restitution.hpp"

using namespace vgas;

TEST_CASE("r(v) is continuous at v0 and equals r0 there", "[restitution]") {
  for (double r0 : {0.5, 0.7, 0.95, 0.99}) {
    for (double v0 : {0.05, 0.3, 1.0}) {
      const VelocityDependentRestitution r{r0, v0};
      INFO("r0 = " << r0 << ", v0 = " << v0);
      CHECK(r(v0) == Approx(r0).epsilon(1e-15));
      const double below = r(v0 * (1 - 1e-9)), above = r(v0 * (1 + 1e-9));
      CHECK(std::abs(below - r0) < 1e-9);
      CHECK(std::abs(above - r0) < 1e-9);
      // Both one-sided formulas meet at v0.
      CHECK(1.0 - (1.0 - r0) * std::pow(1.0, 0.2) == Approx(r0 * std::pow(1.0, -0.25)));
    }
  }
}

TEST_CASE("r(1 m/s) ~ 0.703 with the paper's parameters", "[restitution]") {
  const VelocityDependentRestitution r{0.95, 0.3};
  CHECK(r(1.0) == Approx(0.703).margin(5e-4));
  // "r ~ 0.7" at 1 m/s (paper, Sec. II A) and r < 1 everywhere.
  for (double v = 1e-8; v < 100; v *= 1.3) {
    CHECK(r(v) > 0.0);
    CHECK(r(v) < 1.0);
  }
}

TEST_CASE("r(v) -> 1 as v -> 0 and decreases monotonically", "[restitution]") {
  const VelocityDependentRestitution r{0.95, 0.3};
  CHECK(r(0.0) == 1.0);
  CHECK(1.0 - r(1e-15) < 1e-3);  // (1 - r0) (v/v0)^(1/5): slow, but to 1
  CHECK(1.0 - r(1e-15) == Approx(0.05 * std::pow(1e-15 / 0.3, 0.2)).epsilon(1e-12));
  double previous = r(0.0);
  for (double v = 1e-10; v < 1e3; v *= 1.1) {
    CHECK(r(v) < previous);
    previous = r(v);
  }
}

TEST_CASE("both branches follow their power laws", "[restitution]") {
  const double r0 = 0.95, v0 = 0.3;
  const VelocityDependentRestitution r{r0, v0};
  // Viscoelastic: ln(1 - r) = (1/5) ln v + const below v0.
  for (double v = 1e-6; 2 * v < v0; v *= 2.7) {
    const double slope = (std::log(1 - r(2 * v)) - std::log(1 - r(v))) / std::log(2.0);
    CHECK(slope == Approx(0.2).epsilon(1e-10));
  }
  // Plastic: ln r = -(1/4) ln v + const above v0.
  for (double v = 0.31; v < 100; v *= 2.7) {
    const double slope = (std::log(r(2 * v)) - std::log(r(v))) / std::log(2.0);
    CHECK(slope == Approx(-0.25).epsilon(1e-12));
  }
}

TEST_CASE("constant law and the variant helpers", "[restitution]") {
  const RestitutionLaw c = ConstantRestitution{0.7};
  const RestitutionLaw v = VelocityDependentRestitution{0.95, 0.3};
  CHECK(is_constant(c));
  CHECK_FALSE(is_constant(v));
  for (double s : {0.0, 1e-3, 1.0, 10.0}) CHECK(restitution(c, s) == 0.7);
  CHECK(restitution(v, 1.0) == VelocityDependentRestitution{0.95, 0.3}(1.0));
}
