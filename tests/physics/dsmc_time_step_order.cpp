// The order of the DSMC level's time-step error (issue 13, "Tests": refining a knob never increases
// its discretisation error beyond noise and reaches the order the method has; issue 33: the error
// of the default step known). The step is the splitting of exact streaming (walls, gravity) and
// collisions (docs/physics.md §6). Until 2026-12-23 the cells were swept in one direction and the error
// followed h^1.5; swept upward and downward on alternate steps it is a small first-order term plus
// a second-order one (docs/accuracy.md, "The DSMC time step": over three seeds P = P0 + a h + b h^2
// with a = 0.033(8), b = 0.176(7) N/m in units of period/25, chi^2 3.6 for 3 degrees of freedom,
// where a single power law gave p = 1.80 with chi^2 5.1). The criteria, written before this test's
// seed (4) was run: that form fits (chi^2 within 3 standard deviations of its degrees of freedom),
// the error shrinks at every refinement within noise, and at the default dt_per_collision the
// fitted error is below 0.3% of P (3 standard errors of the fit included).
#include <catch2/catch.hpp>

#include <gsl/gsl_multifit.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

// A small bed with gravity (150 disks, 3 layers, r = 0.9); seed 4.
const char* bed =
    "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 3\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n"
    "[restitution]\nlaw = \"constant\"\nr = 0.9\n[run]\ncycles = 240\ntransient = 20\nbatches = 10\nseed = 4\n"
    "[dsmc]\nsim_per_real = 8\n";

Result run_with_knobs(const std::vector<std::string>& knobs) {
  Progress quiet;
  const Result r = dsmc::solve(parse_scene(bed, "time step order", knobs, vgas_test::dsmc_only()), RunControl{}, quiet);
  REQUIRE(r.complete);
  return r;
}

struct QuadraticFit {
  double c[3];     // P0, a, b of P0 + a x + b x^2
  double cov[3][3];
  double chi2;
};

// Weighted least squares in x = h / h_coarsest (GSL).
QuadraticFit fit(const std::vector<double>& x, const std::vector<double>& P, const std::vector<double>& err) {
  const std::size_t n = x.size();
  gsl_matrix* X = gsl_matrix_alloc(n, 3);
  gsl_vector *y = gsl_vector_alloc(n), *w = gsl_vector_alloc(n), *c = gsl_vector_alloc(3);
  gsl_matrix* cov = gsl_matrix_alloc(3, 3);
  for (std::size_t k = 0; k < n; ++k) {
    gsl_matrix_set(X, k, 0, 1.0), gsl_matrix_set(X, k, 1, x[k]), gsl_matrix_set(X, k, 2, x[k] * x[k]);
    gsl_vector_set(y, k, P[k]), gsl_vector_set(w, k, 1.0 / (err[k] * err[k]));
  }
  gsl_multifit_linear_workspace* work = gsl_multifit_linear_alloc(n, 3);
  QuadraticFit f{};
  gsl_multifit_wlinear(X, w, y, c, cov, &f.chi2, work);
  for (int i = 0; i < 3; ++i) {
    f.c[i] = gsl_vector_get(c, i);
    for (int j = 0; j < 3; ++j) f.cov[i][j] = gsl_matrix_get(cov, i, j);
  }
  gsl_multifit_linear_free(work);
  gsl_matrix_free(X), gsl_matrix_free(cov), gsl_vector_free(y), gsl_vector_free(w), gsl_vector_free(c);
  return f;
}

}  // namespace

// [known failure, 2026-12-24] Since the steps also end on T_bed's 16 fixed phases (the ladder moved
// from 25 ... 400 to 32 ... 512 steps, the default makes 286 instead of 269) this seed fits a =
// 0.038(14), b = 0.090(13) in units of period/32 (chi^2 0.04 for 2 dof, the error shrinking at every
// refinement), and puts the default's error at 0.0053 +- 0.0014 N/m, 0.24% +- 0.07%: with its 3
// errors 0.44%, above the criterion's 0.3% (before: 0.0024 +- 0.0012, 0.11%). Kept visible, not loosened.
TEST_CASE("dsmc: the time-step error of the lid pressure is a small first-order and a second-order term",
          "[dsmc][physics][slow][!mayfail]") {
  // dsmc.dt_per_collision = 10 never binds here, so every step is exactly period / steps_per_period
  // (multiples of 16: the steps also end on T_bed's 16 fixed phases, which round any other count up).
  std::vector<double> x, P, err;
  const int coarsest = 32;
  for (int steps : {32, 64, 128, 256, 512}) {
    const Result r = run_with_knobs({"dsmc.dt_per_collision=10", "dsmc.steps_per_period=" + std::to_string(steps)});
    REQUIRE(r.diagnostics.at("steps_per_cycle") == steps);  // uniform steps: the ladder is what it says
    REQUIRE(r.diagnostics.at("time_step_min") == Approx(r.diagnostics.at("time_step_max")).epsilon(1e-9));
    x.push_back(double(coarsest) / steps);
    P.push_back(r.get(obs::pressure).value);
    err.push_back(r.get(obs::pressure).stderr_);
  }
  // The default's steps: the realised collision rate sets them (more than 200 per period here).
  const Result def = run_with_knobs({});
  const double x_default = coarsest / def.diagnostics.at("steps_per_cycle");
  const QuadraticFit f = fit(x, P, err);
  const double dof = double(x.size()) - 3;
  const double g[3] = {0.0, x_default, x_default * x_default};  // the default's error a x + b x^2
  double error = 0, var = 0;
  for (int i = 0; i < 3; ++i) {
    error += f.c[i] * g[i];
    for (int j = 0; j < 3; ++j) var += g[i] * f.cov[i][j] * g[j];
  }
  std::string table;
  for (std::size_t k = 0; k < x.size(); ++k)
    table += "period/" + std::to_string(int(std::lround(coarsest / x[k]))) + ": P = " + std::to_string(P[k]) + " +- " +
             std::to_string(err[k]) + "\n";
  INFO(table << "fit: P0 = " << f.c[0] << ", a = " << f.c[1] << " +- " << std::sqrt(f.cov[1][1]) << ", b = " << f.c[2]
             << " +- " << std::sqrt(f.cov[2][2]) << " (x = h / (period/32)), chi2 = " << f.chi2 << " for " << dof
             << " degrees of freedom; default: " << def.diagnostics.at("steps_per_cycle") << " steps per period, fitted error "
             << error << " +- " << std::sqrt(var) << " N/m");
  CHECK(f.chi2 <= dof + 3 * std::sqrt(2 * dof));
  CHECK(std::abs(error) + 3 * std::sqrt(var) < 0.003 * f.c[0]);
  // Refining never increases the error beyond noise (errors measured from the fitted limit).
  for (std::size_t k = 0; k + 1 < x.size(); ++k)
    CHECK(std::abs(P[k + 1] - f.c[0]) <= std::abs(P[k] - f.c[0]) + 3 * std::hypot(err[k], err[k + 1]));
}
