// Hard cases of the cycle-resolved continuum model: each reaches its periodic state with the
// balance laws holding and finite, positive fields, or stops saying why (never a crash, a hang or
// a silent NaN). Where the integration fails the result is the steady model's, flagged
// incomplete, with the integrator's reason.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

Result run(std::vector<std::string> overrides) {
  overrides.push_back("hydro.model=cycle");
  overrides.push_back("hydro.cells=100");
  overrides.push_back("measure.profiles.bins=60");
  overrides.push_back("measure.profiles.phase_bins=4");
  Progress progress;
  return hydro::solve(default_scene(overrides, vgas_test::hydro_only()), RunControl{}, progress);
}

void check_sane(const Result& r) {
  for (const auto& [name, e] : r.observables) {
    INFO(name);
    CHECK(std::isfinite(e.value));
    CHECK(e.value >= 0);
  }
  for (const auto& [name, v] : r.diagnostics) {
    INFO(name);
    CHECK(std::isfinite(v));
  }
  REQUIRE(!r.profiles.empty());
  for (const ProfileSet& p : r.profiles) {
    const auto &n = p.field.at("n"), &T = p.field.at("T");
    for (std::size_t b = 0; b < n.size(); ++b) {
      CHECK((std::isfinite(n[b]) && n[b] >= 0));
      if (n[b] > 0) CHECK(T[b] > 0);
    }
  }
}

void check_periodic(const Result& r) {
  INFO("path " << r.messages.at("solver_path") << (r.complete ? "" : " stopped: " + r.messages.at("stopped")));
  REQUIRE(r.complete);
  CHECK(r.messages.at("model").find("cycle-resolved") != std::string::npos);
  check_sane(r);
  CHECK(std::abs(r.diagnostics.at(balance::momentum.relative)) < 1e-4);
  CHECK(std::abs(r.diagnostics.at(balance::energy.relative)) < 1e-4);
}

}  // namespace

TEST_CASE("Cycle hard: n = 0.1 (Knudsen regime, flagged)", "[hydro][hard]") {
  const Result r = run({"grains.layers=0.1"});
  check_periodic(r);
  CHECK(r.diagnostics.at("max_knudsen") > 0.1);
  CHECK(r.messages.at("validity").find("not valid") != std::string::npos);
}

TEST_CASE("Cycle hard: constant r = 0.7 (n = 3, gravity)", "[hydro][hard]") {
  check_periodic(run({"restitution.law=constant", "restitution.r=0.7", "grains.layers=3"}));
}

TEST_CASE("Cycle hard: r(v) at f = 50 Hz and at f = 5 Hz (a bed that barely lifts, Gamma = 1.02)", "[hydro][hard]") {
  check_periodic(run({"piston.frequency=50"}));
  const Result slow = run({"piston.frequency=5"});
  check_periodic(slow);
  // The bed hardly leaves the piston; only its dilute top reaches the lid 15 mm above, which carries
  // a small share of the weight (the particle level: 0.027, P = 0.0080 +- 0.0001 N/m).
  CHECK(slow.diagnostics.at("piston_contact_fraction") > 0.5);
  CHECK(slow.diagnostics.at("lid_weight_share") < 0.1);
}

TEST_CASE("Cycle hard: sine waveform without gravity (n = 4)", "[hydro][hard]") {
  check_periodic(run({"piston.waveform=sine", "gravity.g=0", "grains.layers=4"}));
}

TEST_CASE("Cycle hard: a dense bed (n = 10) reaches its periodic state", "[hydro][hard]") {
  // Failed in CVODE until the density-gradient heat flux took the donor cell's mu (cycle_model.cpp).
  check_periodic(run({"grains.layers=10"}));
}

TEST_CASE("Cycle hard: a nearly perfectly inelastic slab (r = 0.1, n = 3, sine, 5 mm stroke)", "[hydro][hard]") {
  check_periodic(run({"restitution.law=constant", "restitution.r=0.1", "grains.layers=3", "piston.waveform=sine",
                      "piston.stroke=0.005", "box.gap=0.2"}));
}

TEST_CASE("Cycle hard: a cancelled solve stops between cycles and says so", "[hydro][hard]") {
  Progress progress;
  RunControl control;
  control.cancelled = [] { return true; };
  const Result r = hydro::solve(default_scene({"hydro.model=cycle", "hydro.cells=50", "measure.profiles.bins=40"}, vgas_test::hydro_only()),
                                control, progress);
  REQUIRE_FALSE(r.complete);
  CHECK(r.messages.at("stopped").find("cancelled") != std::string::npos);
  CHECK(r.diagnostics.at("cycles") == 1);  // only the measured cycle, from the steady start
  for (const auto& [name, e] : r.observables) CHECK(std::isfinite(e.value));
}
