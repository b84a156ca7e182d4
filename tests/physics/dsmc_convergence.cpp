// Convergence of the DSMC level as its knobs are refined (issue 4, "Tests"): the lid pressure of
// small vibrated beds as the time step (dsmc.dt_per_collision) and the cell size
// (dsmc.cell_per_mfp) are refined.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

Result run(const std::string& text, const std::vector<std::string>& overrides) {
  Progress quiet;
  return dsmc::solve(parse_scene(text, "convergence", overrides, vgas_test::dsmc_only()), RunControl{}, quiet);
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

TEST_CASE("dsmc: the lid pressure converges as the cells are refined", "[dsmc][physics][slow]") {
  // A gravity-free bed of 4 layers (mean free path ~ 1 mm in the dense parts): rows of up to 8 l
  // (capped at an eighth of the box) against rows of l/3, with rows of l/10 as the reference.
  const std::string text =
      "[box]\nwidth = 0.1\ngap = 0.015\n[grains]\nlayers = 4\n[piston]\nfrequency = 20\n"
      "[restitution]\nlaw = \"constant\"\nr = 0.9\n[run]\ncycles = 100\ntransient = 20\nbatches = 10\n"
      "[dsmc]\nsim_per_real = 8\nmin_per_cell = 5\n";
  const Result coarse_run = run(text, {"dsmc.cell_per_mfp=8"});
  const Result fine_run = run(text, {"dsmc.cell_per_mfp=0.33"});
  const Result reference_run = run(text, {"dsmc.cell_per_mfp=0.1"});
  REQUIRE(coarse_run.diagnostics.at("cell_rows") < fine_run.diagnostics.at("cell_rows"));
  REQUIRE(fine_run.diagnostics.at("cell_rows") < reference_run.diagnostics.at("cell_rows"));
  const Estimate coarse = coarse_run.get(obs::pressure), fine = fine_run.get(obs::pressure),
                 reference = reference_run.get(obs::pressure);
  const double e_coarse = std::abs(coarse.value - reference.value), e_fine = std::abs(fine.value - reference.value);
  const double s_coarse = std::hypot(coarse.stderr_, reference.stderr_);
  INFO("P: " << coarse.value << " +- " << coarse.stderr_ << " (" << coarse_run.diagnostics.at("cell_rows") << " rows), "
             << fine.value << " +- " << fine.stderr_ << " (" << fine_run.diagnostics.at("cell_rows") << " rows), "
             << reference.value << " +- " << reference.stderr_ << " (" << reference_run.diagnostics.at("cell_rows")
             << " rows)");
  CHECK(e_coarse > 4 * s_coarse);
  CHECK(e_coarse - e_fine > 3 * std::hypot(coarse.stderr_, fine.stderr_));
}
