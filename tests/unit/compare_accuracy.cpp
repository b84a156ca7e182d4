// `vgas accuracy`'s parts (issue 13): the knob ladders, the --observables list, and the error
// analysis on synthetic results whose errors and order are known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "compare/accuracy_budget.hpp"
#include "compare/accuracy_knobs.hpp"
#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/cell_columns.hpp"

using namespace vgas;
using namespace vgas::compare;

namespace {

Result with_P(double value, double stderr_) {
  Result r;
  r.observables["P"] = Estimate{value, stderr_};
  return r;
}

// The default scene (N = 200, 800 simulated disks, L = 100 d, clustering on: 5 columns) with overrides.
Scene scene(std::vector<std::string> overrides) { return default_scene(overrides, compare::scene_sections()); }

Knob dsmc_knob(const Scene& s, const std::string& key) {
  for (auto& k : accuracy_knobs("dsmc", s))
    if (k.key == key) return k;
  FAIL("no DSMC knob " << key);
  return {};
}

using Values = std::vector<std::string>;

}  // namespace

TEST_CASE("accuracy knobs: every level's ladder runs coarse to fine through the scene's setting", "[compare][unit]") {
  const Scene s = parse_scene("[run]\ncycles = 200\ntransient = 50\n", "knobs", {}, compare::scene_sections());
  for (const std::string level : {"particles", "dsmc", "hydro"}) {
    const auto knobs = accuracy_knobs(level, s);
    REQUIRE(!knobs.empty());
    for (auto& k : knobs) {
      INFO(level << " " << k.key);
      CHECK(std::count(k.values.begin(), k.values.end(), k.scene_value) == 1);
      CHECK(k.values.size() >= 2);
    }
  }
  auto keys = [&](const std::string& level) {
    std::vector<std::string> out;
    for (auto& k : accuracy_knobs(level, s)) out.push_back(k.key);
    return out;
  };
  CHECK(keys("particles") == std::vector<std::string>{"run.cycles", "run.transient"});
  CHECK(keys("dsmc") == std::vector<std::string>{"dsmc.sim_per_real", "dsmc.cell_per_mfp", "dsmc.min_per_cell", "dsmc.cells_x",
                                                 "dsmc.dt_per_collision", "dsmc.steps_per_period", "run.cycles", "run.transient"});
  CHECK(keys("hydro") == std::vector<std::string>{"hydro.cells", "hydro.time_tolerance", "hydro.periodic_tolerance", "hydro.model"});
  // Coarse to fine: cycles grow, the DSMC time step shrinks.
  const auto particles = accuracy_knobs("particles", s);
  CHECK(particles[0].values.front() == "25");
  CHECK(particles[0].values.back() == "400");
  const Knob dt = dsmc_knob(s, "dsmc.dt_per_collision");
  CHECK(std::stod(dt.values.front()) > std::stod(dt.values.back()));
  CHECK(dt.order == 1.8);  // measured: docs/accuracy.md, "The DSMC time step"
  CHECK(dt.held.empty());
  CHECK_THROWS_AS(accuracy_knobs("nonsense", s), InputError);
}

