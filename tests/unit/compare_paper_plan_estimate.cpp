// `vgas paper --plan`: the cost table's interpolation, its refusal of a malformed file, the replayed
// schedule, and the estimate of a plan against its own points.
#include <catch2/catch.hpp>

#include <fstream>
#include <numeric>

#include "compare/paper_cost_model.hpp"
#include "compare/paper_plan_estimate.hpp"
#include "compare/scan.hpp"
#include "core/scene/errors.hpp"
#include "tests/support/temp_dir.hpp"

using namespace vgas;
using namespace vgas::compare;

TEST_CASE("paper cost model: log-bilinear in (ln n, f), exact at the nodes, held at the edges", "[compare][paper]") {
  CostTable t;
  t.layers = {1, 4};
  t.frequencies = {10, 30};
  t.cpu = {{1, 1}, {4, 16}};
  CHECK(interpolate_cost(t, 1, 10) == Approx(1));
  CHECK(interpolate_cost(t, 4, 30) == Approx(16));
  // Half-way in ln n at 10 Hz: the geometric mean.
  CHECK(interpolate_cost(t, 2, 10) == Approx(2));
  // The centre: exp of the mean of the four logarithms.
  CHECK(interpolate_cost(t, 2, 20) == Approx(std::exp((0 + 0 + std::log(4) + std::log(16)) / 4)));
  CHECK(interpolate_cost(t, 100, 200) == Approx(16));
  CHECK(interpolate_cost(t, 0.01, 1) == Approx(1));
}

TEST_CASE("paper cost model: a malformed table is refused naming the file and key", "[compare][paper]") {
  const vgas_test::TempDir dir("cost_model");
  auto write = [&](const std::string& text) {
    std::ofstream(dir / "cost.toml") << text;
    return dir / "cost.toml";
  };
  const std::string good = "measured = \"test\"\n[[cost]]\nscene = \"fig2b.toml\"\nlevel = \"particles\"\nlayers = [1, 4]\n"
                           "frequencies = [10, 30]\ncpu = [[1e-6, 1e-6], [4e-6, 1.6e-5]]\n";
  const PaperCostModel m = PaperCostModel::load(write(good));
  CHECK(m.measured() == "test");
  try {
    PaperCostModel::load(write("[[cost]]\nscene = \"fig2b.toml\"\nlevel = \"particles\"\nlayers = [1, 4]\nfrequencies = [10, 30]\n"
                               "cpu = [[1, 1]]\n"));
    FAIL("accepted a table with one row for two layers");
  } catch (const InputError& e) {
    CHECK(e.key() == "cost[0].cpu");
    CHECK(e.file() == dir / "cost.toml");
  }
  CHECK_THROWS_AS(PaperCostModel::load(write("[[cost]]\nscene = 1\n")), InputError);
  CHECK_THROWS_AS(PaperCostModel::load(write("measured = \"x\"\n")), InputError);
  CHECK_THROWS_AS(PaperCostModel::load(write(good + "[[cost]]\nscene = \"a\"\nlevel = \"dsmc\"\nlayers = [4, 1]\n"
                                                    "frequencies = [10, 30]\ncpu = [[1, 1], [1, 1]]\n")),
                  InputError);
}

TEST_CASE("paper plan: the schedule replayed hands each chain to the slot free first", "[compare][paper]") {
  // 5, 4, then 3 to the slot free at 4, 3 to the one free at 5, 3 to the one free at 7.
  CHECK(replayed_makespan({5, 4, 3, 3, 3}, 2) == Approx(10));
  CHECK(replayed_makespan({5, 4, 3, 3, 3}, 1) == Approx(18));
  CHECK(replayed_makespan({5, 4, 3, 3, 3}, 8) == Approx(5));
  CHECK(replayed_makespan({}, 2) == 0);
}

TEST_CASE("paper plan: the estimate counts the plan's points and bounds its wall time", "[compare][paper]") {
  PaperOptions o;
  o.levels = {"particles", "dsmc"};
  const PaperPlan plan = paper_plan(o);
  int planned = 0;
  for (const PaperScan& s : plan.scans) planned += static_cast<int>(scan_grid(s.levels, s.layers, s.frequencies).size());
  const PaperCostModel model = PaperCostModel::load(cost_model_path());
  const vgas_test::TempDir empty("plan_estimate");
  const PlanEstimate one = estimate_paper_plan(plan, model, 1, 1, empty.path.string());
  const PlanEstimate four = estimate_paper_plan(plan, model, 2, 2, empty.path.string());
  CHECK(one.points.at("particles") + one.points.at("dsmc") == planned);
  const double cpu = one.cpu_s.at("particles") + one.cpu_s.at("dsmc");
  CHECK(cpu > 0);
  CHECK(one.wall_s == Approx(cpu));  // one slot runs everything in turn
  CHECK(four.wall_s >= cpu / 4 * (1 - 1e-12));
  CHECK(four.wall_s >= four.longest_chain_s);
  CHECK(four.wall_s < one.wall_s);
  const std::string text = plan_estimate_text(four, o, model.measured());
  CHECK_THAT(text, Catch::Contains("2 rank(s) x 2 thread(s)"));
  CHECK_THAT(text, Catch::Contains("| gravity_rv | dsmc |"));
}
