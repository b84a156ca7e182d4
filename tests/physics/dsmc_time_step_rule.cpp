// The DSMC time step is set by the collisions the level makes (issue 33; docs/dsmc.md, "Time
// step"): each step is dsmc.dt_per_collision over the collision rate per disk the fastest cell
// expects, so the disks of the densest cell (by the weighted density chi is evaluated at) should
// take about dt_per_collision collisions per step. Before 2026-12-23 the step followed an Enskog
// estimate of the densest reach and the densest cell made 16-100 times fewer collisions per step
// than asked (0.0017-0.012 against 0.2). The criterion, from the issue and written before these
// runs: the densest cell's collisions per disk per step, counted apart from the rule, within a
// factor 2 of dt_per_collision, in an elastic gas at rest at area fraction 0.6 and in the paper's
// bed at n = 6, 20 Hz, at the default 0.2 and at 0.5 (with dsmc.steps_per_period = 20, so that the
// period's cap on the step binds less). Where the cap binds the rule asks for fewer collisions per
// step; the check holds where collisions set the step: the rule's own rate times the step, averaged
// over the steps, at least 3/4 of dt_per_collision (a precondition, not the criterion).
#include <catch2/catch.hpp>

#include <numbers>
#include <string>
#include <vector>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

// N = 450 disks, r = 1, no gravity, the piston at rest, nominal area fraction 0.6 in a box 30 d wide
// (tests/levels/levels_equation_of_state.cpp); 1 s to settle, 0.5 s measured.
Scene elastic_box(const std::vector<std::string>& knobs) {
  const double d = 0.002, L = 30 * d, N = 450, nominal = 0.6;
  const double height = N * std::numbers::pi * d * d / 4 / (nominal * L);
  const std::string text = "[box]\nwidth = 0.06\nheight = " + std::to_string(height) +
                           "\n[grains]\ndiameter = 0.002\nmass = 3e-5\nlayers = 15\n[piston]\nstroke = 0\nfrequency = 20\n"
                           "[restitution]\nlaw = \"constant\"\nr = 1\n[initial]\nregion = \"box\"\n"
                           "[run]\ncycles = 10\ntransient = 20\nbatches = 2\n";
  return parse_scene(text, "elastic box", knobs, vgas_test::dsmc_only());
}

// data/scenes/fig2b.toml at n = 6, 20 Hz: 10 cycles to settle, 10 measured.
Scene dense_bed(const std::vector<std::string>& knobs) {
  std::vector<std::string> all{"grains.layers=6", "piston.frequency=20", "run.transient=10", "run.cycles=10", "run.batches=2"};
  all.insert(all.end(), knobs.begin(), knobs.end());
  return load_scene(std::string(VGAS_SOURCE_DIR) + "/data/scenes/fig2b.toml", all, vgas_test::dsmc_only());
}

void check_rule(const Scene& s, double target) {
  Progress quiet;
  const Result r = dsmc::solve(s, RunControl{}, quiet);
  REQUIRE(r.complete);
  const double densest = r.diagnostics.at("densest_cell_collisions_per_disk_per_step");
  INFO("dt_per_collision " << target << ": densest cell " << densest << " collisions per disk per step, rule "
                           << r.diagnostics.at("dt_over_collision_time") << ", " << r.diagnostics.at("steps_per_cycle")
                           << " steps per cycle, steps at the shortest allowed " << r.diagnostics.at("steps_cap_hits"));
  REQUIRE(r.diagnostics.at("dt_over_collision_time") >= 0.75 * target);
  CHECK(densest >= 0.5 * target);
  CHECK(densest <= 2.0 * target);
}

}  // namespace

TEST_CASE("dsmc: the densest cell's disks collide about dt_per_collision times per step", "[dsmc][physics]") {
  SECTION("elastic gas at rest, area fraction 0.6, the default 0.2") { check_rule(elastic_box({}), 0.2); }
  SECTION("the paper's bed at n = 6, 20 Hz, the default 0.2") { check_rule(dense_bed({}), 0.2); }
  const std::vector<std::string> coarse{"dsmc.dt_per_collision=0.5", "dsmc.steps_per_period=20"};
  SECTION("elastic gas at rest, area fraction 0.6, 0.5") { check_rule(elastic_box(coarse), 0.5); }
  SECTION("the paper's bed at n = 6, 20 Hz, 0.5") { check_rule(dense_bed(coarse), 0.5); }
}
