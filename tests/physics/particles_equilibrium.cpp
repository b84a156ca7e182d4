// r = 1 everywhere, piston at rest, with gravity (PHYSICS.md §3, "Exact checks"): energy conserved
// to round-off over more than 10^6 events, equipartition T_x = T_z, and the dilute barometric
// profile n(z) ~ exp(-m g z / T).
#include <catch2/catch.hpp>

#include <gsl/gsl_fit.h>

#include "core/kinetic.hpp"
#include "particles_support.hpp"

using namespace vgas;
using namespace particles_test;

namespace {
const char* elastic_at_rest = R"(
[box]
width = 2.0
height = 0.08
[grains]
layers = 0.2
[piston]
stroke = 0
frequency = 1
[gravity]
g = 9.8
[restitution]
law = "constant"
r = 1
[initial]
region = "box"
speed = 0.5
[run]
cycles = 100
transient = 50   # thermalise the uniform start, whose z distribution is not the equilibrium one
batches = 20
[measure]
profiles = { bins = 40 }
time_series = { interval = 0.05 }
)";
}  // namespace

TEST_CASE("particles: elastic disks at rest under gravity conserve energy, share it equally, and fall off barometrically",
          "[particles][physics]") {
  const Result r = run_scene(elastic_at_rest);
  REQUIRE(r.complete);
  // Energy to round-off over >= 1e6 events.
  CHECK(r.cost.events >= 1000000);
  const auto& E = r.time_series.value.at("E");
  double worst = 0;
  for (double e : E) worst = std::max(worst, std::abs(e / E.front() - 1.0));
  INFO("events " << r.cost.events << ", largest relative energy change " << worst);
  CHECK(worst <= 1e-9);
  CHECK(r.diagnostics.at("max_overlap_over_d") <= 1e-9);

  // Equipartition: T_x = T_z within errors (block means of the time series after the transient).
  const auto& Tx = r.time_series.value.at("T_x");
  const auto& Tz = r.time_series.value.at("T_z");
  std::vector<double> diff(Tx.size());
  for (std::size_t i = 0; i < Tx.size(); ++i) diff[i] = Tx[i] - Tz[i];
  const std::size_t skip = Tx.size() / 15;
  const Estimate dT = block_mean(diff, 20, skip), T = block_mean(Tx, 20, skip);
  INFO("T_x - T_z = " << dT.value << " +- " << dT.stderr_ << " (T_x = " << T.value << ")");
  CHECK(std::abs(dT.value) < 4 * dT.stderr_);
  CHECK(dT.stderr_ < 0.05 * T.value);  // the test has the power to see a 20% imbalance

  // Barometric profile: weighted fit of ln n(z) = c - z / H, with H = T / (m g). The disks' own
  // area makes the gas slightly non-ideal: with p = n T (1 + 2 nu chi), dp/dz = -m g n gives
  // d/dz [ln n + 4 nu] = -m g / T to first order in the area fraction nu (~0.01 here, a 4%
  // effect on the slope that the fit of ln n alone would mistake for a wrong temperature).
  const ProfileSet& p = r.profiles.at(0);
  std::vector<double> z, y, w;
  const double d = r.scene.grains.diameter, half_bin = 0.5 * (p.z[1] - p.z[0]);
  for (std::size_t b = 0; b < p.z.size(); ++b) {
    // Only bins wholly inside the centres' range [d/2, z_lid - d/2].
    if (p.z[b] - half_bin < 0.5 * d || p.z[b] + half_bin > r.scene.lid_height() - 0.5 * d) continue;
    const double n = p.field.at("n")[b], e = p.field_stderr.at("n")[b];
    if (!(n > 0) || !(e > 0) || e > 0.2 * n) continue;
    z.push_back(p.z[b]);
    y.push_back(std::log(n) + 4.0 * area_fraction_of(n, d));
    w.push_back(n * n / (e * e));  // 1 / var(ln n)
  }
  REQUIRE(z.size() >= 10);
  double c0, c1, cov00, cov01, cov11, chisq;
  gsl_fit_wlinear(z.data(), 1, w.data(), 1, y.data(), 1, z.size(), &c0, &c1, &cov00, &cov01, &cov11, &chisq);
  const double m = r.scene.grains.mass, g = 9.8;
  const double slope_theory = -m * g / T.value;
  const double slope_err = std::hypot(std::sqrt(cov11), std::abs(slope_theory) * T.stderr_ / T.value);
  INFO("d (ln n + 4 nu) / dz = " << c1 << " +- " << std::sqrt(cov11) << ", -m g / T = " << slope_theory << ", chi2/dof "
                        << chisq / (z.size() - 2));
  CHECK(std::abs(c1 - slope_theory) < 4 * slope_err);
  CHECK(chisq / (z.size() - 2) < 3.0);  // the profile is an exponential
}
