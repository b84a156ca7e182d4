// The continuum level's counterpart of the counting levels' drift alarm (issue 14, "no silent
// non-steady states"; particles and DSMC: tests/hard/levels_hard_cases.cpp): a cycle-resolved run
// whose cycle observables still change when its cycles run out says so and is flagged incomplete,
// with finite averages of the last cycle. A tolerance below the integrator's noise (~1e-6 at 20
// cells) can never be met: 100 cycles of 20 cells, ~1 s.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/scene_io.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

TEST_CASE("hydro: a cycle-resolved run that reaches no periodic state says so and is flagged incomplete", "[hydro][hard]") {
  Progress quiet;
  const Result r = hydro::solve(
      default_scene({"hydro.model=cycle", "hydro.cells=20", "hydro.periodic_tolerance=1e-12"}, vgas_test::hydro_only()), RunControl{}, quiet);
  CHECK_FALSE(r.complete);
  REQUIRE(r.messages.count("stopped"));
  CHECK_THAT(r.messages.at("stopped"), Contains("reached no periodic state") && Contains("still change by"));
  for (const auto& [name, e] : r.observables) {
    INFO(name);
    CHECK(std::isfinite(e.value));
  }
  CHECK(r.get("P").value > 0);
  // The same scene at a tolerance it can meet is complete and says nothing of the kind.
  const Result met = hydro::solve(default_scene({"hydro.model=cycle", "hydro.cells=20"}, vgas_test::hydro_only()), RunControl{}, quiet);
  CHECK(met.complete);
  CHECK(met.messages.count("stopped") == 0);
}
