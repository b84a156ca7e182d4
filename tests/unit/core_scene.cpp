// Scene parsing, defaults, derived quantities and every rejection (docs/physics.md §1, docs/architecture.md, "Scenes: simulate only what is asked for").
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {

// The InputError a text (and overrides) must raise; fails the test if it is accepted.
InputError scene_rejection(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(toml, "broken.toml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted a bad scene:\n" << toml);
  throw std::logic_error("unreachable");
}

std::vector<std::filesystem::path> shipped_scenes() {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path root = std::filesystem::path(VGAS_SOURCE_DIR) / "data" / "scenes";
  for (auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".toml") continue;
    if (e.path().parent_path().filename() == "broken") continue;  // the CLI tests' bad scenes
    out.push_back(e.path());
  }
  return out;
}

}  // namespace

TEST_CASE("every shipped scene parses", "[scene]") {
  const auto scenes = shipped_scenes();
  REQUIRE(scenes.size() >= 10);  // default + the paper's figures 2b..4d
  for (auto& p : scenes) {
    INFO(p.string());
    Scene s;
    REQUIRE_NOTHROW(s = load_scene(p.string()));
    CHECK(s.source_file == p.string());
    CHECK(s.disk_count() >= 1);
    CHECK_FALSE(s.source_text.empty());
  }
}

TEST_CASE("the embedded default scene equals data/scenes/default.toml", "[scene]") {
  const Scene from_file = load_scene(std::string(VGAS_SOURCE_DIR) + "/data/scenes/default.toml");
  const Scene embedded = default_scene();
  CHECK(embedded.source_text == from_file.source_text);
  CHECK(scene_to_json(embedded) == scene_to_json(from_file));
}

TEST_CASE("defaults are the paper's scene (docs/physics.md §1)", "[scene]") {
  const Scene s = parse_scene("", "empty.toml");
  CHECK(s.grains.diameter == 0.002);
  CHECK(s.grains.mass == 3e-5);
  CHECK(s.box.width == 0.20);
  CHECK(s.piston.stroke == 0.025);
  CHECK(s.box.gap == 0.015);
  CHECK_FALSE(s.box.height.has_value());
  CHECK(s.piston.waveform == "parabolic");
  CHECK(std::holds_alternative<ParabolicPiston>(s.piston_motion()));
  CHECK(s.piston.frequency >= 5.0);
  CHECK(s.piston.frequency <= 50.0);
  REQUIRE(s.restitution.get_if<VelocityDependentRestitution>());
  CHECK(s.restitution.get_if<VelocityDependentRestitution>()->r0 == 0.95);
  CHECK(s.restitution.get_if<VelocityDependentRestitution>()->v0 == 0.3);
  // Absent sections are switched off.
  CHECK_FALSE(s.gravity.has_value());
  CHECK_FALSE(s.rotation.has_value());
  CHECK_FALSE(s.tc.has_value());
  CHECK_FALSE(s.wall_restitution.has_value());
  CHECK_FALSE(s.measure.profiles.has_value());
  CHECK_FALSE(s.measure.snapshots.has_value());
  CHECK_FALSE(s.measure.time_series.has_value());
  CHECK_FALSE(s.measure.clustering);
  // Walls use the disks' law unless told otherwise.
  CHECK(restitution(s.wall_law(), 1.0) == restitution(s.restitution, 1.0));

  // A [gravity] section without g is the Earth's.
  CHECK(parse_scene("[gravity]\n", "g.toml").gravity_g() == 9.8);
  CHECK(parse_scene("gravity = true\n", "g.toml").gravity_g() == 9.8);
  CHECK(parse_scene("", "g.toml").gravity_g() == 0.0);
  // Inline sub-tables and `true` switch measurements on with their defaults.
  const Scene m = parse_scene("[measure]\nprofiles = true\nsnapshots = { count = 3 }\n", "m.toml");
  REQUIRE(m.measure.profiles.has_value());
  CHECK(m.measure.profiles->bins == ProfileSpec{}.bins);
  REQUIRE(m.measure.snapshots.has_value());
  CHECK(m.measure.snapshots->count == 3);
  CHECK(m.measure.snapshots->phase == 0.0);
}

