// The order of the DSMC level's time-step error (issue 13, "Tests": refining a knob never increases
// its discretisation error beyond noise and reaches the order the method has). The step is the
// splitting of exact streaming (walls, gravity) and collisions (docs/physics.md §6): first order for a
// Lie splitting in general, second order in the DSMC literature for transport coefficients. The
// criterion, written before the ladder was run: the lid pressure's error P(h) - P(0) follows a
// power law c h^p over h = period/25 ... period/400 (chi^2 within 3 standard deviations of its
// degrees of freedom) with 1 <= p <= 2 within 3 sigma_p, and it shrinks at every refinement within
// noise. Measured here: p = 1.49 (docs/accuracy.md, "The DSMC time step").
#include <catch2/catch.hpp>

#include <gsl/gsl_fit.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

struct PowerLawFit {
  double p, p_lo, p_hi;  // the order and its 1-sigma interval (chi^2 within 1 of its minimum)
  double limit, c;       // P(0) and the coefficient of (h / h_coarsest)^p
  double chi2;
};

// P = limit + c (h/h0)^p: linear in (limit, c) for each p (GSL weighted fit), p by its profile chi^2.
PowerLawFit fit_order(const std::vector<double>& h, const std::vector<double>& P, const std::vector<double>& err) {
  std::vector<double> w;
  for (double e : err) w.push_back(1.0 / (e * e));
  auto at = [&](double p, PowerLawFit& f) {
    std::vector<double> x;
    for (double hh : h) x.push_back(std::pow(hh / h.front(), p));
    double c0, c1, cov00, cov01, cov11, chi2;
    gsl_fit_wlinear(x.data(), 1, w.data(), 1, P.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &chi2);
    f = {p, p, p, c0, c1, chi2};
    return chi2;
  };
  PowerLawFit best{}, trial{};
  best.chi2 = std::numeric_limits<double>::infinity();
  const double step = 0.005;
  for (double p = 0.2; p <= 4.0; p += step)
    if (at(p, trial) < best.chi2) best = trial;
  best.p_lo = best.p_hi = best.p;
  for (double p = 0.2; p <= 4.0; p += step)
    if (at(p, trial) <= best.chi2 + 1.0) best.p_lo = std::min(best.p_lo, p), best.p_hi = std::max(best.p_hi, p);
  return best;
}

}  // namespace

TEST_CASE("dsmc: the time-step error of the lid pressure falls as a power of the step between 1 and 2",
          "[dsmc][physics][slow]") {
  // A small bed with gravity (150 disks, 3 layers, r = 0.9): dsmc.dt_per_collision = 10 never binds
  // here, so every step is exactly period / steps_per_period.
  const std::string text =
      "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 3\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n"
      "[restitution]\nlaw = \"constant\"\nr = 0.9\n[run]\ncycles = 240\ntransient = 20\nbatches = 10\n"
      "[dsmc]\nsim_per_real = 8\ndt_per_collision = 10\n";
  std::vector<double> h, P, err;
  Progress quiet;
  for (int steps : {25, 50, 100, 200, 400}) {
    const Result r =
        dsmc::solve(parse_scene(text, "time step order", {"dsmc.steps_per_period=" + std::to_string(steps)}, vgas_test::dsmc_only()), RunControl{},
                    quiet);
    REQUIRE(r.complete);
    REQUIRE(r.diagnostics.at("steps_per_cycle") == steps);  // uniform steps: the ladder is what it says
    REQUIRE(r.diagnostics.at("step_refinements") == 0);
    h.push_back(1.0 / steps);
    P.push_back(r.get(obs::pressure).value);
    err.push_back(r.get(obs::pressure).stderr_);
  }
  const PowerLawFit f = fit_order(h, P, err);
  const double sigma_p = 0.5 * (f.p_hi - f.p_lo), dof = double(h.size()) - 3;
  std::string table;
  for (std::size_t k = 0; k < h.size(); ++k)
    table += "period/" + std::to_string(int(std::lround(1 / h[k]))) + ": P = " + std::to_string(P[k]) + " +- " +
             std::to_string(err[k]) + "\n";
  INFO(table << "fit: P(0) = " << f.limit << ", order p = " << f.p << " (1 sigma " << f.p_lo << " ... " << f.p_hi
             << "), chi2 = " << f.chi2 << " for " << dof << " degrees of freedom");
  CHECK(f.chi2 <= dof + 3 * std::sqrt(2 * dof));
  CHECK(f.p >= 1.0 - 3 * sigma_p);
  CHECK(f.p <= 2.0 + 3 * sigma_p);
  CHECK(sigma_p < 0.25);  // the ladder resolves the order at all
  // Refining never increases the error beyond noise (errors measured from the fitted limit).
  for (std::size_t k = 0; k + 1 < h.size(); ++k)
    CHECK(std::abs(P[k + 1] - f.limit) <= std::abs(P[k] - f.limit) + 3 * std::hypot(err[k], err[k + 1]));
}
