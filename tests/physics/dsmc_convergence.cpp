// Convergence of the DSMC level as its knobs are refined (issue 4, "Tests"): the time step
// (dsmc.dt_per_collision) on a small vibrated bed. (The cell size showed no effect above the
// statistical error in the cases tried, see docs/dsmc.md, so there is no cell-size test here.)
#include <catch2/catch.hpp>

#include <cmath>

#include "core/scene_io.hpp"
#include "dsmc/solve.hpp"

using namespace vgas;

namespace {

Result run(const std::string& text, const std::vector<std::string>& overrides) {
  Progress quiet;
  return dsmc::solve(parse_scene(text, "convergence", overrides), RunControl{}, quiet);
}

}  // namespace

TEST_CASE("dsmc: the lid pressure converges as the time step is refined", "[dsmc][physics][slow]") {
  const std::string text =
      "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 3\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n"
      "[restitution]\nlaw = \"constant\"\nr = 0.9\n[run]\ncycles = 60\ntransient = 20\nbatches = 10\n"
      "[dsmc]\nsim_per_real = 8\nsteps_per_period = 10\n";
  const Estimate coarse = run(text, {"dsmc.dt_per_collision=3.2"}).get(obs::pressure);
  const Estimate medium = run(text, {"dsmc.dt_per_collision=0.8"}).get(obs::pressure);
  const Estimate fine = run(text, {"dsmc.dt_per_collision=0.1"}).get(obs::pressure);
  const double e_coarse = std::abs(coarse.value - fine.value), e_medium = std::abs(medium.value - fine.value);
  const double s_coarse = std::hypot(coarse.stderr_, fine.stderr_), s_medium = std::hypot(medium.stderr_, fine.stderr_);
  INFO("P: " << coarse.value << " +- " << coarse.stderr_ << " (dt = 3.2 tau), " << medium.value << " +- "
             << medium.stderr_ << " (0.8 tau), " << fine.value << " +- " << fine.stderr_ << " (0.1 tau)");
  CHECK(e_coarse > 4 * s_coarse);                         // the coarse step is measurably wrong
  CHECK(e_coarse - e_medium > 3 * std::hypot(s_coarse, s_medium));  // and refining it reduces the error
}
