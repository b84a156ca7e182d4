// The scan contract (docs/architecture.md, "Results and files"; compare/scan.cpp): a point solved from its neighbour's Result
// (RunControl::previous) is the same solution as one solved from scratch, with fewer iterations,
// whether or not the neighbour carries profiles.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

TEST_CASE("Continuation from a neighbouring scene reaches the cold-start solution", "[hydro][levels]") {
  Progress progress;
  for (bool profiles : {true, false}) {
    std::vector<std::string> base{"grains.layers=3", "hydro.model=steady"};
    if (profiles) base.push_back("measure.profiles.bins=60");
    auto scene_at = [&](double f) {
      auto o = base;
      o.push_back("piston.frequency=" + std::to_string(f));
      return default_scene(o, vgas_test::hydro_only());
    };
    Result previous = hydro::solve(scene_at(10), RunControl{}, progress);
    REQUIRE(previous.complete);
    for (double f : {14.0, 18.0, 22.0}) {
      RunControl warm;
      warm.previous = &previous;
      const Result continued = hydro::solve(scene_at(f), warm, progress);
      const Result cold = hydro::solve(scene_at(f), RunControl{}, progress);
      INFO("profiles " << profiles << " f = " << f << " paths " << continued.messages.at("solver_path") << " / "
                       << cold.messages.at("solver_path"));
      REQUIRE(continued.complete);
      REQUIRE(cold.complete);
      CHECK(continued.messages.at("initial_state") == "previous solution");
      for (const char* name : {"P", "T_bed", "N_c", "dI"})
        CHECK(continued.get(name).value == Approx(cold.get(name).value).epsilon(1e-8));
      previous = continued;
    }
  }
}

TEST_CASE("A previous Result of another level is not used as a guess", "[hydro][levels]") {
  Progress progress;
  Result other;
  other.level = "particles";
  other.observables["T_bed"] = Estimate{1.0, 0.1};  // absurd for this scene: must be ignored
  RunControl control;
  control.previous = &other;
  const Result r = hydro::solve(default_scene({"hydro.model=steady"}, vgas_test::hydro_only()), control, progress);
  REQUIRE(r.complete);
  CHECK(r.messages.at("initial_state") == "dilute isothermal guess");
}
