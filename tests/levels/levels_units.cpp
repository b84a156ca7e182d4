// Units everywhere (issue 16): every observable and power any level fills has its SI unit in
// core/run/units.hpp, so the run summary and the comparison table never print a bare number.
#include <catch2/catch.hpp>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/units.hpp"

using namespace vgas;

TEST_CASE("every observable a level fills has a unit", "[levels][units]") {
  // Every optional measurement on, so that the observables only some scenes give are there too.
  const Scene s = parse_scene("[grains]\nlayers = 0.5\n[gravity]\ng = 9.8\n[run]\ncycles = 20\ntransient = 5\n"
                              "[measure]\nclustering = true\nprofiles = true\n",
                              "units", {}, compare::scene_sections());
  for (const std::string& level : compare::level_names()) {  // every registered level
    INFO(level);
    Progress quiet;
    const Result r = compare::solver_for(level)(s, RunControl{}, quiet);
    CHECK_FALSE(r.observables.empty());
    for (auto& [name, e] : r.observables) {
      INFO(name);
      CHECK_FALSE(unit_of(name).empty());
    }
  }
  CHECK(unit_of(obs::pressure) == "N/m");
  CHECK(unit_of(obs::lid_rate) == "1/s");
  CHECK(unit_of(obs::lid_impulse) == "N s");
  CHECK(unit_of(obs::T_total) == "J");
  CHECK(unit_of("clustering_contrast") == "1");
  CHECK(unit_of("no such observable").empty());
}
