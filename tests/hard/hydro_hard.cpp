// Hard cases of the continuum level (issue 5): each converges without NaN, T <= 0 or nu >= nu_c,
// or, where no steady solution is found, says so and why, with finite fields.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"
#include "core/model/kinetic.hpp"
#include "core/scene/errors.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

Result run_steady(const std::vector<std::string>& overrides) {
  Progress progress;
  auto o = overrides;
  o.push_back("measure.profiles.bins=80");
  o.push_back("hydro.model=steady");  // the steady model's hard cases (the cycle model's: hydro_cycle_hard.cpp)
  return hydro::solve(default_scene(o, vgas_test::hydro_only()), RunControl{}, progress);
}

void check_sane_steady(const Result& r) {
  for (const auto& [name, e] : r.observables) {
    INFO(name);
    CHECK(std::isfinite(e.value));
  }
  for (const auto& [name, e] : r.power) {
    INFO(name);
    CHECK(std::isfinite(e.value));
  }
  for (const auto& [name, v] : r.diagnostics) {
    INFO(name);
    CHECK(std::isfinite(v));
  }
  REQUIRE(r.profiles.size() == 1);
  for (double T : r.profiles[0].field.at("T")) CHECK(T > 0);
  for (double n : r.profiles[0].field.at("n")) CHECK((n >= 0 && std::isfinite(n)));
  CHECK(r.diagnostics.at("nu_max") < random_close_packing);
  CHECK(r.get("T_bed").value > 0);
  CHECK(r.get("P").value > 0);
  CHECK(r.messages.count("validity") == 1);
}

void check_converged(const Result& r) {
  INFO("path " << r.messages.at("solver_path") << (r.complete ? "" : " stopped: " + r.messages.at("stopped")));
  REQUIRE(r.complete);
  check_sane_steady(r);
  CHECK(r.diagnostics.at("residual_norm") <= 10 * hydro::settings(r.scene).tolerance);
  CHECK(std::abs(r.diagnostics.at(balance::energy.relative)) < 1e-5);
}

}  // namespace

TEST_CASE("Hard: n = 10 under gravity (a dense slab)", "[hydro][hard]") { check_converged(run_steady({"grains.layers=10"})); }

TEST_CASE("Hard: n = 10 without gravity (a dense cluster under the lid)", "[hydro][hard]") {
  const Result r = run_steady({"grains.layers=10", "gravity.g=0"});
  check_converged(r);
  // The cluster sits at the lid: density rises towards it.
  const auto& n = r.profiles[0].field.at("n");
  CHECK(n.back() > 5 * n[n.size() / 2 - 10]);
}

TEST_CASE("Hard: constant r = 0.7 (n = 3, gravity)", "[hydro][hard]") {
  check_converged(run_steady({"restitution.law=constant", "restitution.r=0.7", "grains.layers=3"}));
}

TEST_CASE("Hard: r(v) at f = 50 Hz", "[hydro][hard]") { check_converged(run_steady({"piston.frequency=50"})); }

TEST_CASE("Hard: n = 0.1 (Knudsen regime, flagged)", "[hydro][hard]") {
  const Result r = run_steady({"grains.layers=0.1"});
  check_converged(r);
  CHECK(r.diagnostics.at("max_knudsen") > 0.1);
  CHECK(r.messages.at("validity").find("not valid") != std::string::npos);
}

TEST_CASE("Hard: the dense-cluster and extreme-driving scenes of data/scenes/hard", "[hydro][hard]") {
  for (const char* file : {"data/scenes/hard/dense_cluster.toml", "data/scenes/hard/extreme_driving.toml",
                           "data/scenes/hard/inelastic_collapse.toml"}) {
    INFO(file);
    Progress progress;
    const Result r = hydro::solve(load_scene(file, {"measure.profiles.bins=50", "hydro.model=steady"}, vgas_test::hydro_only()), RunControl{}, progress);
    check_converged(r);
  }
}

TEST_CASE("Hard: the piston at rest gives the bed at rest, T = 0, without a solve", "[hydro][hard]") {
  Progress progress;
  const Result r = hydro::solve(load_scene("data/scenes/hard/near_zero_temperature.toml", {}, vgas_test::hydro_only()), RunControl{}, progress);
  CHECK(r.complete);
  CHECK(r.get("T_bed").value == 0.0);
  CHECK(r.get("P").value == 0.0);
  const Scene& s = r.scene;
  CHECK(r.get("piston_force").value == Approx(s.disk_count() * s.grains.mass * s.gravity_g() / s.box.width));
}

TEST_CASE("Hard: n = 10, r = 0.7 under gravity: a floating cluster, reached by continuation in N",
          "[hydro][hard][slow]") {
  const Result r = run_steady({"grains.layers=10", "restitution.law=constant", "restitution.r=0.7"});
  check_converged(r);
  CHECK(r.messages.at("solver_path").find("continuation-N") != std::string::npos);
  // The cluster is close to random close packing, and far colder than the gas at the piston.
  CHECK(r.diagnostics.at("nu_max") > freezing_fraction);
  CHECK(r.diagnostics.at("T_piston") > 100 * *std::min_element(r.profiles[0].field.at("T").begin(),
                                                                r.profiles[0].field.at("T").end()));
}

TEST_CASE("Hard: a cancelled solve stops between rungs and says so", "[hydro][hard]") {
  Progress progress;
  RunControl control;
  control.cancelled = [] { return true; };
  const Result r = hydro::solve(default_scene({"grains.layers=10", "restitution.law=constant", "restitution.r=0.7",
                                               "measure.profiles.bins=40", "hydro.model=steady"}, vgas_test::hydro_only()),
                                control, progress);
  if (!r.complete) {
    CHECK(r.messages.at("stopped").find("cancelled") != std::string::npos);
    check_sane_steady(r);
  }
}

TEST_CASE("Hard: rough disks are refused with the key named", "[hydro][hard]") {
  Progress progress;
  Scene s = default_scene({"rotation.tangential=0.5"}, vgas_test::hydro_only());
  CHECK_THROWS_AS(hydro::solve(s, RunControl{}, progress), InputError);
}
