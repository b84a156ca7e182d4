// The DSMC level through its entry point: balances in steady runs, exact bookkeeping, nobody outside
// the box, the optional measurements, and reproducibility (same seed -> same result, any threads).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

Result run(const std::string& toml, int threads = 1) {
  const Scene s = parse_scene(toml, "test", {}, vgas_test::dsmc_only());
  Progress quiet;
  RunControl control;
  control.threads = threads;
  return dsmc::solve(s, control, quiet);
}

const char* vibrated_rv =
    "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 2\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n"
    "[restitution]\nlaw = \"velocity-dependent\"\n[run]\ncycles = 60\ntransient = 20\nbatches = 10\nseed = 3\n";

void check_balances(const Result& r) {
  const auto& dg = r.diagnostics;
  INFO("momentum imbalance " << dg.at("momentum_imbalance") << " +- " << dg.at("momentum_imbalance_stderr")
                             << ", energy imbalance " << dg.at("energy_imbalance") << " +- "
                             << dg.at("energy_imbalance_stderr"));
  // Statistical balances (docs/physics.md §3): F_piston = P + N m g / L, injected = dissipated,
  // within 4 of the sides' combined errors (core/run/balance.hpp: an upper bound of the imbalance's).
  CHECK(std::abs(dg.at("momentum_imbalance")) < 4 * dg.at("momentum_imbalance_stderr"));
  CHECK(std::abs(dg.at("energy_imbalance")) < 4 * dg.at("energy_imbalance_stderr"));
  // Exact bookkeeping: per cycle, the changes of stored momentum and energy equal what the walls,
  // gravity and collisions put in, to round-off.
  CHECK(std::abs(dg.at("momentum_identity_residual")) < 1e-9);
  CHECK(std::abs(dg.at("energy_identity_residual")) < 1e-9);
  CHECK(dg.at("max_outside_over_d") < 1e-9);
  CHECK(dg.at("majorant_violations") <= 1e-4 * dg.at("candidates"));
  const double F = r.get(obs::piston_force).value, P = r.get(obs::pressure).value;
  CHECK(F == Approx(P + dg.at("weight_per_length")).epsilon(5 * r.get(obs::piston_force).relative_error() + 1e-3));
  CHECK(r.get(obs::lid_impulse).value * r.get(obs::lid_rate).value / r.scene.box.width == Approx(P).epsilon(1e-9));
}

}  // namespace

TEST_CASE("dsmc: steady vibrated box with r(v) and gravity balances momentum and energy", "[dsmc][levels]") {
  const Result r = run(vibrated_rv);
  REQUIRE(r.complete);
  CHECK(r.level == "dsmc");
  check_balances(r);
  for (auto name : {obs::pressure, obs::lid_rate, obs::lid_impulse, obs::T_total, obs::T_bed, obs::piston_force}) {
    INFO(name);
    CHECK(r.get(name).known());
    CHECK(r.get(name).stderr_ > 0);
    CHECK(r.get(name).relative_error() < 0.1);
  }
  CHECK(r.power.at(power::dissipated).value ==
        Approx(r.power.at(power::disks).value + r.power.at(power::lid).value + r.power.at(power::piston).value));
  CHECK(r.diagnostics.at("steps") == r.cost.steps);
  CHECK(r.diagnostics.at("collisions_per_step") > 0);
  CHECK(r.diagnostics.at("candidates_per_step") >= r.diagnostics.at("collisions_per_step"));
  CHECK(r.diagnostics.at("majorant_refreshes") == r.diagnostics.at("steps"));
  CHECK(r.diagnostics.at("mean_cells") >= 1);
  CHECK(r.diagnostics.at("time_step") <= r.scene.period() / dsmc::settings(r.scene).steps_per_period * (1 + 1e-9));
  CHECK(r.profiles.empty());  // not asked for
  CHECK(r.snapshots.empty());
  // No horizontal drift: the initial x-momentum is zero and smooth walls and pair collisions keep it
  // (a drift drawn at the start rode along and put each seed's T_bed off by its own ~1%,
  // docs/accuracy.md). Round-off only, against the initial speed scale V/2 ~ 0.1 m/s.
  CHECK(std::abs(r.diagnostics.at("centre_of_mass_vx")) < 1e-12);
}

