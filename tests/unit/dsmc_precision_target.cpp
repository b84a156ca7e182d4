// The DSMC level refuses a precision target on the clustering contrast on cells wider than the
// measure's columns (dsmc/precision_target.hpp; the measurement behind it: docs/accuracy.md, "Cells
// as narrow as the measure's columns").
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/precision_target.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {
Scene target_scene(std::vector<std::string> overrides) { return default_scene(overrides, vgas_test::dsmc_only()); }
}  // namespace

// Refused before the run on the default 5 columns, naming the key and the remedy; on 20 columns, other
// targets and an untargeted contrast pass.
TEST_CASE("dsmc: a precision target on the clustering contrast is refused on unresolving cells", "[dsmc][unit]") {
  const std::vector<std::string> target = {"run.rel_error=0.02", "run.rel_error_of=[\"P\", \"clustering_contrast\"]"};
  try {
    dsmc::refuse_untrusted_targets(target_scene(target));
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == "run.rel_error_of");
    CHECK(e.file() == "--set");
    CHECK_THAT(e.what(), Contains("allowed on these cells: P, N_c, dI, T_total, piston_force, T_bed, or fixed run.cycles") &&
                             Contains("dsmc.sim_per_real to >= 16"));
  }
  Progress quiet;
  CHECK_THROWS_AS(dsmc::solve(target_scene(target), RunControl{}, quiet), InputError);
  CHECK_NOTHROW(dsmc::refuse_untrusted_targets(target_scene({"run.rel_error=0.02", "run.rel_error_of=[\"P\", \"T_bed\"]"})));
  std::vector<std::string> resolved = target;
  resolved.push_back("dsmc.sim_per_real=16");  // 3200 / (8 * 20): the measure's 20 columns
  CHECK_NOTHROW(dsmc::refuse_untrusted_targets(target_scene(resolved)));
  CHECK_NOTHROW(dsmc::refuse_untrusted_targets(target_scene({"run.rel_error_of=[\"clustering_contrast\"]"})));  // no rel_error
}
