// A scene asking for k snapshots gets k, evenly spread over the measured cycles, at the asked phase.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

TEST_CASE("the asked number of snapshots is taken, evenly spread", "[particles][measure]") {
  for (int cycles : {40, 200, 400}) {
    const Scene s = parse_scene("[grains]\nlayers = 0.5\n[gravity]\ng = 9.8\n[run]\ntransient = 10\n"
                                "[measure]\nsnapshots = { phase = 0.0, count = 4 }\n",
                                "snapshots", {"run.cycles=" + std::to_string(cycles)}, vgas_test::particles_only());
    Progress quiet;
    const Result r = particles::solve(s, RunControl{}, quiet);
    INFO(cycles << " cycles");
    REQUIRE(r.snapshots.size() == 4);
    const double tau = s.period(), spacing = cycles / 4 * tau;
    for (std::size_t k = 0; k < 4; ++k) {
      // Snapshot k lies in measured cycle spacing/2 + k spacing (phase 0 = the start of a cycle).
      CHECK(r.snapshots[k].time == Approx((10 + cycles / 8 + k * (cycles / 4)) * tau).margin(1.01 * tau));
      CHECK(r.snapshots[k].piston_z == Approx(-0.5 * s.piston.stroke).margin(1e-12));
      CHECK(r.snapshots[k].x.size() == static_cast<std::size_t>(s.disk_count()));
    }
    CHECK(r.snapshots[3].time - r.snapshots[0].time == Approx(3 * spacing).margin(2.01 * tau));
  }
}
