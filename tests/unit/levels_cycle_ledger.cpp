// The one cycle ledger run on each level that counts wall collisions (particles, dsmc): one test
// body per level (OpenMM style). The relations the ledger guarantees hold to round-off on every
// level's Result, and a bed that never reaches the lid leaves dI unknown on both.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;

namespace {
Result run_level(const std::string& level, const std::string& text, const std::vector<std::string>& overrides = {}) {
  const Scene s = parse_scene(text, "levels-cycle-ledger", overrides, compare::scene_sections());
  Progress quiet;
  return compare::solver_for(level)(s, RunControl{}, quiet);
}
}  // namespace

TEST_CASE("the cycle ledger's relations hold on every cycling level", "[levels][unit]") {
  const std::string text = vgas_test::vibrated_bed_toml() + "[run]\ncycles = 20\ntransient = 5\nbatches = 5\nseed = 4\n";
  for (const std::string level : {"particles", "dsmc"}) {
    DYNAMIC_SECTION("level " << level) {
      const Result r = run_level(level, text);
      REQUIRE(r.complete);
      const double L = r.scene.box.width;
      const double P = r.get(obs::pressure).value, Nc = r.get(obs::lid_rate).value;
      REQUIRE(r.get(obs::lid_impulse).known());
      CHECK(P * L == Approx(r.get(obs::lid_impulse).value * Nc).epsilon(1e-12));
      const auto& dg = r.diagnostics;
      CHECK(dg.at("weight_per_length") ==
            Approx(r.scene.disk_count() * r.scene.grains.mass * r.scene.gravity_g() / L).epsilon(1e-14));
      CHECK(r.get(obs::piston_force).value ==
            Approx(P + dg.at("weight_per_length") + dg.at("momentum_imbalance")).epsilon(1e-10));
      const double inj = r.power.at(power::injected).value, diss = r.power.at(power::dissipated).value;
      CHECK(dg.at("energy_imbalance") == Approx(inj - diss).margin(1e-12 * std::max(inj, diss)));
      CHECK(dg.at("energy_imbalance_relative") == Approx((inj - diss) / std::max(std::abs(inj), std::abs(diss))));
      // The exact identities: round-off at the particle level, rare wall rides in DSMC.
      CHECK(std::abs(dg.at("momentum_identity_residual")) < 1e-9);
      CHECK(std::abs(dg.at("energy_identity_residual")) < 1e-9);
    }
  }
}

TEST_CASE("a bed that never reaches the lid leaves dI unknown on every cycling level", "[levels][unit]") {
  // A short stroke under gravity: the disks rise millimetres (piston speed ~0.4 m/s), the lid is 30 cm up.
  const std::string text =
      vgas_test::vibrated_bed_toml() + "[box]\ngap = 0.3\n[run]\ncycles = 10\ntransient = 2\nbatches = 5\n";
  for (const std::string level : {"particles", "dsmc"}) {
    DYNAMIC_SECTION("level " << level) {
      const Result r = run_level(level, text, {"piston.stroke=0.005"});
      REQUIRE(r.complete);
      CHECK(r.get(obs::lid_rate).value == 0.0);
      CHECK(r.observables.count(obs::lid_impulse) == 0);
      CHECK(r.get(obs::piston_force).known());
    }
  }
}
