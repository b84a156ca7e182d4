// The DSMC cell columns (dsmc/cell_columns.hpp): the automatic choice, the refusal (before a run) of
// a count that leaves too few rows (it put P 75% high, docs/accuracy.md "The DSMC cell geometry"), and that the
// dynamics follows the geometry, not the clustering flag that chooses it.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/cell_columns.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {
Scene scene(std::vector<std::string> overrides) { return default_scene(overrides, vgas_test::dsmc_only()); }
}  // namespace

TEST_CASE("dsmc: cell columns follow the scene, and say why", "[dsmc][unit]") {
  // Default scene: N = 200, 800 simulated disks, L = 100 d, clustering on.
  const dsmc::CellColumns automatic = dsmc::cell_columns(scene({}));
  CHECK(automatic.count == 5);  // min(L / 5d = 20, 800 / (8 * 20) = 5)
  CHECK_THAT(automatic.why, Contains("measure.clustering") && Contains("= 5"));
  CHECK(dsmc::cell_columns(scene({"dsmc.min_per_cell=10"})).count == 10);
  CHECK(dsmc::cell_columns(scene({"dsmc.sim_per_real=64"})).count == 20);  // the width decides
  const dsmc::CellColumns rows = dsmc::cell_columns(scene({"measure.clustering=false"}));
  CHECK(rows.count == 1);
  CHECK_THAT(rows.why, Contains("1D"));
  CHECK(dsmc::cell_columns(scene({"measure.clustering=false", "dsmc.cells_x=3"})).count == 3);
  CHECK(dsmc::most_columns(dsmc::settings(scene({})), 200) == 5);
}

TEST_CASE("dsmc: a column count that leaves fewer than 8 rows is refused before a run, naming the key and the limit",
          "[dsmc][unit]") {
  CHECK_NOTHROW(dsmc::refuse_too_few_rows(scene({"dsmc.cells_x=5"})));
  const Scene twenty = scene({"dsmc.cells_x=20"});  // read: a stored result with it stays readable
  try {
    dsmc::refuse_too_few_rows(twenty);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == "dsmc.cells_x");
    CHECK(e.file() == "--set");
    CHECK_THAT(e.what(), Contains("cells_x <= N_sim / (8 min_per_cell) = 5") && Contains("800 simulated disks"));
  }
  Progress quiet;
  CHECK_THROWS_AS(dsmc::solve(twenty, RunControl{}, quiet), InputError);  // before anything runs
  // More simulated disks or fewer per cell allow more columns.
  CHECK_NOTHROW(dsmc::refuse_too_few_rows(scene({"dsmc.cells_x=20", "dsmc.min_per_cell=5"})));
  CHECK_NOTHROW(dsmc::refuse_too_few_rows(scene({"dsmc.cells_x=20", "dsmc.sim_per_real=16"})));
  const std::string file = R"(
[grains]
layers = 2
[dsmc]
cells_x = 40
)";
  try {
    dsmc::refuse_too_few_rows(parse_scene(file, "columns.toml", {}, vgas_test::dsmc_only()));
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.file() == "columns.toml");
    CHECK(e.key() == "dsmc.cells_x");
  }
}

TEST_CASE("dsmc: the dynamics follows the cell geometry, not the clustering flag that chose it", "[dsmc][unit]") {
  Progress quiet;
  const std::vector<std::string> short_run = {"run.cycles=8", "run.batches=4", "run.transient=2", "measure.profiles=false"};
  auto P = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), short_run.begin(), short_run.end());
    return dsmc::solve(scene(extra), RunControl{}, quiet).observables.at("P").value;
  };
  const double automatic = P({});                                                  // clustering on: 5 columns
  CHECK(P({"dsmc.cells_x=5"}) == automatic);                                       // the same cells
  CHECK(P({"dsmc.cells_x=5", "measure.clustering=false"}) == automatic);           // measuring it changes nothing
  CHECK(P({"measure.clustering=false"}) != automatic);                             // 1D rows: other dynamics
}

// Cells wider than the clustering measure's columns (docs/accuracy.md, "The clustering contrast: where
// its slow correlations come from"): the result says so, with the settings that resolve the measure.
// Default scene: N = 200, L = 100 d, the measure's 20 columns of 5 d.
TEST_CASE("dsmc: cells wider than the clustering measure's columns are said in the result", "[dsmc][unit]") {
  const std::vector<std::string> one_column = {"dsmc.sim_per_real=1"};  // 200 / (8 * 20) = 1 column
  REQUIRE(dsmc::cell_columns(scene(one_column)).count == 1);
  const std::string one = dsmc::unresolved_contrast_warning(scene(one_column));
  CHECK_THAT(one, Contains("1 DSMC cell column (") && Contains("diffusing disks") &&
                      Contains("dsmc.sim_per_real to >= 16"));  // 20 * 8 * 20 / 200
  CHECK_THAT(one, !Contains("min_per_cell to"));                // 200 / (8 * 20) < 2, below its range
  const std::string five = dsmc::unresolved_contrast_warning(scene({}));  // 800 / (8 * 20) = 5 columns
  CHECK_THAT(five, Contains("5 DSMC cell columns") && Contains("20 d wide") && Contains("20 columns of 5 d") &&
                       Contains("no restoring force") && Contains("biased") && Contains("dsmc.sim_per_real to >= 16") &&
                       Contains("dsmc.min_per_cell to <= 5"));
  CHECK(dsmc::unresolved_contrast_warning(scene({"dsmc.sim_per_real=16"})).empty());  // 20 columns
  CHECK(dsmc::unresolved_contrast_warning(scene({"measure.clustering=false"})).empty());
  const std::string pinned = dsmc::unresolved_contrast_warning(scene({"dsmc.sim_per_real=16", "dsmc.cells_x=1"}));
  CHECK_THAT(pinned, Contains("dsmc.cells_x = 1") && Contains("set dsmc.cells_x = 20 (or 0, automatic)"));
  CHECK_THAT(pinned, !Contains("sim_per_real"));
  // A box of 8 d: the measure's 4 columns are 2 d wide; the automatic cells follow them where the
  // rows allow (8 disks, 32 simulated: one column), so more simulated disks resolve it.
  CHECK_THAT(dsmc::unresolved_contrast_warning(scene({"box.width=0.016", "grains.layers=1"})),
             Contains("4 columns of 2 d") && Contains("dsmc.sim_per_real to >= 80") && !Contains("cells_x ="));
  CHECK(dsmc::cell_columns(scene({"box.width=0.016", "grains.layers=1", "dsmc.sim_per_real=80"})).count == 4);
  Progress quiet;
  const Result r = dsmc::solve(scene({"dsmc.sim_per_real=1", "run.cycles=4", "run.batches=2", "run.transient=1"}),
                               RunControl{}, quiet);
  REQUIRE(r.messages.count("clustering"));
  CHECK_THAT(r.messages.at("clustering"), Contains("diffusing disks"));
  CHECK_FALSE(dsmc::solve(scene({"dsmc.sim_per_real=16", "run.cycles=4", "run.batches=2", "run.transient=1"}), RunControl{}, quiet)
                  .messages.count("clustering"));
}
