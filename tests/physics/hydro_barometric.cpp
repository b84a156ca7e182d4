// Elastic gas between two isothermal walls under gravity: the steady state is the Enskog barometric
// profile dp/dz = -m g n with p = n T (1 + 2 nu chi) at uniform T (docs/physics.md §7; §5).
// The reference is computed independently of the grid: z(M) = (1/(m g)) int_{p(M)}^{p(0)} dp / n(p),
// with p_lid fixed by the lid height, by adaptive quadrature and bisection.
#include <catch2/catch.hpp>
#include <cmath>

#include "hydro/hydro_model.hpp"
#include "hydro/initial_guess.hpp"
#include "hydro/quadrature.hpp"
#include "hydro/steady_solver.hpp"

using namespace vgas;
using namespace vgas::hydro;

namespace {

constexpr double m = 3e-5, d = 0.002, g = 9.8;
constexpr double H = 0.05, layers = 5.0, width = 0.2;
constexpr double M_total = layers * width / d / width;  // N / L
const double T_wall = m * g * 0.01;                     // barometric height T/(m g) = 10 mm

struct Exact {
  const GranularGas& gas;
  Quadrature q{1e-12};
  double height(double p_lid, double M_from = 0.0) {
    const double p_hi = p_lid + m * g * (M_total - M_from);
    return q.finite([&](double p) { return 1.0 / gas.number_density(p, T_wall); }, p_lid, p_hi) / (m * g);
  }
  double lid_pressure() {
    double lo = std::log(1e-12), hi = std::log(1e6);
    for (int k = 0; k < 200; ++k) {
      const double mid = 0.5 * (lo + hi);
      (height(std::exp(mid)) > H ? lo : hi) = mid;
    }
    return std::exp(0.5 * (lo + hi));
  }
};

struct Solved {
  double z_error;  // max |z_i - z_exact(M_i)| / H
  double p_lid;
  SolverStats stats;
};

Solved solve_barometric(const GranularGas& gas, int cells, double grading, Exact& exact, double p_lid_exact) {
  HydroModel model(gas, IsothermalWall{T_wall}, IsothermalWall{T_wall}, MassGrid::graded(cells, grading),
                   ModelGeometry{M_total, 0.0, H, g});
  // Start away from the answer: a temperature bump (Newton must remove it) and the p_lid it implies.
  std::vector<double> T(model.nodes());
  for (int i = 0; i < model.nodes(); ++i) T[i] = T_wall * (1.0 + 0.5 * std::sin(M_PI * model.grid().s[i]));
  std::vector<double> y = model.state_from(T, model.lid_pressure_for(T));
  SteadySolver solver(model, SolverOptions{});
  Solved out;
  out.stats = solver.solve(y);
  const auto f = model.fields(y.data());
  out.z_error = 0;
  for (int i = 0; i < model.nodes(); ++i) {
    const double z_exact = H - exact.height(p_lid_exact, f.M[i]);
    out.z_error = std::max(out.z_error, std::abs(f.z[i] - z_exact) / H);
  }
  out.p_lid = f.p_lid;
  return out;
}

}  // namespace

TEST_CASE("Elastic gas, isothermal walls, gravity: the Enskog barometric profile, second order in the grid",
          "[hydro][physics]") {
  const GranularGas gas(m, d, ConstantRestitution{1.0}, false);
  Exact exact{gas};
  const double p_lid = exact.lid_pressure();
  REQUIRE(exact.height(p_lid) == Approx(H).epsilon(1e-12));
  // The bed is dense at the bottom: the Enskog correction matters (else this test could not tell).
  REQUIRE(gas.area_fraction(gas.number_density(p_lid + m * g * M_total, T_wall)) > 0.3);

  // Graded towards both walls (ratio 4): the dilute top, where 1/n grows exponentially with
  // height, is resolved from the coarsest grid on, so the asymptotic order shows at once.
  std::vector<double> z_errors, p_errors;
  for (int cells : {40, 80, 160, 320}) {
    const auto s = solve_barometric(gas, cells, 4.0, exact, p_lid);
    INFO("cells = " << cells << " z error " << s.z_error << " path " << s.stats.path << " " << s.stats.failure);
    REQUIRE(s.stats.converged);
    CHECK(s.stats.newton_iterations > 0);  // the bump had to be removed
    z_errors.push_back(s.z_error);
    p_errors.push_back(std::abs(s.p_lid / p_lid - 1.0));
  }
  for (const auto* errors : {&z_errors, &p_errors}) {
    for (std::size_t k = 0; k + 1 < errors->size(); ++k) {
      const double order = std::log2((*errors)[k] / (*errors)[k + 1]);
      INFO((errors == &z_errors ? "z" : "p_lid") << ": observed order " << order << " between " << (*errors)[k]
                                                  << " and " << (*errors)[k + 1]);
      CHECK(order == Approx(2.0).margin(0.1));
    }
  }
  CHECK(z_errors.back() < 1e-5);
}