TEST_CASE("every key reaches its field", "[scene]") {
  const Scene s = parse_scene(R"(
[box]
width = 0.1
height = 0.04
[grains]
diameter = 0.003
mass = 4e-5
layers = 1.5
[piston]
stroke = 0.02
frequency = 12
waveform = "sine"
[gravity]
g = 1.62
[restitution]
law = "constant"
r = 0.8
[wall_restitution]
law = "velocity-dependent"
r0 = 0.9
v0 = 0.5
[rotation]
tangential = 0.4
inertia = 0.4
[tc]
time = 7e-6
[initial]
region = "box"
speed = 0.7
[run]
cycles = 300
transient = 30
seed = 123456
rel_error = 0.02
max_cycles = 5000
batches = 10
max_events_per_disk_cycle = 1e4
wall_time = 60
[measure]
profiles = { bins = 30, phase_bins = 4 }
snapshots = { phase = 0.25, count = 3 }
time_series = { interval = 2e-3 }
clustering = true
)",
                              "all.toml");
  CHECK(s.box.width == 0.1);
  REQUIRE(s.box.height.has_value());
  CHECK(*s.box.height == 0.04);
  CHECK(s.grains.diameter == 0.003);
  CHECK(s.grains.mass == 4e-5);
  CHECK(s.grains.layers == 1.5);
  CHECK(s.disk_count() == 50);
  CHECK(s.piston.stroke == 0.02);
  CHECK(s.piston.frequency == 12);
  CHECK(s.piston.waveform == "sine");
  CHECK(s.gravity_g() == 1.62);
  REQUIRE(s.restitution.get_if<ConstantRestitution>());
  CHECK(s.restitution.get_if<ConstantRestitution>()->r == 0.8);
  REQUIRE(s.wall_restitution.has_value());
  REQUIRE(s.wall_law().get_if<VelocityDependentRestitution>());
  CHECK(s.wall_law().get_if<VelocityDependentRestitution>()->r0 == 0.9);
  CHECK(s.wall_law().get_if<VelocityDependentRestitution>()->v0 == 0.5);
  REQUIRE(s.rotation.has_value());
  CHECK(s.rotation->tangential == 0.4);
  CHECK(s.rotation->inertia == 0.4);
  REQUIRE(s.tc.has_value());
  CHECK(s.tc->time == 7e-6);
  CHECK(s.initial.region == InitialSpec::Region::box);
  REQUIRE(s.initial.speed.has_value());
  CHECK(*s.initial.speed == 0.7);
  CHECK(s.run.cycles == 300);
  CHECK(s.run.transient == 30);
  CHECK(s.run.seed == 123456u);
  REQUIRE(s.run.rel_error.has_value());
  CHECK(*s.run.rel_error == 0.02);
  CHECK(s.run.max_cycles == 5000);
  CHECK(s.run.batches == 10);
  CHECK(s.run.max_events_per_disk_cycle == 1e4);
  REQUIRE(s.run.wall_time.has_value());
  CHECK(*s.run.wall_time == 60);
  REQUIRE(s.measure.profiles.has_value());
  CHECK(s.measure.profiles->bins == 30);
  CHECK(s.measure.profiles->phase_bins == 4);
  REQUIRE(s.measure.snapshots.has_value());
  CHECK(s.measure.snapshots->phase == 0.25);
  CHECK(s.measure.snapshots->count == 3);
  REQUIRE(s.measure.time_series.has_value());
  CHECK(s.measure.time_series->interval == 2e-3);
  CHECK(s.measure.clustering);
  // The levels' own sections are read by the levels: tests/unit/levels_scene_sections.cpp.
  // Integers are accepted where a real number goes.
  CHECK(parse_scene("[piston]\nfrequency = 25\n", "i.toml").piston.frequency == 25.0);
}

