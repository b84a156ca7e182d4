// The DSMC level's memory estimate (dsmc/memory_estimate.hpp): refused with the figure, naming the
// key, before anything is allocated.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/memory_estimate.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

TEST_CASE("dsmc: the memory estimate follows the simulated disks and the cell columns", "[dsmc][unit]") {
  const auto disks = dsmc::estimate_memory(default_scene({"dsmc.sim_per_real=100"}, vgas_test::dsmc_only()));
  REQUIRE(disks.terms.front().key == "dsmc.sim_per_real");
  CHECK(disks.terms.front().bytes == Approx(100 * 200 * 128.0));  // 128 B per simulated disk
  // The default scene: the T_bed grid (30 z x 17 phase sets x 4 doubles x 201 blocks: 200 cycles, 3.3 MB) and ~1 MB more.
  const auto plain = dsmc::estimate_memory(default_scene({}, vgas_test::dsmc_only()));
  CHECK(plain.largest().key == "run.cycles");
  CHECK(plain.largest().bytes == Approx(30 * 17 * 4 * 201 * 8.0));
  CHECK(plain.bytes() < plain.largest().bytes + 1e6);
  const auto columns = dsmc::estimate_memory(default_scene({"box.width=0.0061", "dsmc.cells_x=100000"}, vgas_test::dsmc_only()));
  CHECK(columns.largest().key == "dsmc.cells_x");
  CHECK(columns.bytes() > 40e9);  // 1e5 columns, each listing the 65575 within one diameter
}

TEST_CASE("dsmc: a run too large for the machine is refused with the figure", "[dsmc][unit]") {
  Progress quiet;
  // Profiles of 1e5 bins in 1000 phase bins over 1000 cycles: ~1.5 TiB of batch sums.
  const Scene profiles = default_scene({"measure.profiles.bins=100000", "measure.profiles.phase_bins=1000", "run.cycles=1000"}, vgas_test::dsmc_only());
  REQUIRE(physical_memory_bytes() > 0);
  REQUIRE(physical_memory_bytes() < 1e12);
  try {
    dsmc::solve(profiles, RunControl{}, quiet);
    FAIL("ran");
  } catch (const InputError& e) {
    CHECK(e.file() == "--set");
    CHECK(e.key() == "measure.profiles");
    CHECK_THAT(e.what(), Contains("the DSMC level would need about") && Contains("TiB") && Contains("this machine has"));
  }
  // 1e5 cell columns 3 diameters wide (~49 GiB of neighbour lists) on a 16 GiB machine.
  const Scene columns = default_scene({"box.width=0.0061", "dsmc.cells_x=100000"}, vgas_test::dsmc_only());
  try {
    dsmc::refuse_if_too_large(columns, 16.0 * (1 << 30));
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == "dsmc.cells_x");
    CHECK_THAT(e.what(), Contains("cell columns") && Contains("this machine has 16 GiB"));
  }
  CHECK_NOTHROW(dsmc::refuse_if_too_large(default_scene({}, vgas_test::dsmc_only()), 16.0 * (1 << 30)));
}
