// The level registry (issue 15): every level declares itself in one descriptor
// (core/run/level_descriptor.hpp), registered in one list (compare/levels.cpp), and compare/ asks the
// descriptor, never the name; a level added to a registry is found by the generic code.
#include <catch2/catch.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <set>

#include "compare/accuracy_knobs.hpp"
#include "compare/levels.hpp"
#include "compare/scan.hpp"  // uses_continuation
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/table_reader.hpp"

using namespace vgas;
using namespace vgas::compare;
using Catch::Matchers::Contains;

namespace {

// The problem text of the InputError `f` throws ("" if it throws none).
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.key() + ": " + e.problem();
  }
  return "";
}

// The stand-in level's own scene section, [toy], as a level declares one (<level>/settings.cpp).
struct ToySettings {
  int cells = 100;
};
const ToySettings& toy_settings(const Scene& s) { return s.level_sections.value_or_default<ToySettings>("toy"); }
SceneSection toy_section() {
  return {"toy",
          [](TableReader& t, const Scene& shared) {
            ToySettings ts;
            ts.cells = t.integer("cells", ts.cells, 10, 1000000);
            t.reject_unknown({"cells"});
            // A check against the shared sections, read before the levels' sections.
            if (ts.cells < shared.disk_count())
              t.fail("cells", nullptr, fmt::format("{} cells for {} disks; allowed: cells >= N", ts.cells, shared.disk_count()));
            return std::any(ts);
          },
          [](const Scene& s) { return std::vector<SceneLine>{{"toy cells", std::to_string(toy_settings(s).cells)}}; }};
}

// A stand-in fourth level, declared as a level declares itself: nothing else knows it.
LevelDescriptor toy_level() {
  LevelDescriptor d;
  d.name = "toy";
  d.description = "a stand-in: P = V^2";
  d.scene_section = toy_section();
  d.solve = [](const Scene& s, const RunControl&, Progress&) {
    Result r;
    r.level = "toy";
    r.scene = s;
    r.observables["P"] = Estimate{s.piston_speed() * s.piston_speed(), 0.0};
    r.diagnostics["simulated_time"] = 2.0;
    r.diagnostics["toy_collisions"] = 10.0;
    return r;
  };
  d.estimate_memory = [](const Scene&) {
    MemoryEstimate m;
    m.add("toy.cells", "1 cell", 8);
    return m;
  };
  d.refuse_if_too_large = [](const Scene&, double) {};
  d.accuracy_knobs = [](const Scene& s) {
    return std::vector<Knob>{
        ladder("toy.cells", toy_settings(s).cells, {0.5, 2.0}, true, KnobKind::discretisation, 10, 1e6, true, 2.0)};
  };
  d.continues_along_scan = true;
  d.stochastic = false;
  d.plot_style = "lw 3";
  d.pair_collision_rate = [](const Result& r) { return r.diagnostics.at("toy_collisions") / r.diagnostics.at("simulated_time"); };
  return d;
}

}  // namespace

TEST_CASE("level registry: every level has a unique name, a solver, a memory estimate and knobs through its scene values",
          "[compare][unit]") {
  const Scene s = parse_scene("[run]\ncycles = 200\ntransient = 50\n", "registry", {}, compare::scene_sections());
  const LevelRegistry& levels = registered_levels();
  REQUIRE(levels.size() >= 3);
  std::set<std::string> names;
  for (const LevelDescriptor& l : levels) {
    INFO(l.name);
    CHECK(names.insert(l.name).second);
    CHECK(!l.description.empty());
    CHECK(!l.scene_section.name.empty());
    CHECK(static_cast<bool>(l.scene_section.read));
    CHECK(!l.plot_style.empty());
    CHECK(static_cast<bool>(l.solve));
    REQUIRE(static_cast<bool>(l.estimate_memory));
    CHECK(l.estimate_memory(s).bytes() > 0);
    REQUIRE(static_cast<bool>(l.refuse_if_too_large));
    CHECK_NOTHROW(l.refuse_if_too_large(s, 0));  // 0: the machine's memory unknown, never refused
    CHECK(&level_named(l.name) == &l);
    REQUIRE(static_cast<bool>(l.accuracy_knobs));
    const auto knobs = l.accuracy_knobs(s);
    REQUIRE(!knobs.empty());
    for (const Knob& k : knobs) {
      INFO(k.key);
      // A level's knobs are its own section's keys or the run's.
      CHECK((k.key.rfind(l.scene_section.name + ".", 0) == 0 || k.key.rfind("run.", 0) == 0));
      CHECK(std::count(k.values.begin(), k.values.end(), k.scene_value) == 1);
      CHECK(k.values.size() >= 2);
    }
  }
  CHECK(level_names().size() == names.size());
}

