// The levels' own scene sections ([dsmc], [hydro], [particles]; issue 15): each level reads and
// range-checks its section (<level>/settings.cpp), registered through its descriptor; the scene
// loader of the app and compare passes the registered ones (compare::scene_sections()).
#include <catch2/catch.hpp>

#include <stdexcept>
#include <utility>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/settings.hpp"
#include "hydro/settings.hpp"
#include "particles/settings.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {

Scene registered(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  return parse_scene(toml, "levels.toml", overrides, compare::scene_sections());
}

InputError rejection(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  try {
    registered(toml, overrides);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted:\n" << toml);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("levels' sections: every key reaches its field", "[scene][unit]") {
  const Scene s = registered(R"(
[dsmc]
sim_per_real = 2
cell_per_mfp = 0.5
dt_per_collision = 0.1
steps_per_period = 400
min_per_cell = 30
cells_x = 8
[hydro]
cells = 100
grading = 5
tolerance = 1e-8
sonine = true
bottom = "lowest"
model = "steady"
time_tolerance = 1e-7
periodic_tolerance = 1e-3
[particles]
neighbours = "cells"
)");
  const dsmc::Settings& d = dsmc::settings(s);
  CHECK(d.sim_per_real == 2);
  CHECK(d.cell_per_mfp == 0.5);
  CHECK(d.dt_per_collision == 0.1);
  CHECK(d.steps_per_period == 400);
  CHECK(d.min_per_cell == 30);
  CHECK(d.cells_x == 8);
  const hydro::Settings& h = hydro::settings(s);
  CHECK(h.cells == 100);
  CHECK(h.grading == 5);
  CHECK(h.tolerance == 1e-8);
  CHECK(h.sonine);
  CHECK(h.bottom == hydro::Settings::Bottom::lowest);
  CHECK(h.model == hydro::Settings::Model::steady);
  CHECK(h.time_tolerance == 1e-7);
  CHECK(h.periodic_tolerance == 1e-3);
  CHECK(particles::settings(s).neighbours == particles::Settings::Neighbours::cells);
}

TEST_CASE("levels' sections: absent, the defaults, and set through the accessor", "[scene][unit]") {
  Scene s = registered("");
  CHECK(s.level_sections.has("dsmc"));
  CHECK(dsmc::settings(std::as_const(s)).sim_per_real == 4.0);
  CHECK(hydro::settings(std::as_const(s)).cells == 200);
  // A Scene built in code holds no level sections: the accessors give the same defaults.
  const Scene plain;
  CHECK(dsmc::settings(plain).steps_per_period == 200);
  CHECK(hydro::settings(plain).model == hydro::Settings::Model::automatic);
  CHECK(particles::settings(plain).neighbours == particles::Settings::Neighbours::automatic);
  dsmc::settings(s).sim_per_real = 8;
  CHECK(dsmc::settings(std::as_const(s)).sim_per_real == 8);
  Scene built;
  hydro::settings(built).cells = 50;
  CHECK(hydro::settings(std::as_const(built)).cells == 50);
}

TEST_CASE("levels' sections: a bad value names the file, the line, the key and the allowed range", "[scene][unit]") {
  struct Case {
    const char* toml;
    const char* key;
    const char* allowed;
  };
  const Case cases[] = {
      {"[dsmc]\nsim_per_real = 0.5\n", "dsmc.sim_per_real", ">= 1"},
      {"[dsmc]\nsteps_per_period = 5\n", "dsmc.steps_per_period", "[10, 10000000]"},
      {"[hydro]\ngrading = 0.5\n", "hydro.grading", "grading >= 1"},
      {"[hydro]\nmodel = \"fast\"\n", "hydro.model", "\"auto\", \"steady\", \"cycle\""},
      {"[particles]\nneighbours = \"verlet\"\n", "particles.neighbours", "\"auto\", \"cells\", \"lists\""},
      {"[dsmc]\nsim_per_rea = 2\n", "dsmc.sim_per_rea", "allowed keys here: sim_per_real"},
  };
  for (const Case& c : cases) {
    INFO(c.toml);
    const InputError e = rejection(c.toml);
    CHECK(e.file() == "levels.toml");
    CHECK(e.line() == 2);
    CHECK(e.key() == c.key);
    CHECK_THAT(std::string(e.what()), Contains("levels.toml:2") && Contains(c.key) && Contains(c.allowed));
  }
  // From --set, the error names --set (vgas run --set dsmc.sim_per_real=0.5).
  const InputError e = rejection("", {"dsmc.sim_per_real=0.5"});
  CHECK(e.file() == "--set");
  CHECK(e.key() == "dsmc.sim_per_real");
  CHECK_THAT(e.problem(), Contains("0.5 is out of range; allowed: sim_per_real >= 1"));
}

TEST_CASE("levels' sections: a misspelt section names the known ones, and without the levels theirs are unknown",
          "[scene][unit]") {
  const InputError e = rejection("[dsm]\nsim_per_real = 2\n");
  CHECK(e.key() == "dsm");
  CHECK(e.line() == 1);
  CHECK_THAT(e.problem(), Contains("allowed keys here: box, grains") && Contains("particles, dsmc, hydro"));
  try {
    parse_scene("[dsmc]\nsim_per_real = 2\n", "core.toml");
    FAIL("core/ alone accepted [dsmc]");
  } catch (const InputError& e2) {
    CHECK(e2.key() == "dsmc");
    CHECK_THAT(e2.problem(), !Contains("dsmc, "));
  }
}

TEST_CASE("levels' sections: vgas check describes the continuum model", "[scene][unit]") {
  CHECK_THAT(describe_scene(registered("[hydro]\nmodel = \"cycle\"\n"), compare::scene_sections()),
             Contains("continuum model") && Contains("cycle-resolved (moving piston)"));
  CHECK_THAT(describe_scene(registered("[hydro]\nmodel = \"steady\"\n"), compare::scene_sections()),
             Contains("steady (time-averaged)"));
  CHECK(hydro::resolves_cycle(registered("[hydro]\nmodel = \"cycle\"\n")));
  // auto says why: the stroke against the free space above the bed.
  CHECK_THAT(describe_scene(registered(""), compare::scene_sections()),
             Contains("cycle-resolved (moving piston), chosen by hydro.model = \"auto\": the stroke A = 0.025 m is above"));
  CHECK_THAT(describe_scene(registered("[piston]\nstroke = 0.0025\n"), compare::scene_sections()),
             Contains("steady (time-averaged), chosen by hydro.model = \"auto\": the stroke A = 0.0025 m is not above"));
  CHECK_THAT(describe_scene(registered("[hydro]\nmodel = \"cycle\"\n"), compare::scene_sections()), !Contains("chosen by"));
}

TEST_CASE("levels' sections: with several errors the first one reported is the one core/ reported before the move",
          "[scene][unit]") {
  // A level's section is read after the shared sections, before unknown sections are refused and
  // before the shared sections' cross-checks (a box narrower than 3 diameters here).
  CHECK(rejection("[grains]\nlayers = -1\n[dsmc]\nsim_per_real = 0\n").key() == "grains.layers");
  CHECK(rejection("[dsmc]\nsim_per_real = 0\n[dsm]\nx = 1\n").key() == "dsmc.sim_per_real");
  CHECK(rejection("[box]\nwidth = 0.004\n[hydro]\ncels = 10\n").key() == "hydro.cels");
}
