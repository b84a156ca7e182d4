// Hard cases for the DSMC level (data/scenes/hard): a bed cooling to T -> 0 on a resting piston,
// and strong inelasticity without gravity. Point disks have no hard core, so such beds collapse
// onto the wall; the run must still finish, keep its bookkeeping exact, keep every disk inside the
// box (solve throws otherwise) and say what it did (wall rides, capped time steps).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {
Result run_hard(const std::string& file, const std::vector<std::string>& overrides) {
  const Scene s = load_scene(std::string(VGAS_SOURCE_DIR) + "/data/scenes/hard/" + file, overrides, vgas_test::dsmc_only());
  Progress quiet;
  return dsmc::solve(s, RunControl{}, quiet);
}
void check_bookkeeping(const Result& r) {
  CHECK(std::abs(r.diagnostics.at("energy_identity_residual")) < 1e-9);
  CHECK(std::abs(r.diagnostics.at("momentum_identity_residual")) < 1e-9);
  CHECK(r.diagnostics.at("max_outside_over_d") < 1e-9);
  CHECK(r.diagnostics.at("majorant_violations") <= 1e-4 * r.diagnostics.at("candidates"));
}
}  // namespace

TEST_CASE("dsmc hard: a bed cooling onto a resting piston (T -> 0)", "[dsmc][hard]") {
  // Eight cycles: the bed reaches the Zeno cascade on the piston from the fifth or so (598 rides in
  // 6 cycles, 3370 in 10; 2026-12-23). Until then, one sweep direction of the collision step
  // pumped heat away from the piston and the cascade began in the first cycles.
  const Result r = run_hard("near_zero_temperature.toml", {"run.cycles=8", "run.batches=4"});
  REQUIRE(r.complete);
  check_bookkeeping(r);
  CHECK(r.diagnostics.at("wall_rides") > 0);  // the Zeno cascade on the piston is ended, and counted
  CHECK(r.get(obs::T_bed).known());
  CHECK(r.power.at(power::injected).value == 0.0);
}

TEST_CASE("dsmc hard: strong inelasticity (r = 0.5) without gravity", "[dsmc][hard]") {
  const Result r = run_hard("inelastic_collapse.toml", {"run.cycles=3", "run.transient=1", "run.batches=3"});
  REQUIRE(r.complete);
  check_bookkeeping(r);
  CHECK(r.get(obs::T_total).known());
}
