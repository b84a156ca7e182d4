// The continuum level's measured model error (hydro/model_error.hpp): the studied regime nearest a
// scene is the one quoted, for the model the scene runs; the steady model is not in the map.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "hydro/model_error.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {
std::string error_of(const std::vector<std::string>& overrides) {
  return hydro::measured_model_error(default_scene(overrides, vgas_test::hydro_only()));
}
}  // namespace

TEST_CASE("hydro model error: the nearest studied regime, for the model the scene runs", "[hydro][unit]") {
  const std::string rv = error_of({"grains.layers=2", "piston.frequency=27"});
  CHECK(rv.find("the stated error is the solver's") != std::string::npos);
  CHECK(rv.find("(r(v), n = 2, 30 Hz)") != std::string::npos);
  CHECK(rv.find("the cycle model") != std::string::npos);
  const std::string strong = error_of({"restitution.law=constant", "restitution.r=0.6", "grains.layers=5", "piston.frequency=12"});
  CHECK(strong.find("(r = 0.7, n = 4, 15 Hz)") != std::string::npos);
  const std::string weak = error_of({"restitution.law=constant", "restitution.r=0.95", "grains.layers=1", "piston.frequency=40",
                                     "hydro.model=anisotropic"});
  CHECK(weak.find("(r = 0.9, n = 1, 30 Hz)") != std::string::npos);
  CHECK(weak.find("the anisotropic model") != std::string::npos);
  CHECK(error_of({"hydro.model=steady"}).empty());
}

TEST_CASE("hydro model error: the walls' temperature picks the column, a regime without a periodic state says so",
          "[hydro][unit]") {
  const std::string iso = error_of({"grains.layers=2", "piston.frequency=27", "hydro.wall_temperature=\"isotropic\""});
  CHECK(iso.find("the cycle model with walls at T") != std::string::npos);
  CHECK(iso.find("+65%") != std::string::npos);  // 1.02 against 0.62 (the rounded values of docs/hydro.md)
  CHECK(error_of({"grains.layers=2", "piston.frequency=27"}).find("+53%") != std::string::npos);  // 0.947
  const std::string failed = error_of({"restitution.law=constant", "restitution.r=0.7", "grains.layers=6", "piston.frequency=15"});
  CHECK(failed.find("found no periodic state") != std::string::npos);
}
