// The wall-time limit holds on a large grid (docs/errors.md): with hydro.cells = 20000 a 20 s limit
// took 39 s (steady) and 69 s (cycle-resolved), because the stopping rule was asked only between
// the rungs of the steady ladder, between cycles and every 2000 CVODE steps, while one KINSol or
// IDASolve call, and one cycle, ran for many seconds there. Now every residual and right-hand side
// asks it, and the measured cycle after a stop has a grace of max(0.5 s, 5%).
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/io/scene_io.hpp"
#include "hydro/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {

void check_stops_in_time(const std::string& model) {
  const double limit = 2.0;
  const Scene scene = default_scene({"hydro.cells=20000", "hydro.model=" + model, "run.wall_time=2"}, vgas_test::hydro_only());
  Progress progress;
  const auto start = std::chrono::steady_clock::now();
  const Result r = hydro::solve(scene, RunControl{}, progress);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(model << ": " << elapsed << " s; stopped: " << (r.messages.count("stopped") ? r.messages.at("stopped") : "-"));
  CHECK(elapsed <= limit + std::max(1.0, 0.1 * limit));
  REQUIRE_FALSE(r.complete);
  CHECK(r.messages.at("stopped").find("wall time limit of 2 s reached") != std::string::npos);
  for (const auto& [name, e] : r.observables) {
    INFO(name);
    CHECK(std::isfinite(e.value));
  }
}

}  // namespace

TEST_CASE("Hard: a large steady run (20000 cells) stops within its wall time, flagged", "[hydro][hard]") {
  check_stops_in_time("steady");
}

TEST_CASE("Hard: a large cycle-resolved run (20000 cells) stops within its wall time, flagged", "[hydro][hard]") {
  check_stops_in_time("cycle");
}
