// One test body run against every level (OpenMM style): the common observables exist, are
// physical, and obey the balance laws of docs/physics.md §3 within each level's own error.
#include <catch2/catch.hpp>

#include <cmath>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;

namespace {

const std::string scene_text = vgas_test::vibrated_bed_toml() + R"(
[restitution]
law = "velocity-dependent"
[run]
cycles = 60
transient = 20
batches = 10
seed = 3
)";

Result run_level(const std::string& level) {
  const Scene s = parse_scene(scene_text, "levels-contract", {}, compare::scene_sections());
  Progress quiet;
  return compare::solver_for(level)(s, RunControl{}, quiet);
}

// |a - b| within k combined standard errors, or within a relative round-off floor for exact levels.
bool consistent(const Estimate& a, const Estimate& b, double k, double rel_floor) {
  const double err = std::hypot(std::isfinite(a.stderr_) ? a.stderr_ : 0.0, std::isfinite(b.stderr_) ? b.stderr_ : 0.0);
  return std::abs(a.value - b.value) <= std::max(k * err, rel_floor * std::abs(a.value));
}

}  // namespace

TEST_CASE("every level honours the common contract and the balance laws", "[levels][slow]") {
  for (const std::string& level : compare::level_names()) {  // every registered level
    DYNAMIC_SECTION("level " << level) {
      const Result r = run_level(level);
      CHECK(r.level == level);
      REQUIRE(r.complete);
      for (auto name : {"P", "N_c", "dI", "T_total", "T_bed", "piston_force"}) {
        INFO(name);
        REQUIRE(r.get(name).known());
        CHECK(r.get(name).value > 0);
      }
      CHECK(r.cost.wall_s > 0);
      // P = N_c dI / L (the lid pressure is rate times mean impulse).
      const double L = r.scene.box.width;
      const Estimate P = r.get("P"), Nc = r.get("N_c"), dI = r.get("dI");
      CHECK(std::abs(P.value - Nc.value * dI.value / L) <=
            std::max(4 * P.stderr_, 1e-6 * P.value) + 4 * P.value * std::hypot(Nc.relative_error(), dI.relative_error()));
      // Momentum balance: mean piston force = P + N m g / L.
      const double weight = r.scene.disk_count() * r.scene.grains.mass * r.scene.gravity_g() / L;
      Estimate expected = P;
      expected.value += weight;
      INFO("piston force " << r.get("piston_force").value << " +- " << r.get("piston_force").stderr_ << ", P + Nmg/L "
                           << expected.value);
      CHECK(consistent(r.get("piston_force"), expected, 4, 1e-6));
      // Energy balance: injected = dissipated in a steady state.
      REQUIRE(r.power.count("injected"));
      REQUIRE(r.power.count("dissipated"));
      INFO("injected " << r.power.at("injected").value << " dissipated " << r.power.at("dissipated").value);
      CHECK(consistent(r.power.at("injected"), r.power.at("dissipated"), 4, 1e-5));
    }
  }
}

TEST_CASE("DSMC differs from the exact particle dynamics by its measured model error on a moderately dilute bed",
          "[levels][slow]") {
  // Enskog-Boltzmann DSMC assumes molecular chaos and Enskog's chi; at n = 2 (area fraction ~0.1)
  // that costs a few percent, measured at the default scene (docs/dsmc.md, "Against the particle
  // level": `vgas compare data/scenes/default.toml --levels particles,dsmc`, 200 cycles after 50):
  // DSMC / particles - 1 and the error of that ratio. This run (60 cycles, seed 3) must find the same
  // difference within 4 combined errors: a DSMC drifting from its model error fails, in either direction.
  struct Measured {
    const char* name;
    double difference, error;
  };
  const Measured measured[] = {{"P", 0.4126 / 0.4273 - 1, std::hypot(0.0015 / 0.4126, 0.0029 / 0.4273)},
                               {"N_c", 2229.0 / 2241.0 - 1, std::hypot(5.7 / 2229.0, 9.5 / 2241.0)},
                               {"dI", 3.702 / 3.813 - 1, std::hypot(0.0078 / 3.702, 0.016 / 3.813)},
                               {"T_total", 8.968 / 9.256 - 1, std::hypot(0.026 / 8.968, 0.051 / 9.256)}};
  const Result p = run_level("particles"), d = run_level("dsmc");
  for (const Measured& m : measured) {
    const Estimate a = d.get(m.name), b = p.get(m.name);
    const double difference = a.value / b.value - 1;
    const double error = std::hypot(std::hypot(a.relative_error(), b.relative_error()), m.error);
    INFO(m.name << ": particles " << b.value << " +- " << b.stderr_ << ", dsmc " << a.value << " +- " << a.stderr_
                << ": difference " << difference << ", measured " << m.difference << ", combined error " << error);
    CHECK(std::abs(difference - m.difference) <= 4 * error);
  }
}
