// Homogeneous cooling (docs/physics.md §3 and §6): no gravity, piston at rest, elastic walls, disks
// spread over the box. Constant r: Haff's law T = T0 / (1 + t / t_H)^2 with t_H = 2 / zeta0(T0),
// zeta0 = sqrt(pi) (1 - r^2) chi n d sqrt(T/m) (1 + 3 a2 / 16). Viscoelastic branch of r(v):
// T = T0 (1 + (3/5) B T0^(3/5) t)^(-5/3), B = 4.261 delta n d chi m^(-3/5); the whole expression
// is fitted (GSL nonlinear least squares on ln T), and a free exponent must come out as 5/3.
#include <catch2/catch.hpp>

#include <fmt/core.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <functional>
#include <numbers>

#include "core/model/kinetic.hpp"
#include "particles_support.hpp"

using namespace vgas;
using namespace particles_test;

namespace {

struct CurveData {
  const std::vector<double>* t;
  const std::vector<double>* lnT;
  std::function<double(const gsl_vector*, double)> model;  // ln T(t; params)
};

int residuals(const gsl_vector* x, void* params, gsl_vector* f) {
  const auto* d = static_cast<const CurveData*>(params);
  for (std::size_t i = 0; i < d->t->size(); ++i) gsl_vector_set(f, i, d->model(x, (*d->t)[i]) - (*d->lnT)[i]);
  return GSL_SUCCESS;
}

// Least squares of ln T against the model; returns the parameters.
std::vector<double> fit_curve(const std::vector<double>& t, const std::vector<double>& lnT, std::vector<double> start,
                              std::function<double(const gsl_vector*, double)> model) {
  CurveData data{&t, &lnT, std::move(model)};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = nullptr;  // finite-difference Jacobian
  fdf.fvv = nullptr;
  fdf.n = t.size();
  fdf.p = start.size();
  fdf.params = &data;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, fdf.n, fdf.p);
  gsl_vector_view x0 = gsl_vector_view_array(start.data(), start.size());
  gsl_multifit_nlinear_init(&x0.vector, &fdf, w);
  int info = 0;
  gsl_multifit_nlinear_driver(500, 1e-12, 1e-12, 1e-12, nullptr, nullptr, &info, w);
  std::vector<double> out(start.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = gsl_vector_get(gsl_multifit_nlinear_position(w), k);
  gsl_multifit_nlinear_free(w);
  return out;
}

// A dilute box (area fraction ~0.05, 50 diameters high) of elastic walls, piston at rest, no gravity.
std::string cooling_scene(const std::string& law, double speed, int seconds, int seed) {
  return fmt::format(R"(
[box]
width = 0.2
height = 0.1
[grains]
layers = 3.2
[piston]
stroke = 0
frequency = 1
{}
[wall_restitution]
law = "constant"
r = 1
[initial]
region = "box"
speed = {}
[run]
cycles = {}
transient = 0
batches = 2
seed = {}
[measure]
time_series = {{ interval = 0.02 }}
)", law, speed, seconds, seed);
}

struct Gas {
  double n, chi, d, m;
};
Gas gas_of(const Result& r) {
  const Scene& s = r.scene;
  const double d = s.grains.diameter;
  // Centres fill [d/2, H - d/2]: the bulk density of the dilute gas.
  const double n = s.disk_count() / (s.box.width * (s.lid_height() - d));
  return {n, pair_correlation(area_fraction_of(n, d)), d, s.grains.mass};
}

double a2_van_noije_ernst(double r) {
  return 16.0 * (1.0 - r) * (1.0 - 2.0 * r * r) / (57.0 - 25.0 * r + 30.0 * r * r * (1.0 - r));
}

}  // namespace