TEST_CASE("derived quantities (docs/physics.md §1)", "[scene]") {
  const double d = 0.002, A = 0.025, gap = 0.015, g = 9.8;
  SECTION("parabolic piston") {
    for (double n = 0.25; n <= 6.0; n += 0.25) {
      for (double f = 10.0; f <= 30.0; f += 2.0) {
        const Scene s = parse_scene("[gravity]\ng = 9.8\n", "derived.toml",
                                    {"grains.layers=" + std::to_string(n), "piston.frequency=" + std::to_string(f)});
        INFO("n = " << n << ", f = " << f);
        CHECK(s.disk_count() == static_cast<int>(std::lround(100 * n)));  // N = 100 n at L = 20 cm
        CHECK(s.bed_height() == Approx(n * d).epsilon(1e-14));
        CHECK(s.lid_gap() == Approx(n * d + gap).epsilon(1e-14));
        CHECK(s.lid_height() == Approx(A / 2 + n * d + gap).epsilon(1e-14));
        CHECK(s.piston_speed() == Approx(4 * A * f).epsilon(1e-14));
        CHECK(s.reduced_acceleration() == Approx(16 * A * f * f / g).epsilon(1e-14));
        CHECK(s.period() == Approx(1 / f).epsilon(1e-14));
        CHECK(s.area_fraction() ==
              Approx(100 * n * std::numbers::pi * d * d / 4 / (0.2 * (A / 2 + n * d + gap))).epsilon(1e-12));
      }
    }
  }
  SECTION("sine piston: V = pi A f, Gamma = (A/2)(2 pi f)^2 / g") {
    const Scene s = parse_scene("[piston]\nwaveform = \"sine\"\nfrequency = 20\n[gravity]\n", "sine.toml");
    CHECK(s.piston_speed() == Approx(std::numbers::pi * A * 20).epsilon(1e-14));
    CHECK(s.reduced_acceleration() == Approx(0.5 * A * std::pow(2 * std::numbers::pi * 20, 2) / g).epsilon(1e-14));
  }
  SECTION("no gravity: Gamma is infinite") {
    CHECK(std::isinf(parse_scene("", "t.toml").reduced_acceleration()));
  }
  SECTION("height instead of gap: h is measured from the piston's highest position") {
    const Scene s = parse_scene("[box]\nheight = 0.03\n[grains]\nlayers = 2\n", "h.toml");
    CHECK(s.lid_gap() == 0.03);
    CHECK(s.lid_height() == Approx(A / 2 + 0.03).epsilon(1e-14));
  }
  SECTION("other widths: N = round(n L / d)") {
    CHECK(parse_scene("[box]\nwidth = 0.1\n[grains]\nlayers = 3\n", "w.toml").disk_count() == 150);
    CHECK(parse_scene("[box]\nwidth = 0.4\n[grains]\nlayers = 0.25\n", "w.toml").disk_count() == 50);
  }
}

TEST_CASE("piston phase: 0 is the piston's lowest position, 0.5 its highest", "[scene]") {
  for (const char* wave : {"parabolic", "sine"}) {
    const Scene s = parse_scene(std::string("[piston]\nwaveform = \"") + wave + "\"\nfrequency = 17\n", "p.toml");
    INFO(wave);
    const PistonMotion p = s.piston_motion();
    const double tau = s.period(), A = s.piston.stroke;
    // Times at which the scene says the phase is 0 and 0.5, found by scanning the phase.
    for (int k = 0; k < 5; ++k) {
      const double t_low = (wave[0] == 's' ? 0.75 : 0.0) * tau + k * tau;
      CHECK(piston_position(p, t_low) == Approx(-A / 2).margin(1e-12));
      const double phase_low = s.piston_phase(t_low + 1e-9 * tau);
      CHECK((phase_low < 1e-6 || phase_low > 1 - 1e-6));
      CHECK(s.piston_phase(t_low + 0.5 * tau) == Approx(0.5).margin(1e-9));
      CHECK(piston_position(p, t_low + 0.5 * tau) == Approx(A / 2).margin(1e-12));
      CHECK(s.piston_phase(t_low + 0.25 * tau) == Approx(0.25).margin(1e-9));
    }
    for (double t = -3.1; t < 3.1; t += 0.0137) {
      const double u = s.piston_phase(t);
      CHECK(u >= 0.0);
      CHECK(u < 1.0);
    }
  }
}