TEST_CASE("level registry: the roles compare/ reads from the descriptors", "[compare][unit]") {
  CHECK(level_names() == std::vector<std::string>{"particles", "dsmc", "hydro"});
  // The particle level is the exact dynamics (the reference); only hydro continues along a scan;
  // the stochastic levels take precision targets.
  CHECK(level_named("particles").exact_dynamics);
  CHECK(!level_named("dsmc").exact_dynamics);
  CHECK(!level_named("hydro").exact_dynamics);
  CHECK(uses_continuation("hydro"));
  CHECK(!uses_continuation("particles"));
  CHECK(!uses_continuation("dsmc"));
  CHECK(!uses_continuation("fake"));  // a name not registered does not continue
  CHECK(level_named("particles").stochastic);
  CHECK(level_named("dsmc").stochastic);
  CHECK(!level_named("hydro").stochastic);
  // Pair collision rates from the diagnostics: the particle events, DSMC's simulated pairs times the weight.
  Result r;
  r.diagnostics = {{"simulated_time", 2.0}, {"events_pair", 10.0}, {"collisions", 3.0}, {"weight", 4.0}};
  CHECK(level_named("particles").pair_collision_rate(r) == 5.0);
  CHECK(level_named("dsmc").pair_collision_rate(r) == 6.0);
  CHECK(!level_named("hydro").pair_collision_rate);
  r.diagnostics["simulated_time"] = 0;
  CHECK(level_named("particles").pair_collision_rate(r) == 0.0);
}

TEST_CASE("level registry: an unknown name is an InputError naming the allowed levels", "[compare][unit]") {
  const Scene s = parse_scene("", "registry", {}, compare::scene_sections());
  CHECK(input_error_of([] { level_named("nonsense"); }) == "level: \"nonsense\" is not a level; allowed: particles, dsmc, hydro");
  CHECK_THAT(input_error_of([] { solver_for("nonsense"); }), Contains("allowed: particles, dsmc, hydro"));
  CHECK(input_error_of([] { parse_level_list("particles,nonsense"); }) ==
        "level: \"nonsense\" is not a level; allowed: particles, dsmc, hydro");
  CHECK(input_error_of([] { parse_level_list(","); }) == "levels: empty; allowed: a comma-separated list of particles, dsmc, hydro");
  CHECK(input_error_of([&] { accuracy_knobs("nonsense", s); }) ==
        "levels: \"nonsense\" has no accuracy knobs; allowed: particles, dsmc, hydro");
  CHECK(parse_level_list("hydro,particles") == std::vector<std::string>{"hydro", "particles"});
}

