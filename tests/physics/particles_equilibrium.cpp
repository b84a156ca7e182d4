// r = 1 everywhere, piston at rest, with gravity (docs/physics.md §7): energy conserved
// to round-off over more than 10^6 events, equipartition T_x = T_z, and the dilute barometric
// profile n(z) ~ exp(-m g z / T).
#include <catch2/catch.hpp>

#include <gsl/gsl_fit.h>

#include <string>
#include <vector>

#include "core/model/kinetic.hpp"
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
          "[particles][physics][cells-only]") {
  // Independent runs (seeds): the errors estimated within one run from block means are 3-4 times
  // too small here (a sparse gas exchanges kinetic and potential energy slowly), so the checks use
  // the spread between seeds. Measured over 9 seeds: per-run deviations of the slope from theory of
  // up to 0.7 (of ~25) against a within-run error of ~0.12.
  std::vector<double> anisotropy, slope_deviation;
  double N = 0;
  for (int seed = 1; seed <= 6; ++seed) {
    const Result r = run_scene(elastic_at_rest, {"run.seed=" + std::to_string(seed)});
    REQUIRE(r.complete);
    // Energy to round-off over >= 1e6 events.
    CHECK(r.cost.events >= 1000000);
    const auto& E = r.time_series.value.at("E");
    double worst = 0;
    for (double e : E) worst = std::max(worst, std::abs(e / E.front() - 1.0));
    INFO("seed " << seed << ": events " << r.cost.events << ", largest relative energy change " << worst);
    CHECK(worst <= 1e-9);
    CHECK(r.diagnostics.at("max_overlap_over_d") <= 1e-9);

    // Equipartition: time averages after the transient. The run is an isolated system of N disks
    // with fixed energy and zero total x-momentum (periodic in x; the walls take z-momentum), so the
    // x motion has N - 1 degrees of freedom and the z motion N: T_x / T_z = (N - 1) / N.
    const auto& Tx = r.time_series.value.at("T_x");
    const auto& Tz = r.time_series.value.at("T_z");
    std::vector<double> diff(Tx.size()), mean(Tx.size());
    for (std::size_t i = 0; i < Tx.size(); ++i) diff[i] = Tx[i] - Tz[i], mean[i] = 0.5 * (Tx[i] + Tz[i]);
    const std::size_t skip = Tx.size() / 15;
    const double T = block_mean(mean, 20, skip).value;
    anisotropy.push_back(block_mean(diff, 20, skip).value / T);

    // Barometric profile: weighted fit of ln n(z) against z. The disks' own area makes the gas
    // slightly non-ideal: with p = n T (1 + 2 nu chi), dp/dz = -m g n gives d/dz [ln n + 4 nu] =
    // -m g / T to first order in the area fraction nu (~0.01 here, a 4% effect on the slope that
    // the fit of ln n alone would mistake for a wrong temperature). In the isolated system the
    // 2N - 1 momenta make the one-disk marginal fall off as (E - U - m g z)^(N - 3/2), so the slope
    // is -m g (N - 3/2) / (N T) with N T the kinetic energy, 0.75% below the canonical value at
    // N = 200 (comparable to the test's precision).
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
    N = r.scene.disk_count();
    const double m = r.scene.grains.mass, g = 9.8;
    const double slope_theory = -m * g * (N - 1.5) / (N * T);
    slope_deviation.push_back(c1 / slope_theory - 1.0);
    INFO("d (ln n + 4 nu) / dz = " << c1 << " +- " << std::sqrt(cov11) << ", -m g (N - 3/2) / (N T) = " << slope_theory
                                 << ", T_x - T_z = " << anisotropy.back() << " T, chi2/dof " << chisq / (z.size() - 2));
    CHECK(chisq / (z.size() - 2) < 3.0);  // each profile is an exponential
  }
  const Estimate a = mean_and_stderr(anisotropy), s = mean_and_stderr(slope_deviation);
  INFO("(T_x - T_z) / T = " << a.value << " +- " << a.stderr_ << " (theory -1/N = " << -1 / N << "); slope / theory - 1 = "
                            << s.value << " +- " << s.stderr_);
  CHECK(std::abs(a.value + 1 / N) < 4 * a.stderr_);
  CHECK(std::abs(s.value) < 4 * s.stderr_);
  CHECK(a.stderr_ < 0.01);  // the test has the power to see a few per cent
  CHECK(s.stderr_ < 0.01);
}
