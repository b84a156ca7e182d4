// One test body run against every level (OpenMM style): the common observables exist, are
// physical, and obey the balance laws of docs/physics.md §3 within each level's own error.
#include <catch2/catch.hpp>

#include <cmath>

#include "compare/levels.hpp"
#include "core/scene_io.hpp"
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

TEST_CASE("DSMC reproduces the exact particle dynamics within 10% on a moderately dilute bed", "[levels][slow]") {
  // Enskog-Boltzmann DSMC assumes molecular chaos; at n = 2 (area fraction ~0.1) the lid
  // observables should be within 10% of the exact event-driven dynamics.
  const Result p = run_level("particles"), d = run_level("dsmc");
  for (auto name : {"P", "N_c", "dI", "T_total"}) {
    INFO(name << ": particles " << p.get(name).value << ", dsmc " << d.get(name).value);
    CHECK(std::abs(d.get(name).value / p.get(name).value - 1) < 0.10);
  }
}