TEST_CASE("level registry: a fourth level is one descriptor, found by the generic code", "[compare][unit]") {
  LevelRegistry levels = registered_levels();
  levels.push_back(toy_level());
  const Scene s = parse_scene("", "registry", {}, compare::scene_sections());

  CHECK(level_names(levels).back() == "toy");
  CHECK(parse_level_list("particles,toy", levels) == std::vector<std::string>{"particles", "toy"});
  CHECK_THAT(input_error_of([&] { level_named("nonsense", levels); }), Contains("allowed: particles, dsmc, hydro, toy"));
  CHECK_THROWS_AS(parse_level_list("toy"), InputError);  // not in the built-in registry

  // Its solver, memory estimate and knobs through its descriptor and the lookups compare/ uses.
  Progress quiet;
  const LevelDescriptor& toy = level_named("toy", levels);
  const Result r = toy.solve(s, RunControl{}, quiet);
  CHECK(r.level == "toy");
  CHECK(r.get("P").value == Approx(s.piston_speed() * s.piston_speed()));
  CHECK(toy.estimate_memory(s).largest().key == "toy.cells");
  CHECK_NOTHROW(toy.refuse_if_too_large(s, 1.0));
  const auto knobs = accuracy_knobs("toy", s, levels);
  REQUIRE(knobs.size() == 1);
  CHECK(knobs[0].key == "toy.cells");
  CHECK(knobs[0].values == std::vector<std::string>{"50", "100", "200"});
  CHECK_THROWS_AS(accuracy_knobs("toy", s), InputError);

  // Its flags: it continues along a scan where it is registered.
  CHECK(uses_continuation("toy", levels));
  CHECK(!uses_continuation("toy"));
  CHECK(toy.pair_collision_rate(r) == 5.0);
}

TEST_CASE("level registry: a fourth level's scene section is read, range-checked and named through the generic path",
          "[compare][unit]") {
  LevelRegistry levels = registered_levels();
  levels.push_back(toy_level());
  const SceneSections sections = scene_sections(levels);
  REQUIRE(sections.size() == 4);
  CHECK(sections.back().name == "toy");

  // Read into the Scene, reached through the level's accessor; absent, its defaults.
  const Scene s = parse_scene("[toy]\ncells = 400\n", "toy.toml", {}, sections);
  CHECK(toy_settings(s).cells == 400);
  CHECK(toy_settings(parse_scene("", "toy.toml", {}, sections)).cells == 100);
  CHECK(toy_settings(parse_scene("", "toy.toml", {"toy.cells=250"}, sections)).cells == 250);
  CHECK(accuracy_knobs("toy", s, levels)[0].scene_value == "400");
  CHECK_THAT(describe_scene(s, sections), Contains("toy cells") && Contains("400"));

  // A value out of range names the file, the line, the key and the allowed range; from --set, --set.
  try {
    parse_scene("[toy]\ncells = 5\n", "toy.toml", {}, sections);
    FAIL("accepted cells = 5");
  } catch (const InputError& e) {
    CHECK(e.file() == "toy.toml");
    CHECK(e.line() == 2);
    CHECK(e.key() == "toy.cells");
    CHECK_THAT(e.problem(), Contains("5 is out of range; allowed: an integer in [10, 1000000]"));
  }
  try {
    parse_scene("", "toy.toml", {"toy.cells=5"}, sections);
    FAIL("accepted --set toy.cells=5");
  } catch (const InputError& e) {
    CHECK(e.file() == "--set");
    CHECK(e.key() == "toy.cells");
  }
  // Its check against the shared sections (N = 100 disks in the default box).
  CHECK(input_error_of([&] { parse_scene("[grains]\nlayers = 1\n[toy]\ncells = 50\n", "toy.toml", {}, sections); }) ==
        "toy.cells: 50 cells for 100 disks; allowed: cells >= N");
  CHECK(input_error_of([&] { parse_scene("[toy]\nsize = 3\n", "toy.toml", {}, sections); }) ==
        "toy.size: unknown key; allowed keys here: cells");

  // A section no level declared is refused, naming the shared and the declared sections.
  const std::string known = "box, grains, piston, gravity, restitution, wall_restitution, rotation, tc, initial, run, "
                            "measure, particles, dsmc, hydro";
  CHECK(input_error_of([&] { parse_scene("[toyy]\ncells = 400\n", "toy.toml", {}, sections); }) ==
        "toyy: unknown key; allowed keys here: " + known + ", toy");
  CHECK(input_error_of([] { parse_scene("[toy]\ncells = 400\n", "toy.toml", {}, scene_sections()); }) ==
        "toy: unknown key; allowed keys here: " + known);
}
