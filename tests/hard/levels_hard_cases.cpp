// The hard cases of data/scenes/hard/ at every level: a run ends (complete, or stopped with a
// message saying why), never hangs, and never reports NaN, negative temperatures or pressures.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "core/stats/measurement_drift.hpp"

using namespace vgas;

namespace {

// Every level on every scene: a run ends (complete, or stopped with a message saying why) within
// its wall-time cap, never hangs, and never reports NaN, negative temperatures or pressures.
void check_hard_cases(const std::vector<std::string>& scenes) {
  for (const std::string& level : compare::level_names())  // every registered level
    for (const std::string& name : scenes) {
      DYNAMIC_SECTION(level << " on " << name) {
        // A wall-time cap turns a hang into a stopped run; the cap itself must be honoured.
        const Scene s = load_scene("data/scenes/hard/" + name + ".toml", {"run.wall_time=10"}, compare::scene_sections());
        Progress quiet;
        const auto start = std::chrono::steady_clock::now();
        Result r;
        try {
          r = compare::solver_for(level)(s, RunControl{}, quiet);
        } catch (const RuntimeFailure& e) {
          // No level fails on these scenes (none did on 2026-12-24): a case a level cannot do ends
          // as a stopped or flagged Result, so a RuntimeFailure here is a finding.
          FAIL_CHECK(level << " on " << name << " failed: " << e.what());
          continue;
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        CHECK(wall < 30);
        if (!r.complete) {
          INFO("stopped without saying why");
          CHECK(r.messages.count("stopped"));
        }
        // An incomplete run may have nothing measured (NaN); a complete one has every value, except
        // the mean lid impulse when nobody reached the lid (0/0).
        if (r.complete)
          for (auto& [k, e] : r.observables) {
            if (k == "dI" && r.get("N_c").value == 0) continue;
            INFO(k << " = " << e.value);
            CHECK(!std::isnan(e.value));
          }
        for (auto name_t : {"T_total", "T_bed", "P"})
          if (r.get(name_t).known()) {
            INFO(name_t);
            CHECK(r.get(name_t).value >= 0);
          }
      }
    }
}

}  // namespace

TEST_CASE("hard cases end cleanly at every level", "[hard][levels][slow]") {
  check_hard_cases({"dense_cluster", "inelastic_collapse", "near_zero_temperature", "extreme_driving"});
}

TEST_CASE("issue 14's hard cases end cleanly at every level", "[hard][levels][slow]") {
  // r = 0.3 at n = 6; n = 20; one disk; 5 Hz (Gamma = 1.02); 0.25 mm at 400 Hz; a 0.5 m gap.
  check_hard_cases({"strong_inelastic_n6", "deep_bed_n20", "single_disk", "slow_drive_5hz", "tiny_stroke_400hz",
                    "tall_gap_0p5m"});
}

TEST_CASE("the continuum level says where it is not valid: one disk", "[hard][levels]") {
  const Scene s = load_scene("data/scenes/hard/single_disk.toml", {"hydro.model=steady"}, compare::scene_sections());
  Progress quiet;
  const Result r = compare::solver_for("hydro")(s, RunControl{}, quiet);
  REQUIRE(r.messages.count("validity"));
  CHECK(r.messages.at("validity").find("not valid") != std::string::npos);
  CHECK(r.diagnostics.at("max_knudsen") > 0.1);
}

TEST_CASE("an elastic bed under a moving piston is flagged by every level, naming the key", "[hard][levels]") {
  // Nothing dissipates: the bed heats without bound, so no level has a steady state to report
  // (before: particles and DSMC said complete, with a P growing tenfold as the run lengthened).
  // Particles and DSMC still run it (exact trajectories have their uses) but flag it incomplete;
  // the continuum level, which solves for the steady state itself, refuses it.
  const std::vector<std::string> elastic{"restitution.law=constant", "restitution.r=1", "gravity.g=0",
                                         "run.cycles=10", "run.batches=5", "run.transient=0"};
  for (const std::string level : {"particles", "dsmc"}) {
    INFO(level);
    Progress quiet;
    const Result r = compare::solver_for(level)(default_scene(elastic, compare::scene_sections()), RunControl{}, quiet);
    CHECK_FALSE(r.complete);
    REQUIRE(r.messages.count("stopped"));
    CHECK(r.messages.at("stopped").find("nothing dissipates") != std::string::npos);
  }
  {
    Progress quiet;
    try {
      compare::solver_for("hydro")(default_scene(elastic, compare::scene_sections()), RunControl{}, quiet);
      FAIL("the continuum level solved an elastic bed under a moving piston");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find("restitution") != std::string::npos);
      CHECK(std::string(e.what()).find("nothing dissipates") != std::string::npos);
    }
  }
  // Any loss makes a steady state possible again: an inelastic lid, or rough disks with |r_t| < 1.
  for (const auto& extra : std::vector<std::vector<std::string>>{{"wall_restitution.law=constant", "wall_restitution.r=0.9"},
                                                                  {"rotation.tangential=0.5"}}) {
    std::vector<std::string> o = elastic;
    o.insert(o.end(), extra.begin(), extra.end());
    Progress quiet;
    const Result r = compare::solver_for("particles")(default_scene(o, compare::scene_sections()), RunControl{}, quiet);
    CHECK(r.complete);
  }
  // And a piston at rest has its equilibrium.
  std::vector<std::string> at_rest = elastic;
  at_rest.push_back("piston.stroke=0");
  Progress quiet;
  CHECK(compare::solver_for("particles")(default_scene(at_rest, compare::scene_sections()), RunControl{}, quiet).complete);
}

TEST_CASE("a measurement that is not yet steady says so, at both counting levels", "[hard][levels]") {
  // The elastic bed heats all through the run: P more than doubles from the first to the second
  // half of 60 cycles. The ledger's drift test must report it (and flags no drift on a steady run).
  const std::vector<std::string> heating{"restitution.law=constant", "restitution.r=1", "gravity.g=0",
                                         "run.cycles=60", "run.batches=20", "run.transient=0"};
  for (const std::string level : {"particles", "dsmc"}) {
    INFO(level);
    Progress quiet;
    const Result r = compare::solver_for(level)(default_scene(heating, compare::scene_sections()), RunControl{}, quiet);
    CHECK(r.diagnostics.at("P_drift_relative") > 0.5);
    CHECK(r.diagnostics.at("P_drift_sigma") > drift_alarm_sigma);
    REQUIRE(r.messages.count("drift"));
    CHECK(r.messages.at("drift").find("run.transient") != std::string::npos);
    const Result steady = compare::solver_for(level)(default_scene({"run.cycles=200", "run.batches=20"}, compare::scene_sections()), RunControl{}, quiet);
    CHECK(std::abs(steady.diagnostics.at("P_drift_sigma")) < drift_alarm_sigma);
    CHECK_FALSE(steady.messages.count("drift"));
  }
}
