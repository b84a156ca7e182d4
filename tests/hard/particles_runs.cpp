// Hard cases of the particle engine: every shipped scene runs without overlap and stays in the
// box; the same seed gives identical results; the Zeno guard stops a collapsing run with a message
// instead of hanging; run control (rel_error with its cap, wall time, cancellation).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;

namespace {
Result run(const Scene& s, const RunControl& c = RunControl{}) {
  Progress quiet;
  return particles::solve(s, c, quiet);
}
}  // namespace

TEST_CASE("particles: every shipped scene runs with no overlap and nobody outside the box", "[particles][hard][slow]") {
  const std::filesystem::path dir = std::filesystem::path(VGAS_SOURCE_DIR) / "data" / "scenes";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    const Scene s = load_scene(entry.path().string(), {"run.cycles=100", "run.transient=20", "run.batches=4"}, vgas_test::particles_only());
    const Result r = run(s);
    INFO(entry.path().filename().string() << ": " << (r.messages.count("stopped") ? r.messages.at("stopped") : "complete")
                                          << ", events " << r.cost.events);
    CHECK(r.diagnostics.at("max_overlap_over_d") <= 1e-9);
    CHECK(r.diagnostics.at("max_outside_over_d") <= 1e-9);
    CHECK(r.cost.events > 0);
    ++count;
  }
  CHECK(count >= 5);
}

TEST_CASE("particles: the same seed gives identical results, another seed different ones", "[particles][hard]") {
  const Scene s = default_scene({"run.cycles=10", "run.transient=2", "run.batches=5"}, vgas_test::particles_only());
  const Result a = run(s), b = run(s);
  const Result c = run(default_scene({"run.cycles=10", "run.transient=2", "run.batches=5", "run.seed=7"}, vgas_test::particles_only()));
  for (auto& [name, e] : a.observables) {
    CHECK(e.value == b.get(name).value);
    CHECK(e.stderr_ == b.get(name).stderr_);
  }
  CHECK(a.cost.events == b.cost.events);
  CHECK(a.get(obs::pressure).value != c.get(obs::pressure).value);
}

// One inelastic disk on a piston at rest under gravity: a Zeno cascade without the TC model.
const char* const bouncing_disk = R"(
[box]
width = 0.01
height = 0.02
[grains]
layers = 0.2
[piston]
stroke = 0
frequency = 10
[gravity]
g = 9.8
[restitution]
law = "constant"
r = 0.5
[run]
cycles = 100
transient = 0
batches = 2
max_events_per_disk_cycle = 10000
)";

TEST_CASE("particles: the Zeno guard stops a disk pinned to the floor and says so", "[particles][hard]") {
  // One inelastic disk bouncing on a piston at rest under gravity: infinitely many bounces in a
  // finite time (a Zeno cascade). The run must stop, flagged incomplete, naming the cause.
  const Scene s = parse_scene(bouncing_disk, "zeno", {}, vgas_test::particles_only());
  REQUIRE(s.disk_count() == 1);
  const Result r = run(s);
  CHECK_FALSE(r.complete);
  REQUIRE(r.messages.count("stopped") == 1);
  INFO(r.messages.at("stopped"));
  CHECK(r.messages.at("stopped").find("pinned to the piston") != std::string::npos);
  CHECK(r.messages.at("stopped").find("[tc]") != std::string::npos);
  CHECK(r.diagnostics.at("max_overlap_over_d") <= 1e-9);
}

TEST_CASE("particles: the TC model turns the same cascade into elastic bounces", "[particles][hard]") {
  const Scene s = parse_scene(bouncing_disk, "tc", {"tc.time=1e-3", "run.cycles=10"}, vgas_test::particles_only());
  const Result r = run(s);
  CHECK(r.complete);
  CHECK(r.diagnostics.at("tc_activations") > 0);
}

TEST_CASE("particles: rel_error stops when P is precise enough, and the cap is reported", "[particles][hard]") {
  const Scene loose = default_scene({"run.rel_error=0.05", "run.transient=5", "run.batches=5", "run.max_cycles=400"}, vgas_test::particles_only());
  const Result a = run(loose);
  CHECK(a.complete);
  CHECK(a.get(obs::pressure).relative_error() <= 0.05);
  CHECK(a.diagnostics.at("measured_cycles") < 400);
  const Scene capped = default_scene({"run.rel_error=1e-5", "run.transient=2", "run.batches=5", "run.max_cycles=12"}, vgas_test::particles_only());
  const Result b = run(capped);
  CHECK(b.diagnostics.at("measured_cycles") == 12);
  CHECK(b.messages.count("cap") == 1);
}