TEST_CASE("particles: homogeneous cooling with constant r follows Haff's law", "[particles][physics]") {
  const double r = 0.9;
  std::vector<double> ratios;
  double chi = 0;
  for (int seed = 1; seed <= 8; ++seed) {
    const Result res = run_scene(cooling_scene("[restitution]\nlaw = \"constant\"\nr = 0.9\n", 0.1, 8, seed));
    REQUIRE(res.complete);
    const auto& t = res.time_series.t;
    const auto& T = res.time_series.value.at("T_total");
    std::vector<double> lnT;
    for (double x : T) lnT.push_back(std::log(x));
    REQUIRE(T.back() < T.front() / 20);  // cooled through more than a decade
    const auto p = fit_curve(t, lnT, {std::log(T.front()), 1.0}, [](const gsl_vector* x, double tt) {
      return gsl_vector_get(x, 0) - 2.0 * std::log1p(tt / gsl_vector_get(x, 1));
    });
    const double T0 = std::exp(p[0]), tH = p[1];
    const Gas g = gas_of(res);
    chi = g.chi;
    const double zeta0 = std::sqrt(std::numbers::pi) * (1 - r * r) * g.chi * g.n * g.d * std::sqrt(T0 / g.m) *
                         (1 + 3 * a2_van_noije_ernst(r) / 16);
    ratios.push_back(tH / (2.0 / zeta0));
  }
  const Estimate ratio = mean_and_stderr(ratios);
  INFO("t_H(fit) / t_H(Enskog) = " << ratio.value << " +- " << ratio.stderr_ << " (chi = " << chi << ")");
  // Enskog theory is accurate to a few per cent at area fraction 0.05 [tolerance: 3% + 3 standard errors].
  CHECK(std::abs(ratio.value - 1.0) < 0.03 + 3 * ratio.stderr_);
  CHECK(ratio.stderr_ < 0.02);
}

TEST_CASE("particles: homogeneous cooling on the viscoelastic branch of r(v): T ~ t^(-5/3)", "[particles][physics]") {
  const double r0 = 0.95, v0 = 0.3;
  const double delta = (1 - r0) / std::pow(v0, 0.2);  // 1 - r = delta w^(1/5)
  std::vector<double> B_ratio, exponent;
  for (int seed = 1; seed <= 4; ++seed) {
    // Impact speeds stay far below v0 = 0.3 m/s: purely viscoelastic collisions.
    const Result res = run_scene(cooling_scene("[restitution]\nlaw = \"velocity-dependent\"\nr0 = 0.95\nv0 = 0.3\n", 0.04,
                                               150, seed));
    REQUIRE(res.complete);
    const auto& t = res.time_series.t;
    const auto& T = res.time_series.value.at("T_total");
    std::vector<double> lnT;
    for (double x : T) lnT.push_back(std::log(x));
    REQUIRE(T.back() < T.front() / 20);
    // The whole expression: parameters ln T0 and ln B.
    const auto p = fit_curve(t, lnT, {std::log(T.front()), std::log(5000.0)}, [](const gsl_vector* x, double tt) {
      const double lnT0 = gsl_vector_get(x, 0), B = std::exp(gsl_vector_get(x, 1));
      return lnT0 - (5.0 / 3.0) * std::log1p(0.6 * B * std::exp(0.6 * lnT0) * tt);
    });
    const Gas g = gas_of(res);
    const double B_theory = 4.261 * delta * g.n * g.d * g.chi * std::pow(g.m, -0.6);
    B_ratio.push_back(std::exp(p[1]) / B_theory);
    // A free exponent, T = T0 (1 + t / t1)^(-p), fitted after the first tenth of the run (the
    // relaxation from the Maxwellian start to the cooling state).
    std::vector<double> t_late, lnT_late;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= 0.1 * t.back()) t_late.push_back(t[k]), lnT_late.push_back(lnT[k]);
    const auto q = fit_curve(t_late, lnT_late, {std::log(T.front()), 10.0, 1.5}, [](const gsl_vector* x, double tt) {
      return gsl_vector_get(x, 0) - gsl_vector_get(x, 2) * std::log1p(tt / gsl_vector_get(x, 1));
    });
    exponent.push_back(q[2]);
  }
  const Estimate B = mean_and_stderr(B_ratio), p = mean_and_stderr(exponent);
  INFO("B(fit) / B(theory) = " << B.value << " +- " << B.stderr_ << ", exponent " << p.value << " +- " << p.stderr_);
  // Theory margins: Enskog at area fraction 0.05 (a few per cent: Haff's t_H comes out ~2% long
  // here), plus the next order in delta of 1 - r^2 = 2 delta w^(1/5) - delta^2 w^(2/5), which the
  // leading-order B leaves out and which slows the cooling by another ~2%.
  CHECK(std::abs(B.value - 1.0) < 0.05 + 3 * B.stderr_);
  CHECK(std::abs(p.value - 5.0 / 3.0) < 3 * p.stderr_ + 0.03);
  CHECK(p.stderr_ < 0.05);
}