TEST_CASE("accuracy knobs: the DSMC min_per_cell ladder holds the scene's cell columns and keeps 8 rows", "[compare][unit]") {
  // Default scene: 5 automatic columns, held; min_per_cell 80 and 40 allow at most 1 and 2 columns
  // of 8 rows (N_sim / (8 min_per_cell)), so with 5 columns held those rungs are dropped.
  const Knob automatic = dsmc_knob(scene({}), "dsmc.min_per_cell");
  CHECK(automatic.held == Values{"dsmc.cells_x=5"});
  CHECK(automatic.values == Values{"20", "10"});
  CHECK(automatic.scene_value == "20");
  CHECK(automatic.kind == KnobKind::discretisation);
  // Held at the scene's own rung, the columns are the scene's: its run is the shared default run.
  CHECK(dsmc::cell_columns(scene({"dsmc.cells_x=5"})).count == dsmc::cell_columns(scene({})).count);
  // Other scenes: the count the scene resolves to, explicit or automatic.
  const Knob ten = dsmc_knob(scene({"dsmc.min_per_cell=10"}), "dsmc.min_per_cell");
  CHECK(ten.held == Values{"dsmc.cells_x=10"});
  CHECK(ten.values == Values{"10", "5"});
  const Knob three = dsmc_knob(scene({"dsmc.cells_x=3"}), "dsmc.min_per_cell");
  CHECK(three.held == Values{"dsmc.cells_x=3"});
  CHECK(three.values == Values{"20", "10"});  // 40 allows at most 2 columns
  const Knob dense = dsmc_knob(scene({"dsmc.sim_per_real=16"}), "dsmc.min_per_cell");  // 3200 simulated disks, 20 columns
  CHECK(dense.held == Values{"dsmc.cells_x=20"});
  CHECK(dense.values == Values{"20", "10"});
  // One column: nothing follows min_per_cell, nothing is held, no rung is dropped.
  for (const Scene& rows : {scene({"measure.clustering=false"}), scene({"dsmc.cells_x=1"})}) {
    const Knob k = dsmc_knob(rows, "dsmc.min_per_cell");
    CHECK(k.held.empty());
    CHECK(k.values == Values{"80", "40", "20", "10"});
  }
}

TEST_CASE("accuracy knobs: the DSMC cells_x ladder runs from 1 column to the most that keep 8 rows", "[compare][unit]") {
  const Knob automatic = dsmc_knob(scene({}), "dsmc.cells_x");
  CHECK(automatic.values == Values{"1", "2", "5"});
  CHECK(automatic.scene_value == "5");  // the scene's cells_x is 0 (automatic): its rung is the count it resolves to
  CHECK(automatic.kind == KnobKind::discretisation);
  CHECK_FALSE(automatic.order);
  CHECK(automatic.held.empty());
  // The most columns follow min_per_cell (N_sim / (8 min_per_cell)), and so may the scene's count.
  CHECK(dsmc_knob(scene({"dsmc.min_per_cell=10"}), "dsmc.cells_x").values == Values{"1", "2", "10"});
  CHECK(dsmc_knob(scene({"dsmc.min_per_cell=5"}), "dsmc.cells_x").values == Values{"1", "2", "20"});
  const Knob two = dsmc_knob(scene({"dsmc.min_per_cell=40"}), "dsmc.cells_x");
  CHECK(two.values == Values{"1", "2"});
  CHECK(two.scene_value == "2");
  // Four rungs when the scene's count is neither 1, 2 nor the most: the width caps the automatic
  // count at L / 5d = 20 while 12800 simulated disks allow 80 columns.
  const Knob wide = dsmc_knob(scene({"dsmc.sim_per_real=64"}), "dsmc.cells_x");
  CHECK(wide.values == Values{"1", "2", "20", "80"});
  CHECK(wide.scene_value == "20");
  const Knob explicit_count = dsmc_knob(scene({"dsmc.cells_x=3"}), "dsmc.cells_x");
  CHECK(explicit_count.values == Values{"1", "2", "3", "5"});
  CHECK(explicit_count.scene_value == "3");
  const Knob rows = dsmc_knob(scene({"measure.clustering=false"}), "dsmc.cells_x");
  CHECK(rows.values == Values{"1", "2", "5"});
  CHECK(rows.scene_value == "1");
}

TEST_CASE("accuracy knobs: every DSMC rung, with the settings its knob holds, keeps 8 rows", "[compare][unit]") {
  const std::vector<std::vector<std::string>> scenes{
      {},
      {"dsmc.min_per_cell=10"},
      {"dsmc.min_per_cell=40"},
      {"dsmc.min_per_cell=2"},
      {"dsmc.sim_per_real=1"},
      {"dsmc.sim_per_real=64"},
      {"dsmc.cells_x=3"},  // explicit: the sim_per_real rungs 1 and 2 allow at most 1 and 2 columns
      {"dsmc.cells_x=5", "measure.clustering=false"},
      {"measure.clustering=false"},
      {"grains.layers=6"}};
  for (const auto& base : scenes) {
    for (const Knob& k : accuracy_knobs("dsmc", scene(base))) {
      CHECK(std::count(k.values.begin(), k.values.end(), k.scene_value) == 1);
      for (const std::string& v : k.values) {
        std::vector<std::string> overrides = base;
        overrides.insert(overrides.end(), k.held.begin(), k.held.end());
        overrides.push_back(k.key + "=" + v);
        std::string rung;
        for (auto& o : overrides) rung += o + " ";
        INFO(rung);
        CHECK_NOTHROW(dsmc::refuse_too_few_rows(scene(overrides)));
      }
    }
  }
  // The sim_per_real ladder on an explicit count drops the rungs that count would refuse.
  CHECK(dsmc_knob(scene({"dsmc.cells_x=3"}), "dsmc.sim_per_real").values == Values{"4", "8"});
  CHECK(dsmc_knob(scene({}), "dsmc.sim_per_real").values == Values{"1", "2", "4", "8"});
}