TEST_CASE("particles: wall time and cancellation stop a run, flagged incomplete", "[particles][hard]") {
  const Scene s = default_scene({"run.cycles=100000", "run.transient=0"}, vgas_test::particles_only());
  RunControl c;
  c.wall_time = 0.3;
  const Result a = run(s, c);
  CHECK_FALSE(a.complete);
  CHECK(a.messages.at("stopped").find("wall time") != std::string::npos);
  RunControl k;
  int polls = 0;
  k.cancelled = [&polls] { return ++polls > 3; };
  const Result b = run(s, k);
  CHECK_FALSE(b.complete);
  CHECK(b.messages.at("stopped").find("cancelled") != std::string::npos);
}

TEST_CASE("particles: every combination of effects and both waveforms run cleanly", "[particles][hard]") {
  int runs = 0;
  for (const char* waveform : {"parabolic", "sine"})
    for (bool gravity : {false, true})
      for (bool rotation : {false, true})
        for (bool tc : {false, true})
          for (const char* law : {"law = \"constant\"\nr = 0.9\n", "law = \"velocity-dependent\"\n"})
            for (const char* wall : {"", "[wall_restitution]\nlaw = \"constant\"\nr = 0.8\n"}) {
              std::string text = std::string("[grains]\nlayers = 1\n[piston]\nfrequency = 25\nwaveform = \"") + waveform +
                                 "\"\n[restitution]\n" + law + wall +
                                 "[run]\ncycles = 4\ntransient = 1\nbatches = 2\n[measure]\nprofiles = { bins = 20, phase_bins = 2 }\n"
                                 "snapshots = { phase = 0.5, count = 1 }\nclustering = true\ntime_series = { interval = 0.01 }\n";
              if (gravity) text += "[gravity]\ng = 9.8\n";
              if (rotation) text += "[rotation]\ntangential = 0.3\ninertia = 0.4\n";
              if (tc) text += "[tc]\ntime = 1e-5\n";
              const Result r = run(parse_scene(text, "combination", {}, vgas_test::particles_only()));
              INFO(text);
              CHECK(r.complete);
              CHECK(r.diagnostics.at("max_overlap_over_d") <= 1e-9);
              CHECK(r.get(obs::pressure).known());
              CHECK(r.profiles.size() == 3);
              CHECK(r.snapshots.size() == 1);
              CHECK(r.get("clustering_contrast").known());
              CHECK(std::abs(r.diagnostics.at("energy_identity_residual")) < 1e-9);
              ++runs;
            }
  CHECK(runs == 64);
}

TEST_CASE("particles: the shipped hard cases stop or finish cleanly", "[particles][hard]") {
  const std::filesystem::path dir = std::filesystem::path(VGAS_SOURCE_DIR) / "data" / "scenes" / "hard";
  REQUIRE(std::filesystem::exists(dir));  // shipped with the source: a missing folder is a failure, not a skip
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    ++scenes;
    const Scene s = load_scene(entry.path().string(), {"run.wall_time=60"}, vgas_test::particles_only());
    const Result r = run(s);
    INFO(entry.path().filename().string() << ": " << (r.messages.count("stopped") ? r.messages.at("stopped") : "complete"));
    CHECK(r.diagnostics.at("max_overlap_over_d") <= 1e-9);
    if (!r.complete) CHECK(r.messages.at("stopped").find("Zeno guard") != std::string::npos);
    for (auto& [name, e] : r.observables) {
      CHECK(std::isfinite(e.value));
      if (name.rfind("T_", 0) == 0) CHECK(e.value >= 0);
    }
  }
  CHECK(scenes >= 10);  // the ten shipped in data/scenes/hard/
  // Inelastic collapse: stopped by the guard without the TC model, run to the end with it.
  const std::string collapse = (dir / "inelastic_collapse.toml").string();
  REQUIRE(std::filesystem::exists(collapse));
  {
    const Result a = run(load_scene(collapse, {}, vgas_test::particles_only()));
    CHECK_FALSE(a.complete);
    CHECK(a.messages.at("stopped").find("inelastic collapse") != std::string::npos);
    const Result b = run(load_scene(collapse, {"tc.time=1e-5"}, vgas_test::particles_only()));
    CHECK(b.complete);
    CHECK(b.diagnostics.at("tc_activations") > 0);
  }
}