TEST_CASE("dsmc: rough disks, constant r, sine piston, with every optional measurement", "[dsmc][levels]") {
  const Result r = run(
      "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 1\n[piston]\nfrequency = 25\nwaveform = \"sine\"\n"
      "[gravity]\ng = 9.8\n[restitution]\nlaw = \"constant\"\nr = 0.9\n[rotation]\ntangential = 0.3\ninertia = 0.5\n"
      "[run]\ncycles = 40\ntransient = 10\nbatches = 10\n[dsmc]\nsim_per_real = 16\n"
      "[measure]\nprofiles = { bins = 20, phase_bins = 4 }\nsnapshots = { phase = 0.25, count = 3 }\n"
      "time_series = { interval = 0.01 }\nclustering = true\n");
  REQUIRE(r.complete);
  check_balances(r);
  REQUIRE(r.profiles.size() == 5);
  CHECK(r.profiles[0].z.size() == 20);
  // The density profile integrates to N / L.
  double column = 0;
  const double dz = r.profiles[0].z[1] - r.profiles[0].z[0];
  for (double n : r.profiles[0].field.at("n")) column += std::isfinite(n) ? n * dz : 0.0;
  CHECK(column == Approx(r.scene.disk_count() / r.scene.box.width).epsilon(1e-6));
  REQUIRE(r.snapshots.size() == 3);
  for (const auto& s : r.snapshots) {
    CHECK(std::abs(s.phase - 0.25) <= 0.5 / r.diagnostics.at("steps_per_cycle") + 1e-9);
    CHECK(s.x.size() == static_cast<std::size_t>(r.diagnostics.at("sim_disks")));
  }
  CHECK(r.time_series.t.size() >= 45);
  CHECK(r.time_series.value.at("T_total").size() == r.time_series.t.size());
  CHECK(r.get("clustering_contrast").known());
  CHECK(r.diagnostics.at("cell_columns") > 1);  // clustering asks for horizontal structure: 2D cells
}

TEST_CASE("dsmc: same seed gives the same result whatever the thread count and another seed differs", "[dsmc][levels]") {
  const std::string short_run =
      "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 2\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n"
      "[run]\ncycles = 6\ntransient = 2\nbatches = 3\nseed = 5\n";
  const Result a = run(short_run, 1), b = run(short_run, 1), c = run(short_run, 2);
  for (auto name : {obs::pressure, obs::lid_rate, obs::T_total, obs::piston_force}) {
    CHECK(a.get(name).value == b.get(name).value);
    CHECK(a.get(name).value == c.get(name).value);
  }
  CHECK(a.diagnostics.at("collisions") == c.diagnostics.at("collisions"));
  const Result d = run(short_run + "", 1);
  const Scene other = parse_scene(short_run, "test", {"run.seed=6"}, vgas_test::dsmc_only());
  Progress quiet;
  const Result e = dsmc::solve(other, RunControl{}, quiet);
  CHECK(e.get(obs::pressure).value != a.get(obs::pressure).value);
  CHECK(d.get(obs::pressure).value == a.get(obs::pressure).value);
}

TEST_CASE("dsmc: wall-time limit stops a run flagged incomplete with the reason", "[dsmc][levels]") {
  const Scene s = parse_scene(vibrated_rv, "test", {"run.cycles=100000", "run.wall_time=0.3"}, vgas_test::dsmc_only());
  Progress quiet;
  const Result r = dsmc::solve(s, RunControl{}, quiet);
  CHECK_FALSE(r.complete);
  CHECK(r.messages.count("stopped") == 1);
}

TEST_CASE("dsmc: knobs it cannot honour are input errors naming the key", "[dsmc][levels]") {
  const Scene s = parse_scene(vibrated_rv, "test", {"dsmc.sim_per_real=1e6"}, vgas_test::dsmc_only());
  Progress quiet;
  try {
    dsmc::solve(s, RunControl{}, quiet);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.key() == "dsmc.sim_per_real");
    CHECK(std::string(e.what()).find("allowed") != std::string::npos);
  }
}
