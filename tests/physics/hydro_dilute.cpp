// Dilute limit (issue 5; derivation in docs/hydro.md): with constant r, weak dissipation and
// V << sqrt(T/m) the walls and the bulk close the energy budget at
//   T/m = (1 + r_w) V^2 / (3 [ (1 - r_w^2) + (pi/sqrt 2) chi (1 - r^2) n ]),   n = N d / L,
// so T ~ V^2: theta_T = 2. Without gravity that holds exactly (time rescaling); with gravity it
// holds up to O(g H m / T).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/io/scene_io.hpp"
#include "core/model/kinetic.hpp"
#include "core/stats/power_law_fit.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

const double r = 0.999, layers = 0.1;

Result run(double frequency, bool gravity) {
  std::vector<std::string> o{"restitution.law=constant", "restitution.r=" + std::to_string(r),
                             "grains.layers=" + std::to_string(layers), "piston.frequency=" + std::to_string(frequency),
                             "measure.profiles.bins=60", "hydro.model=steady"};
  if (!gravity) o.push_back("gravity.g=0");
  Progress progress;
  return hydro::solve(default_scene(o, vgas_test::hydro_only()), RunControl{}, progress);
}

double estimate(const Scene& s) {
  const double V = s.piston_speed(), eps = 1 - r * r;
  const double H = s.lid_height();  // z_bottom = 0
  const double nu = area_fraction_of(s.disk_count() / (s.box.width * H), s.grains.diameter);
  const double chi = pair_correlation(nu);
  return s.grains.mass * (1 + r) * V * V / (3 * (eps + std::numbers::pi / std::sqrt(2.0) * chi * eps * layers));
}

// How far the solved profile is from the uniform gas the estimate assumes.
double nonuniformity(const Result& res) {
  const auto& T = res.profiles[0].field.at("T");
  const auto& n = res.profiles[0].field.at("n");
  double lo = 1e300, hi = 0;
  for (std::size_t b = 0; b < T.size(); ++b)
    if (n[b] > 0) lo = std::min(lo, T[b]), hi = std::max(hi, T[b]);
  return hi / lo - 1;
}

}  // namespace

TEST_CASE("Dilute limit: T matches the kinetic-theory estimate from the boundary conditions", "[hydro][physics]") {
  for (double f : {10.0, 30.0}) {
    const Result res = run(f, false);
    REQUIRE(res.complete);
    const double T = res.get("T_bed").value, T_est = estimate(res.scene);
    const double V_over_sigma2 = std::pow(res.scene.piston_speed(), 2) / (T / res.scene.grains.mass);
    // Neglected: O((V/sigma)^2) in the wall kernels, and the profile's departure from uniformity.
    const double tolerance = 2 * V_over_sigma2 + 2 * nonuniformity(res);
    INFO("f = " << f << " T = " << T << " estimate " << T_est << " (V/sigma)^2 = " << V_over_sigma2
                << " nonuniformity " << nonuniformity(res));
    CHECK(V_over_sigma2 < 0.01);
    CHECK(T == Approx(T_est).epsilon(tolerance));
  }
}

TEST_CASE("Dilute limit: theta_T = 2 over f = 10..30 Hz, exactly without gravity, nearly with it",
          "[hydro][physics]") {
  for (bool gravity : {false, true}) {
    std::vector<double> V, T;
    double worst_gravity_ratio = 0;
    for (double f = 10; f <= 30.0001; f += 2) {
      const Result res = run(f, gravity);
      REQUIRE(res.complete);
      V.push_back(res.scene.piston_speed());
      T.push_back(res.get("T_bed").value);
      worst_gravity_ratio = std::max(worst_gravity_ratio, res.scene.grains.mass * res.scene.gravity_g() *
                                                              res.scene.lid_height() / T.back());
    }
    const auto fit = fit_power_law(V, T, 0.25);
    INFO("gravity " << gravity << " theta_T = " << fit.theta << " m g H / T <= " << worst_gravity_ratio);
    REQUIRE(fit.is_power_law);
    if (!gravity) CHECK(fit.theta == Approx(2.0).margin(1e-4));  // piston-table interpolation only
    else CHECK(fit.theta == Approx(2.0).margin(2 * worst_gravity_ratio + 1e-4));
  }
}
