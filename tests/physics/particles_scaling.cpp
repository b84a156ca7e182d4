// g = 0 and constant r (docs/physics.md §7): V is the only velocity scale, so
// P ~ V^2, T ~ V^2, N_c ~ V and dI ~ V; the fitted exponents must agree within 3 standard errors.
#include <catch2/catch.hpp>

#include <fmt/core.h>

#include "core/stats/power_law_fit.hpp"
#include "particles_support.hpp"

using namespace vgas;
using namespace particles_test;

TEST_CASE("particles: classical scaling without gravity and with constant r", "[particles][physics]") {
  const char* scene = R"(
[grains]
layers = 1
[piston]
frequency = 20
[restitution]
law = "constant"
r = 0.9
[run]
cycles = 200
transient = 30
batches = 20
)";
  std::vector<double> V;
  std::map<std::string, std::vector<double>> X;
  for (double f : {10.0, 15.0, 20.0, 25.0, 30.0}) {
    const Result r = run_scene(scene, {fmt::format("piston.frequency={}", f)});
    REQUIRE(r.complete);
    V.push_back(r.scene.piston_speed());
    for (auto name : {obs::pressure, obs::T_total, obs::lid_rate, obs::lid_impulse}) X[name].push_back(r.get(name).value);
  }
  const std::map<std::string, double> expected{{obs::pressure, 2.0}, {obs::T_total, 2.0}, {obs::lid_rate, 1.0},
                                               {obs::lid_impulse, 1.0}};
  for (auto& [name, theta] : expected) {
    const PowerLawFit fit = fit_power_law(V, X[name]);
    INFO(name << ": theta = " << fit.theta << " +- " << fit.theta_stderr << " (expected " << theta << ")");
    CHECK(std::abs(fit.theta - theta) < 3 * fit.theta_stderr);
    CHECK(fit.theta_stderr < 0.05);  // precise enough to tell 2 from 1.8
    CHECK(fit.is_power_law);
  }
}
