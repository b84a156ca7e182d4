// The particle level's memory estimate (particles/memory_estimate.hpp): not below what a run
// measures, and the refusals of grids and beds that cannot fit, before anything is allocated.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "particles/memory_estimate.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {
void check_estimate_covers_runs(const char* structure) {
  for (const char* layers : {"grains.layers=0.5", "grains.layers=2", "grains.layers=8"}) {
    INFO(layers << ", " << structure);
    const Scene s = default_scene({layers, structure, "run.cycles=2", "run.transient=0", "run.batches=2"}, vgas_test::particles_only());
    Progress quiet;
    const Result r = particles::solve(s, RunControl{}, quiet);
    const double used = r.diagnostics.at("bytes_per_disk") * s.disk_count();
    const double estimated = particles::estimate_memory(s).bytes();
    CHECK(estimated >= used);
    CHECK(estimated <= 4 * used + 1e5);  // an estimate, not a bound too loose to mean anything
  }
}
}  // namespace

TEST_CASE("the memory estimate is not below what a run uses", "[particles][unit]") {
  check_estimate_covers_runs("particles.neighbours=cells");
}

// [lists]: the list engines, built only with VGAS_NEIGHBOUR_LISTS=ON (else listed by ctest as not run).
TEST_CASE("the memory estimate is not below what a run with neighbour lists uses", "[particles][unit][lists]") {
  check_estimate_covers_runs("particles.neighbours=lists");
}

TEST_CASE("a grid or a bed too large for the machine is refused with the figure", "[particles][unit]") {
  Progress quiet;
  // 1e7 m wide: about 1e10 cells, more than an int can number (it ended in std::bad_alloc).
  const Scene wide = default_scene({"box.width=1e7", "grains.layers=1e-6"}, vgas_test::particles_only());
  try {
    particles::solve(wide, RunControl{}, quiet);
    FAIL("ran");
  } catch (const InputError& e) {
    CHECK(e.file() == "--set");
    CHECK(e.key() == "box.width");
    CHECK_THAT(e.what(), Contains("1e+10 cells"));
  }
  // 5e8 disks at 256 B each: more than any test machine's memory.
  const Scene deep = default_scene({"box.width=100", "grains.layers=1e4"}, vgas_test::particles_only());
  REQUIRE(physical_memory_bytes() > 0);
  REQUIRE(physical_memory_bytes() < 100e9);
  try {
    particles::solve(deep, RunControl{}, quiet);
    FAIL("ran");
  } catch (const InputError& e) {
    CHECK(e.key() == "grains.layers");
    CHECK_THAT(e.what(), Contains("GiB") && Contains("this machine has"));
  }
}
