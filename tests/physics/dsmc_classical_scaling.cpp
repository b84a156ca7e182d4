// g = 0 and constant r: V is the only velocity scale, so P ~ V^2, T ~ V^2, N_c ~ V, dI ~ V
// exactly (docs/physics.md §7): a time rescaling of the whole run. The DSMC's cells and
// time step follow the same rescaling (cell sizes from densities, dt from collision times and the
// period), so its exponents must be the classical ones within the statistical errors.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

TEST_CASE("dsmc: without gravity and with constant r the exponents are exactly classical", "[dsmc][physics][slow]") {
  const std::string text =
      "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 1.5\n[piston]\nstroke = 0.025\n"
      "[restitution]\nlaw = \"constant\"\nr = 0.9\n[run]\ncycles = 100\ntransient = 20\nbatches = 10\n"
      "[dsmc]\nsim_per_real = 16\n";
  Progress quiet;
  const Result slow = dsmc::solve(parse_scene(text, "scaling", {"piston.frequency=12"}, vgas_test::dsmc_only()), RunControl{}, quiet);
  const Result fast = dsmc::solve(parse_scene(text, "scaling", {"piston.frequency=24"}, vgas_test::dsmc_only()), RunControl{}, quiet);
  REQUIRE(slow.complete);
  REQUIRE(fast.complete);
  const double ratio_V = fast.scene.piston_speed() / slow.scene.piston_speed();
  struct Expected {
    const char* name;
    double theta;
  };
  for (const Expected e : {Expected{obs::pressure, 2}, Expected{obs::T_total, 2}, Expected{obs::T_bed, 2},
                           Expected{obs::lid_rate, 1}, Expected{obs::lid_impulse, 1}}) {
    const Estimate a = slow.get(e.name), b = fast.get(e.name);
    const double theta = std::log(b.value / a.value) / std::log(ratio_V);
    const double err = std::hypot(a.relative_error(), b.relative_error()) / std::log(ratio_V);
    INFO(e.name << ": theta = " << theta << " +- " << err << " (expected " << e.theta << ")");
    CHECK(std::abs(theta - e.theta) < 4 * err);
    CHECK(err < 0.05);  // the check means something
  }
}