TEST_CASE("rejections name the key, the line and the allowed range", "[scene]") {
  struct Case {
    const char* what;
    std::string toml;
    std::string key;
    int line;               // 0: no single line (a cross-check)
    std::string allowed;    // a fragment of the allowed range
  };
  const std::vector<Case> cases = {
      {"unknown key", "[box]\nwidht = 0.2\n", "box.widht", 2, "width"},
      {"unknown section", "[grains]\nlayers = 1\n[boxx]\nwidth = 0.2\n", "boxx", 3, "box"},
      {"unknown key in an inline table", "[measure]\nprofiles = { bins = 40, bogus = 1 }\n", "measure.profiles.bogus",
       2, "bins"},
      {"wrong type: string for a number", "[piston]\nstroke = 0.025\nfrequency = \"fast\"\n", "piston.frequency", 3,
       "1e-3 <= frequency <= 1e6"},
      {"wrong type: float for an integer", "[run]\ncycles = 40.5\n", "run.cycles", 2, "integer"},
      {"wrong type: number for a word", "[restitution]\nlaw = 3\n", "restitution.law", 2, "constant"},
      {"wrong type: number for a boolean", "[measure]\nclustering = 1\n", "measure.clustering", 2, "true or false"},
      {"wrong type: a section that is a number", "box = 3\n", "box", 1, "table"},
      {"unknown word", "[piston]\nwaveform = \"square\"\n", "piston.waveform", 2, "sine"},
      {"negative width", "[box]\nwidth = -0.2\n", "box.width", 2, "width > 0"},
      {"zero width", "[box]\nwidth = 0\n", "box.width", 2, "width > 0"},
      {"zero diameter", "[grains]\ndiameter = 0\n", "grains.diameter", 2, "1e-9 <= diameter <= 10"},
      {"negative mass", "[grains]\nmass = -3e-5\n", "grains.mass", 2, "1e-20 <= mass <= 1e6"},
      {"zero layers", "[grains]\nlayers = 0\n", "grains.layers", 2, "layers > 0"},
      {"negative layers", "[grains]\nlayers = -2\n", "grains.layers", 2, "layers > 0"},
      {"negative stroke", "[piston]\nstroke = -0.01\n", "piston.stroke", 2, "stroke >= 0"},
      {"zero frequency", "[piston]\nfrequency = 0\n", "piston.frequency", 2, "1e-3 <= frequency <= 1e6"},
      {"negative frequency", "[piston]\nfrequency = -20\n", "piston.frequency", 2, "1e-3 <= frequency <= 1e6"},
      {"zero gap", "[box]\ngap = 0\n", "box.gap", 2, "gap > 0"},
      {"negative height", "[box]\nheight = -0.01\n", "box.height", 2, "height > 0"},
      {"negative gravity", "[gravity]\ng = -9.8\n", "gravity.g", 2, "g >= 0"},
      {"r = 0", "[restitution]\nlaw = \"constant\"\nr = 0\n", "restitution.r", 3, "0 < r <= 1"},
      {"r > 1", "[restitution]\nlaw = \"constant\"\nr = 1.01\n", "restitution.r", 3, "0 < r <= 1"},
      {"r < 0", "[restitution]\nlaw = \"constant\"\nr = -0.5\n", "restitution.r", 3, "0 < r <= 1"},
      {"r0 > 1", "[restitution]\nr0 = 1.5\n", "restitution.r0", 2, "0 < r0 <= 1"},
      {"r0 = 0", "[restitution]\nr0 = 0\n", "restitution.r0", 2, "0 < r0 <= 1"},
      {"v0 = 0", "[restitution]\nv0 = 0\n", "restitution.v0", 2, "v0 > 0"},
      {"v0 < 0", "[restitution]\nv0 = -0.3\n", "restitution.v0", 2, "v0 > 0"},
      {"wall law out of range", "[wall_restitution]\nlaw = \"constant\"\nr = 2\n", "wall_restitution.r", 3,
       "0 < r <= 1"},
      {"r given to the velocity-dependent law", "[restitution]\nlaw = \"velocity-dependent\"\nr = 0.7\n",
       "restitution.r", 3, "constant"},
      {"r0 given to the constant law", "[restitution]\nlaw = \"constant\"\nr = 0.7\nr0 = 0.9\n", "restitution.r0", 4,
       "velocity-dependent"},
      {"gap and height both given", "[box]\ngap = 0.015\nheight = 0.03\n", "box.height", 3, "either gap or height"},
      {"tangential restitution > 1", "[rotation]\ntangential = 1.5\n", "rotation.tangential", 2, "<= 1"},
      {"inertia = 0", "[rotation]\ninertia = 0\n", "rotation.inertia", 2, "0 < inertia"},
      {"t_c = 0", "[tc]\ntime = 0\n", "tc.time", 2, "time > 0"},
      {"zero cycles", "[run]\ncycles = 0\n", "run.cycles", 2, "[1,"},
      {"negative transient", "[run]\ntransient = -1\n", "run.transient", 2, "[0,"},
      {"rel_error = 1", "[run]\nrel_error = 1.0\n", "run.rel_error", 2, "rel_error < 1"},
      {"a precision target on an observable no level keeps per cycle", "[run]\nrel_error_of = \"densest_quarter_fraction\"\n",
       "run.rel_error_of", 2,
       "allowed: \"P\", \"N_c\", \"dI\", \"T_total\", \"piston_force\", \"T_bed\", \"clustering_contrast\""},
      {"one of several precision targets unknown", "[run]\nrel_error_of = [\"P\", \"densest_quarter_fraction\"]\n",
       "run.rel_error_of", 2, "\"densest_quarter_fraction\" is not allowed"},
      {"a precision target on the clustering contrast, not measured", "[run]\nrel_error_of = \"clustering_contrast\"\n",
       "run.rel_error_of", 0, "set measure.clustering = true"},
      {"a precision target named twice", "[run]\nrel_error_of = [\"P\", \"P\"]\n", "run.rel_error_of", 2,
       "named twice"},
      {"no precision target", "[run]\nrel_error_of = []\n", "run.rel_error_of", 2, "at least one"},
      {"fewer cycles than batches", "[run]\ncycles = 5\nbatches = 20\n", "run.cycles", 2, "cycles >= batches"},
      {"zero profile bins", "[measure]\nprofiles = { bins = 0 }\n", "measure.profiles.bins", 2, "[1,"},
      {"snapshot phase = 1", "[measure]\nsnapshots = { phase = 1.0 }\n", "measure.snapshots.phase", 2,
       "phase < 1"},
      {"negative time-series interval", "[measure]\ntime_series = { interval = -1e-3 }\n",
       "measure.time_series.interval", 2, "interval > 0"},
      {"too few layers for one disk", "[grains]\nlayers = 0.001\n", "grains.layers", 0, "layers >="},
      {"a lid lower than one diameter", "[box]\nheight = 0.001\n[grains]\nlayers = 0.25\n", "box.height", 0,
       "h > d"},
      {"a bed that cannot fit under the lid", "[box]\nheight = 0.005\n[grains]\nlayers = 6\n", "box.height", 0,
       "cannot fit"},
      {"a box narrower than 3 diameters", "[box]\nwidth = 0.005\n[grains]\nlayers = 2\n", "box.width", 0,
       "width >= 3 d"},
  };
  for (const Case& c : cases) {
    INFO(c.what << ":\n" << c.toml);
    const InputError e = scene_rejection(c.toml);
    CHECK(e.key() == c.key);
    CHECK(e.file() == "broken.toml");
    CHECK(e.line() == c.line);
    const std::string msg = e.what();
    CHECK_THAT(msg, Contains(c.key));
    CHECK_THAT(msg, Contains(c.allowed));
    if (c.line > 0) CHECK_THAT(msg, Contains("broken.toml:" + std::to_string(c.line)));
  }
}

