// One test body run against every level (OpenMM style): the common observables exist, are
// physical, and obey the balance laws of docs/physics.md §3 within each level's own error.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "compare/levels.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"
#include "tests/support/bitwise_equal.hpp"
#include "tests/support/temp_dir.hpp"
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
      // P = N_c dI / L: the three lid observables are reported consistently. It is a definition at
      // every level, not a measured law (the ledger's dI is the run's total impulse over its total
      // hits, so P, N_c and dI share their totals; the continuum models derive one of the three from
      // the other two), so it holds to round-off: a level that averaged per-cycle ratios, or stated
      // a dI of other cycles than its P, fails here.
      const double L = r.scene.box.width;
      const Estimate P = r.get("P"), Nc = r.get("N_c"), dI = r.get("dI");
      CHECK(Nc.value * dI.value / L == Approx(P.value).epsilon(1e-12));
      // The balances (docs/physics.md §3), recomputed here from the level's averages: at the counting
      // levels and the cycle-resolved continuum model (the one this scene runs) both sides are
      // measured apart (the two walls' impulses or forces, the piston's work against the losses).
      // Within 4 combined standard errors of the sides, or a round-off floor at an exact level.
      const double weight = r.scene.disk_count() * r.scene.grains.mass * r.scene.gravity_g() / L;
      const Estimate F = r.get("piston_force");
      Estimate expected = P;
      expected.value += weight;
      INFO("piston force " << F.value << " +- " << F.stderr_ << ", P + Nmg/L " << expected.value << " +- " << P.stderr_);
      CHECK(consistent(F, expected, 4, 1e-6));
      REQUIRE(r.power.count("injected"));
      REQUIRE(r.power.count("dissipated"));
      const Estimate in = r.power.at("injected"), out = r.power.at("dissipated");
      INFO("injected " << in.value << " +- " << in.stderr_ << ", dissipated " << out.value << " +- " << out.stderr_);
      CHECK(consistent(in, out, 4, 1e-5));
      // Every level states them under the same names, as this test computes them (core/run/balance.hpp).
      const auto& d = r.diagnostics;
      CHECK(d.at(balance::weight) == Approx(weight).epsilon(1e-14));
      CHECK(d.at(balance::momentum.imbalance) == Approx(F.value - expected.value).margin(1e-12 * F.value));
      CHECK(d.at(balance::momentum.stderr_) == Approx(std::hypot(F.stderr_, P.stderr_)));
      CHECK(d.at(balance::momentum.relative) ==
            Approx((F.value - expected.value) / std::max(F.value, expected.value)).margin(1e-12));
      CHECK(d.at(balance::energy.imbalance) == Approx(in.value - out.value).margin(1e-12 * in.value));
      CHECK(d.at(balance::energy.relative) ==
            Approx((in.value - out.value) / std::max(in.value, out.value)).margin(1e-12));
      // What the level's period stored closes each balance exactly: a counting level's bookkeeping
      // (it counts events) to round-off, the continuum model's time integration below its periodic
      // tolerance, 1e-4 (beyond it the integration error, not the periodicity, would set its errors).
      const double identity_bound = r.cost.events > 0 ? 1e-9 : 1e-4;
      CHECK(std::abs(d.at(balance::momentum.identity)) < identity_bound);
      CHECK(std::abs(d.at(balance::energy.identity)) < identity_bound);
      // Stored and read back (a scan resumes from its file), the balances are those written, to the bit.
      const vgas_test::TempDir dir("contract_" + level);
      write_result_file(dir / "r.h5", r);
      const Result back = read_result_file(dir / "r.h5", compare::scene_sections());
      for (const auto& [name, value] : d) {
        INFO(name);
        REQUIRE(back.diagnostics.count(name));
        CHECK(vgas_test::same(back.diagnostics.at(name), value));
      }
      CHECK(back.diagnostics.size() == d.size());
    }
  }
}

TEST_CASE("DSMC differs from the exact particle dynamics by its measured model error on a moderately dilute bed",
          "[levels][slow]") {
  // Enskog-Boltzmann DSMC assumes molecular chaos and Enskog's chi; at n = 2 (area fraction ~0.1)
  // that costs a few percent, measured at the default scene (docs/dsmc.md, "Against the particle
  // level": `vgas compare data/scenes/default.toml --levels particles,dsmc`, 200 cycles after 50):
  // DSMC / particles - 1 and the error of that ratio (re-measured with T_bed at its bins' centres,
  // docs/validation/2026-12-24-tbed-phases.md). This run (60 cycles, seed 3) must find the same
  // difference within 4 combined errors: a DSMC drifting from its model error fails, in either direction.
  struct Measured {
    const char* name;
    double difference, error;
  };
  const Measured measured[] = {{"P", 0.4118 / 0.4273 - 1, std::hypot(0.0014 / 0.4118, 0.0029 / 0.4273)},
                               {"N_c", 2226.5 / 2241.4 - 1, std::hypot(6.9 / 2226.5, 9.5 / 2241.4)},
                               {"dI", 3.699 / 3.813 - 1, std::hypot(0.0079 / 3.699, 0.016 / 3.813)},
                               {"T_total", 8.953 / 9.256 - 1, std::hypot(0.022 / 8.953, 0.051 / 9.256)},
                               {"T_bed", 6.154 / 6.242 - 1, std::hypot(0.014 / 6.154, 0.033 / 6.242)}};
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
