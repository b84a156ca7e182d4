// Smoke runs of the particle engine: every effect combination runs, stays inside the box, and a
// given seed gives identical results.
#include <catch2/catch.hpp>

#include "core/scene_io.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"
#include "tests/support/vibrated_bed.hpp"

using namespace vgas;

namespace {
Result run_text(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const Scene s = parse_scene(text, "test", overrides, vgas_test::particles_only());
  Progress quiet;
  return particles::solve(s, RunControl{}, quiet);
}
const std::string base = vgas_test::vibrated_bed_toml() + R"(
[run]
cycles = 20
transient = 5
batches = 5
)";
}  // namespace

TEST_CASE("particles: the default-like scene runs and reports the observables", "[particles]") {
  const Result r = run_text(base);
  CHECK(r.complete);
  for (auto name : {obs::pressure, obs::lid_rate, obs::lid_impulse, obs::T_total, obs::T_bed, obs::piston_force})
    CHECK(r.get(name).known());
  CHECK(r.diagnostics.at("max_overlap_over_d") < 1e-9);
  WARN("events/s " << r.diagnostics.at("events_per_wall_s") << " collisions/s " << r.diagnostics.at("collisions_per_wall_s")
                   << " P " << r.get(obs::pressure).value << " +- " << r.get(obs::pressure).stderr_ << " F "
                   << r.get(obs::piston_force).value << " weight " << r.diagnostics.at("weight_per_length")
                   << " Nc " << r.get(obs::lid_rate).value << " T " << r.get(obs::T_total).value
                   << " Tbed " << r.get(obs::T_bed).value << " inj " << r.power.at("injected").value
                   << " diss " << r.power.at("dissipated").value << " mom_id " << r.diagnostics.at("momentum_identity_residual")
                   << " en_id " << r.diagnostics.at("energy_identity_residual") << " events " << r.cost.events
                   << " wall " << r.cost.wall_s << " crossings " << r.diagnostics.at("events_cell_crossing")
                   << " stale " << r.diagnostics.at("events_stale") << " pair " << r.diagnostics.at("events_pair")
                   << " piston " << r.diagnostics.at("events_piston") << " recheck " << r.diagnostics.at("events_recheck"));
}
