// The mass grids (graded, adaptive) and the local Knudsen number (docs/physics.md §4).
#include <catch2/catch.hpp>
#include <cmath>

#include "hydro/adaptive_grid.hpp"
#include "hydro/knudsen.hpp"
#include "hydro/mass_grid.hpp"

using namespace vgas;
using namespace vgas::hydro;

TEST_CASE("Graded grid: ends at 0 and 1, monotone, largest/smallest cell = grading", "[hydro][grid]") {
  for (double grading : {1.0, 4.0, 16.0}) {
    const auto g = MassGrid::graded(200, grading);
    REQUIRE(g.cells() == 200);
    CHECK(g.s.front() == 0.0);
    CHECK(g.s.back() == 1.0);
    double lo = 1, hi = 0;
    for (int i = 0; i < 200; ++i) {
      const double ds = g.s[i + 1] - g.s[i];
      REQUIRE(ds > 0);
      lo = std::min(lo, ds), hi = std::max(hi, ds);
    }
    CHECK(hi / lo == Approx(grading).epsilon(0.02));
  }
}

TEST_CASE("Adaptive grid puts nodes where z(s) is steep", "[hydro][grid]") {
  // A solution whose last 5 % of the mass spans half the height (a tall, nearly empty top).
  const auto g0 = MassGrid::graded(100, 1.0);
  std::vector<double> z, logT;
  for (double s : g0.s) {
    z.push_back(s < 0.95 ? 0.5 * s / 0.95 : 0.5 + 0.5 * (s - 0.95) / 0.05);
    logT.push_back(0.0);
  }
  const auto g = adapted_grid(g0.s, z, logT, 100);
  CHECK(g.s.front() == 0.0);
  CHECK(g.s.back() == 1.0);
  int top = 0;
  for (int i = 0; i <= 100; ++i) {
    if (i > 0) REQUIRE(g.s[i] > g.s[i - 1]);
    if (g.s[i] > 0.95) ++top;
  }
  // Arc 0.50 of 1.58, plus the floor (half the arc, spread in s): 23 % of the nodes lie in the top, not 5 %.
  CHECK(top > 20);
  CHECK(top < 40);
  // Interpolation reproduces a linear function exactly.
  std::vector<double> lin;
  for (double s : g0.s) lin.push_back(3 * s + 1);
  const auto on = interpolate_on(g0.s, lin, g.s);
  for (std::size_t i = 0; i < on.size(); ++i) CHECK(on[i] == Approx(3 * g.s[i] + 1));
}

TEST_CASE("Knudsen number: l m g / T in an ideal barometric gas, zero in a uniform one", "[hydro][knudsen]") {
  const double m = 3e-5, d = 0.002, g = 9.8, T = 1e-5, n0 = 10.0;  // dilute: chi = 1
  GranularGas gas(m, d, ConstantRestitution{1.0}, false);
  std::vector<double> z, n, Ts;
  const double lambda = T / (m * g);
  for (int i = 0; i <= 400; ++i) {
    z.push_back(0.05 * i / 400);
    n.push_back(n0 * std::exp(-z.back() / lambda));
    Ts.push_back(T);
  }
  const auto Kn = local_knudsen(gas, z, n, Ts, g);
  for (std::size_t i = 1; i + 1 < z.size(); i += 50)
    CHECK(Kn[i] == Approx(gas.mean_free_path(n[i]) / lambda).epsilon(1e-3));  // n/|n'| = T/(m g)
  const auto flat = local_knudsen(gas, z, std::vector<double>(z.size(), n0), Ts, 0.0);
  for (double k : flat) CHECK(k == 0.0);
  CHECK(knudsen_validity(z, flat).find("everywhere") != std::string::npos);
  CHECK(knudsen_validity(z, Kn).find("not valid") != std::string::npos);
}
