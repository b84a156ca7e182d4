// The hydro level's memory estimate (hydro/memory_estimate.hpp): not below what a run uses, and
// refused with the figure, naming the key, before anything is allocated.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "hydro/memory_estimate.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

TEST_CASE("hydro: the memory estimate follows the cells and the profiles", "[hydro][unit]") {
  const auto cells = hydro::estimate_memory(default_scene({"hydro.cells=1000000"}, vgas_test::hydro_only()));
  CHECK(cells.largest().key == "hydro.cells");
  CHECK(cells.bytes() > 1e9);
  const auto profiles = hydro::estimate_memory(default_scene({"measure.profiles.bins=100000", "measure.profiles.phase_bins=1000"}, vgas_test::hydro_only()));
  CHECK(profiles.largest().key == "measure.profiles");
  CHECK(hydro::estimate_memory(default_scene({}, vgas_test::hydro_only())).bytes() < 2e6);  // the default scene: under 2 MB
}

TEST_CASE("hydro: a run too large for the machine is refused with the figure", "[hydro][unit]") {
  // No hydro scene within the keys' ranges needs more than ~25 GiB (1e6 cells, or 1e5 bins x 1000
  // phase bins), so the machine is given: 1 GiB.
  const double machine = 1.0 * (1 << 30);
  try {
    hydro::refuse_if_too_large(default_scene({"hydro.cells=1000000"}, vgas_test::hydro_only()), machine);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.file() == "--set");
    CHECK(e.key() == "hydro.cells");
    CHECK_THAT(e.what(), Contains("the hydro level would need about") && Contains("1e+06 cells") &&
                             Contains("this machine has 1 GiB"));
  }
  try {
    hydro::refuse_if_too_large(default_scene({"measure.profiles.bins=100000", "measure.profiles.phase_bins=1000"}, vgas_test::hydro_only()), machine);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == "measure.profiles");
  }
  CHECK_NOTHROW(hydro::refuse_if_too_large(default_scene({}, vgas_test::hydro_only()), machine));
  CHECK_NOTHROW(hydro::refuse_if_too_large(default_scene({"hydro.cells=1000000"}, vgas_test::hydro_only()), 0));  // unknown machine: never refused
}
