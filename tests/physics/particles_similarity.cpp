// Similarity with gravity (docs/physics.md §3): with a constant r the only scales are g, the stroke A and
// the period. g -> k^2 g with f -> k f at fixed A keeps every length and makes every speed k times
// and every time 1/k times larger, so P -> k^2 P, T -> k^2 T, N_c -> k N_c and dI -> k dI exactly
// (in distribution; the runs differ by round-off amplified by the chaos). The paper's resonance
// test (docs/paper.md, 3.1.resonance_scaling) rests on this law, which r(v) breaks.
#include <catch2/catch.hpp>

#include <fmt/core.h>

#include <cmath>

#include "particles_support.hpp"

using namespace vgas;
using namespace particles_test;

TEST_CASE("particles: g x k^2 with f x k at fixed stroke scales P and T by k^2, N_c and dI by k (constant r)",
          "[particles][physics]") {
  const char* scene = R"(
[grains]
layers = 2
[piston]
frequency = 20
[gravity]
g = 9.8
[restitution]
law = "constant"
r = 0.9
[run]
cycles = 300
transient = 50
)";
  const double k = 1.5;  //
  const Result a = run_scene(scene);
  const Result b = run_scene(scene, {fmt::format("gravity.g={}", 9.8 * k * k), fmt::format("piston.frequency={}", 20 * k)});
  REQUIRE(a.complete);
  REQUIRE(b.complete);
  const std::vector<std::pair<const char*, double>> powers{
      {obs::pressure, 2}, {obs::T_total, 2}, {obs::T_bed, 2}, {obs::lid_rate, 1}, {obs::lid_impulse, 1}, {obs::piston_force, 2}};
  for (auto [name, power] : powers) {
    const Estimate x = a.get(name), y = b.get(name);
    const double ratio = y.value / x.value, expected = std::pow(k, power);
    const double err = ratio * std::hypot(x.relative_error(), y.relative_error());
    INFO(name << ": ratio " << ratio << " +- " << err << ", expected " << expected);
    CHECK(std::abs(ratio - expected) < 3 * err);
    CHECK(err < 0.05 * expected);  // precise enough to tell k^2 from k^1.8
  }
}
