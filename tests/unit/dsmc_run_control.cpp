// The DSMC box keeps its own copy of the RunControl (issue 14: it kept a reference, and callers
// pass temporaries such as VibratedBox box(s, RunControl{}, quiet) before calling run(); ASan
// reported a stack-use-after-scope in tests/physics/dsmc_barometric.cpp).
#include <catch2/catch.hpp>

#include <string>

#include "core/io/scene_io.hpp"
#include "dsmc/vibrated_box.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {
// A temporary whose std::function is gone once the box is constructed (with a reference, run()
// called a destroyed function: under ASan an error, without it undefined behaviour).
RunControl cancel_at_once() {
  RunControl c;
  c.cancelled = [] { return true; };
  return c;
}
}  // namespace

TEST_CASE("a VibratedBox honours a RunControl passed as a temporary", "[dsmc][unit]") {
  const Scene s = parse_scene("[run]\ncycles = 1000\ntransient = 0\n", "run-control", {}, vgas_test::dsmc_only());
  Progress quiet;
  dsmc::VibratedBox box(s, cancel_at_once(), quiet);
  const Result r = box.run();
  CHECK_FALSE(r.complete);
  REQUIRE(r.messages.count("stopped") == 1);
  CHECK_THAT(r.messages.at("stopped"), Catch::Contains("cancelled"));
}
