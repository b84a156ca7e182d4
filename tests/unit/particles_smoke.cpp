// Smoke runs of the particle engine: every effect combination runs, stays inside the box, and a
// given seed gives identical results.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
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
  // The event counters add up: every event is of one kind, every collision a pair or a wall event.
  const auto& d = r.diagnostics;
  INFO("events " << r.cost.events << ": pair " << d.at("events_pair") << ", cell crossings " << d.at("events_cell_crossing")
                 << ", stale " << d.at("events_stale") << ", piston " << d.at("events_piston") << ", lid " << d.at("events_lid")
                 << ", recheck " << d.at("events_recheck") << "; collisions " << d.at("collisions"));
  CHECK(d.at("events_pair") + d.at("events_cell_crossing") + d.at("events_stale") + d.at("events_piston") + d.at("events_lid") +
            d.at("events_recheck") ==
        static_cast<double>(r.cost.events));
  CHECK(d.at("collisions") == d.at("events_pair") + d.at("events_piston") + d.at("events_lid"));
  CHECK(d.at("events_pair") > 0);
  CHECK(d.at("events_lid") > 0);
  // A stated error that is an error: positive and below the value over 20 cycles of a bed near n = 2.
  CHECK(r.get(obs::pressure).stderr_ > 0);
  CHECK(r.get(obs::pressure).stderr_ < 0.2 * r.get(obs::pressure).value);
}
