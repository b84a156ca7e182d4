// Rough disks (docs/physics.md §2): r_t = -1 is the smooth limit (no tangential impulse), so it must
// reproduce the smooth statistics; r_t = +1 with r = 1 is elastic, so total (translational plus
// rotational) energy is conserved to round-off, and spin takes its share of the energy.
#include <catch2/catch.hpp>

#include "particles_support.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;
using namespace particles_test;

namespace {
const std::string vibrated = vgas_test::vibrated_bed_toml() + R"(
[restitution]
law = "velocity-dependent"
[run]
cycles = 100
transient = 20
batches = 20
)";
}  // namespace

TEST_CASE("particles: rough disks with r_t = -1 reproduce the smooth statistics", "[particles][physics]") {
  const Result smooth = run_scene(vibrated);
  const std::string rough_text = std::string(vibrated) + "[rotation]\ntangential = -1\ninertia = 0.5\n";
  // Same seed: the same trajectory exactly (the spins never act back on the translation) ...
  const Result same = run_scene(rough_text);
  CHECK(same.get(obs::pressure).value == smooth.get(obs::pressure).value);
  CHECK(same.cost.events == smooth.cost.events);
  // ... and another seed: the same statistics within errors.
  const Result rough = run_scene(rough_text, {"run.seed=11"});
  REQUIRE(smooth.complete);
  REQUIRE(rough.complete);
  for (auto name : {obs::pressure, obs::T_total, obs::lid_rate, obs::lid_impulse, obs::piston_force}) {
    INFO(name << ": smooth " << smooth.get(name).value << " +- " << smooth.get(name).stderr_ << ", rough "
              << rough.get(name).value << " +- " << rough.get(name).stderr_);
    CHECK(separation(smooth.get(name), rough.get(name)) < 3.0);
  }
  // No tangential impulse at all: not one joule goes into or out of spin.
  CHECK(std::abs(rough.diagnostics.at("energy_identity_residual")) < 1e-10);
}

TEST_CASE("particles: perfectly rough elastic disks conserve translational plus rotational energy",
          "[particles][physics]") {
  const char* rough_elastic = R"(
[box]
width = 0.2
height = 0.05
[grains]
layers = 2
[piston]
stroke = 0
frequency = 5
[gravity]
g = 9.8
[restitution]
law = "constant"
r = 1
[rotation]
tangential = 1
inertia = 0.5
[initial]
region = "box"
speed = 0.3
[run]
cycles = 20
transient = 0
batches = 2
[measure]
time_series = { interval = 0.01 }
)";
  const Result r = run_scene(rough_elastic);
  REQUIRE(r.complete);
  const auto& E = r.time_series.value.at("E");
  const auto& Trot = r.time_series.value.at("T_rot");
  double worst = 0;
  for (double e : E) worst = std::max(worst, std::abs(e / E.front() - 1.0));
  INFO("collisions " << r.diagnostics.at("collisions") << ", largest relative change of the total energy " << worst);
  CHECK(r.diagnostics.at("collisions") > 2e4);
  CHECK(worst <= 1e-9);
  // Energy is exchanged with the spins (so the rough rule is active).
  double lo = Trot.front(), hi = Trot.front();
  for (double x : Trot) lo = std::min(lo, x), hi = std::max(hi, x);
  CHECK(hi - lo > 0.05 * Trot.front());
}
