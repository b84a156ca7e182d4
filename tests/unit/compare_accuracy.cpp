// `vgas accuracy`'s parts (issue 13): the knob ladders, the --observables list, and the error
// analysis on synthetic results whose errors and order are known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "compare/accuracy_budget.hpp"
#include "compare/accuracy_knobs.hpp"
#include "compare/levels.hpp"
#include "core/errors.hpp"
#include "core/scene_io.hpp"

using namespace vgas;
using namespace vgas::compare;

namespace {

Result with_P(double value, double stderr_) {
  Result r;
  r.observables["P"] = Estimate{value, stderr_};
  return r;
}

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
  CHECK(keys("dsmc") == std::vector<std::string>{"dsmc.sim_per_real", "dsmc.cell_per_mfp", "dsmc.min_per_cell",
                                                 "dsmc.dt_per_collision", "dsmc.steps_per_period", "run.cycles", "run.transient"});
  CHECK(keys("hydro") == std::vector<std::string>{"hydro.cells", "hydro.time_tolerance", "hydro.periodic_tolerance", "hydro.model"});
  // Coarse to fine: cycles grow, the DSMC time step shrinks.
  const auto particles = accuracy_knobs("particles", s);
  CHECK(particles[0].values.front() == "25");
  CHECK(particles[0].values.back() == "400");
  const auto dsmc = accuracy_knobs("dsmc", s);
  CHECK(std::stod(dsmc[3].values.front()) > std::stod(dsmc[3].values.back()));
  CHECK(dsmc[3].order == 1.5);  // measured: tests/physics/dsmc_time_step_order.cpp
  CHECK_THROWS_AS(accuracy_knobs("nonsense", s), InputError);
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
  Knob dt{"dsmc.dt_per_collision", {"0.8", "0.4", "0.2", "0.1"}, "0.2", KnobKind::discretisation, 2.0};
  std::vector<KnobRun> runs;
  for (auto& v : dt.values) runs.push_back({v, with_P(2 * (1 + std::pow(std::stod(v), 2)), 1e-6)});
  const Convergence c = convergence(dt, runs, "P");
  REQUIRE(c.observed_order);
  CHECK(*c.observed_order == Approx(2.0).epsilon(1e-9));
  REQUIRE(c.extrapolated);
  CHECK(*c.extrapolated == Approx(2.0).epsilon(1e-9));
  CHECK(c.resolved);
  // A knob that grows with resolution (cells): h = 1/cells.
  Knob cells{"hydro.cells", {"25", "50", "100"}, "50", KnobKind::discretisation, 2.0};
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