TEST_CASE("accuracy observables: a bad name is refused, naming --observables and the allowed list", "[compare][unit]") {
  CHECK(parse_accuracy_observables("P,T_bed,profile") == std::vector<std::string>{"P", "T_bed", "profile"});
  try {
    parse_accuracy_observables("P,Tbed");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "--observables");
    CHECK(std::string(e.what()).find("Tbed") != std::string::npos);
    CHECK(std::string(e.what()).find("T_bed") != std::string::npos);
  }
  CHECK_THROWS_AS(parse_accuracy_observables(""), InputError);
}

TEST_CASE("accuracy budget: order and Richardson extrapolation on a second-order knob", "[compare][unit]") {
  // f(h) = 2 (1 + h^2) exactly, h = the time step 0.8, 0.4, 0.2, 0.1: order 2, f(0) = 2.
  Knob dt{"dsmc.dt_per_collision", {"0.8", "0.4", "0.2", "0.1"}, "0.2", KnobKind::discretisation, 2.0, {}};
  std::vector<KnobRun> runs;
  for (auto& v : dt.values) runs.push_back({v, with_P(2 * (1 + std::pow(std::stod(v), 2)), 1e-6)});
  const Convergence c = convergence(dt, runs, "P");
  REQUIRE(c.observed_order);
  CHECK(*c.observed_order == Approx(2.0).epsilon(1e-9));
  REQUIRE(c.extrapolated);
  CHECK(*c.extrapolated == Approx(2.0).epsilon(1e-9));
  CHECK(c.resolved);
  // A knob that grows with resolution (cells): h = 1/cells.
  Knob cells{"hydro.cells", {"25", "50", "100"}, "50", KnobKind::discretisation, 2.0, {}};
  std::vector<KnobRun> grid;
  for (auto& v : cells.values) grid.push_back({v, with_P(1 + 3 / std::pow(std::stod(v), 2), 0.0)});
  CHECK(*convergence(cells, grid, "P").observed_order == Approx(2.0).epsilon(1e-9));
  CHECK(*convergence(cells, grid, "P").extrapolated == Approx(1.0).epsilon(1e-9));
  // Differences within the noise are not resolved.
  std::vector<KnobRun> noisy;
  for (auto& v : dt.values) noisy.push_back({v, with_P(2 + 1e-4 * std::stod(v), 0.01)});
  CHECK_FALSE(convergence(dt, noisy, "P").resolved);
}

TEST_CASE("accuracy budget: a run's errors relative to its finest setting and the reference", "[compare][unit]") {
  const Result coarse = with_P(1.1, 0.011), finest = with_P(1.0, 0.005), reference = with_P(0.9, 0.003);
  const RungError e = rung_error(coarse, finest, &reference, "P");
  CHECK(e.own == Approx(0.01));
  CHECK(e.to_finest == Approx(0.1));
  CHECK(e.to_finest_sigma == Approx(std::hypot(0.011, 0.005)));
  CHECK(e.to_reference == Approx(1.1 / 0.9 - 1));
  const RungError self = rung_error(finest, finest, nullptr, "P");
  CHECK(self.to_finest == 0.0);
  CHECK(self.to_finest_sigma == 0.0);
  CHECK(std::isnan(self.to_reference));
  ErrorBudget b;
  b.statistical = 0.01, b.discretisation = 0.001, b.model = 0.05;
  CHECK(b.dominant() == "model");
  b.model = 0;
  CHECK(b.dominant() == "statistical");
}