TEST_CASE("unparsable TOML is an InputError with the line", "[scene]") {
  const InputError e = scene_rejection("[box]\nwidth = 0.2\ngap = = 3\n");
  CHECK(e.line() == 3);
  CHECK_THAT(std::string(e.what()), Contains("broken.toml:3"));
  CHECK_THROWS_AS(load_scene("/nonexistent/scene.toml"), InputError);
}

TEST_CASE("scene overrides (--set KEY=VALUE)", "[scene]") {
  SECTION("valid overrides change the value and are remembered") {
    const Scene s = default_scene({"piston.frequency=20", "grains.layers=3", "restitution.law=constant",
                                   "restitution.r=0.7", "gravity.g=0", "run.seed=7"});
    CHECK(s.piston.frequency == 20);
    CHECK(s.grains.layers == 3);
    CHECK(s.disk_count() == 300);
    REQUIRE(s.restitution.get_if<ConstantRestitution>());
    CHECK(s.restitution.get_if<ConstantRestitution>()->r == 0.7);
    CHECK(s.gravity_g() == 0.0);
    CHECK(s.run.seed == 7u);
    CHECK(s.overrides.size() == 6);
  }
  SECTION("spaces around = and bare words") {
    const Scene s = parse_scene("", "t.toml", {" piston.waveform = sine ", "piston.frequency = 12.5"});
    CHECK(s.piston.waveform == "sine");
    CHECK(s.piston.frequency == 12.5);
  }
  SECTION("a new section") {
    const Scene s = parse_scene("", "t.toml", {"rotation.tangential=0.5", "tc.time=2e-5"});
    REQUIRE(s.rotation.has_value());
    CHECK(s.rotation->tangential == 0.5);
    REQUIRE(s.tc.has_value());
    CHECK(s.tc->time == 2e-5);
  }
  SECTION("inline-table keys") {
    const Scene s = default_scene({"measure.profiles.bins=40"});  // default.toml: profiles = { bins = 60 }
    REQUIRE(s.measure.profiles.has_value());
    CHECK(s.measure.profiles->bins == 40);
    const Scene t = parse_scene("[measure]\nprofiles = true\n", "t.toml", {"measure.profiles.phase_bins=8"});
    REQUIRE(t.measure.profiles.has_value());
    CHECK(t.measure.profiles->phase_bins == 8);
    const Scene u = parse_scene("", "t.toml", {"measure.profiles.bins=30"});
    REQUIRE(u.measure.profiles.has_value());
    CHECK(u.measure.profiles->bins == 30);
    const Scene v = parse_scene("", "t.toml", {"measure.snapshots={ phase = 0.5, count = 2 }"});
    REQUIRE(v.measure.snapshots.has_value());
    CHECK(v.measure.snapshots->phase == 0.5);
  }
  SECTION("an override wins over the file and gap/height conflicts are still caught") {
    CHECK(parse_scene("[piston]\nfrequency = 30\n", "t.toml", {"piston.frequency=14"}).piston.frequency == 14);
    const InputError e = scene_rejection("[box]\ngap = 0.01\n", {"box.height=0.03"});
    CHECK(e.key() == "box.height");
  }
  SECTION("an invalid key") {
    CHECK(scene_rejection("", {"piston.frequncy=20"}).key() == "piston.frequncy");
    CHECK(scene_rejection("", {"pistn.frequency=20"}).key() == "pistn");
    CHECK_THAT(std::string(scene_rejection("", {"frequency=20"}).what()), Contains("SECTION.KEY"));
    CHECK_THAT(std::string(scene_rejection("", {"piston.frequency"}).what()), Contains("KEY=VALUE"));
    CHECK_THAT(std::string(scene_rejection("", {"=20"}).what()), Contains("KEY=VALUE"));
    CHECK(scene_rejection("[piston]\nfrequency = 20\n", {"piston.frequency.x=1"}).key() == "piston.frequency.x");
    CHECK(scene_rejection("", {"piston.frequency.x=1"}).key() == "piston.frequency");  // a table where a number goes
  }
  SECTION("an invalid value") {
    const InputError e = scene_rejection("", {"piston.frequency=-3"});
    CHECK(e.key() == "piston.frequency");
    CHECK_THAT(std::string(e.what()), Contains("1e-3 <= frequency <= 1e6"));
    CHECK(scene_rejection("", {"piston.frequency=fast"}).key() == "piston.frequency");
    CHECK(scene_rejection("", {"restitution.r0=1.2"}).key() == "restitution.r0");
    CHECK(scene_rejection("", {"measure.profiles.bins=0"}).key() == "measure.profiles.bins");
    CHECK(scene_rejection("", {"measure.profiles.bins=4.5"}).key() == "measure.profiles.bins");
    CHECK(scene_rejection("", {"piston.waveform=square"}).key() == "piston.waveform");
    // Switching the law drops the file's r0, v0, but an explicit r0 for a constant law is still wrong.
    CHECK(scene_rejection("", {"restitution.law=constant", "restitution.r0=0.9"}).key() == "restitution.r0");
    CHECK(scene_rejection("[restitution]\nlaw = \"constant\"\nr = 0.7\n", {"restitution.law=velocity-dependent",
                                                                          "restitution.r=0.5"}).key() == "restitution.r");
  }
}

TEST_CASE("scene_to_json and describe_scene carry the derived quantities", "[scene]") {
  const Scene s = parse_scene("[grains]\nlayers = 2\n[piston]\nfrequency = 20\n[gravity]\n", "t.toml");
  const auto j = scene_to_json(s);
  CHECK(j["derived"]["N"] == 200);
  CHECK(j["derived"]["V"].get<double>() == Approx(2.0).epsilon(1e-14));
  CHECK(j["derived"]["Gamma"].get<double>() == Approx(16 * 0.025 * 400 / 9.8).epsilon(1e-14));
  CHECK(j["derived"]["z_lid"].get<double>() == Approx(0.0125 + 0.004 + 0.015).epsilon(1e-14));
  CHECK(j["box"]["gap"].get<double>() == Approx(0.015).epsilon(1e-12));
  CHECK(j["restitution"]["law"] == "velocity-dependent");
  CHECK(j["gravity"]["g"] == 9.8);
  CHECK_FALSE(j.contains("rotation"));
  const std::string text = describe_scene(s);
  CHECK_THAT(text, Contains("200"));
  CHECK_THAT(text, Contains("Gamma"));
  CHECK_THAT(text, Contains("2 m/s"));
}
