// The neighbour structures of the particle engine (docs/particles.md, "Neighbour structures"):
// the [particles] neighbours key, the automatic choice on a dilute and a dense scene, the geometry
// the lists rely on, and the same scene on both structures agreeing within its errors. The cases
// tagged [lists] run the list engines, built only with VGAS_NEIGHBOUR_LISTS=ON: without them ctest
// lists those cases as not run (tests/CMakeLists.txt), and the refusal of "lists" is tested instead.
#include <catch2/catch.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "particles/neighbour_choice.hpp"
#include "particles/neighbour_lists.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"

using namespace vgas;
using namespace vgas::particles;

namespace {
// The bench's elastic gas: N disks at area fraction phi in a square box.
std::string gas(double phi, int N, int cycles) {
  const double d = 0.002, L = std::sqrt(N * std::acos(-1.0) / 4 * d * d / phi), layers = N * d / L;
  return fmt::format("[box]\nwidth = {}\ngap = {}\n[grains]\nlayers = {}\n[piston]\nfrequency = 20\nstroke = 0\n"
                     "[restitution]\nlaw = \"constant\"\nr = 1\n[initial]\nregion = \"box\"\n"
                     "[run]\ncycles = {}\ntransient = 2\nbatches = {}\n",
                     L, L - layers * d, layers, cycles, cycles >= 20 ? 10 : 2);
}
Result run(const std::string& text, const std::vector<std::string>& overrides = {}) {
  Progress quiet;
  return particles::solve(parse_scene(text, "test", overrides, vgas_test::particles_only()), RunControl{}, quiet);
}
double separation(const Estimate& a, const Estimate& b) {
  return std::abs(a.value - b.value) / std::hypot(a.stderr_, b.stderr_);
}
}  // namespace

TEST_CASE("particles.neighbours: auto, cells or lists, anything else refused naming file, key and values",
          "[particles][unit]") {
  const std::string base = gas(0.3, 100, 4);
  CHECK(particles::settings(parse_scene(base, "s.toml", {}, vgas_test::particles_only())).neighbours == particles::Settings::Neighbours::automatic);
  if constexpr (neighbour_lists_built) {
    CHECK(particles::settings(parse_scene(base + "[particles]\nneighbours = \"lists\"\n", "s.toml", {}, vgas_test::particles_only())).neighbours ==
          particles::Settings::Neighbours::lists);
  } else {
    // A build without the list engines refuses the word, naming the file, the line, the key and the option.
    try {
      parse_scene(base + "[particles]\nneighbours = \"lists\"\n", "s.toml", {}, vgas_test::particles_only());
      FAIL("accepted neighbours = \"lists\" in a build without the list engines");
    } catch (const InputError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(e.file() == "s.toml");
      CHECK(e.key() == "particles.neighbours");
      CHECK(e.line() > 0);
      CHECK(what.find("VGAS_NEIGHBOUR_LISTS=ON") != std::string::npos);
      CHECK(what.find("allowed in this build: \"auto\", \"cells\"") != std::string::npos);
    }
    // --set is blamed as such; a Scene switched to lists in code is refused when it runs.
    try {
      parse_scene(base, "s.toml", {"particles.neighbours=lists"}, vgas_test::particles_only());
      FAIL("accepted --set particles.neighbours=lists in a build without the list engines");
    } catch (const InputError& e) {
      CHECK(e.file() == "--set");
      CHECK(e.key() == "particles.neighbours");
    }
    Scene in_code = parse_scene(base, "s.toml", {}, vgas_test::particles_only());
    particles::settings(in_code).neighbours = particles::Settings::Neighbours::lists;
    Progress quiet;
    try {
      particles::solve(in_code, RunControl{}, quiet);
      FAIL("ran lists in a build without the list engines");
    } catch (const InputError& e) {
      CHECK(e.key() == "particles.neighbours");
      CHECK(std::string(e.what()).find("VGAS_NEIGHBOUR_LISTS=ON") != std::string::npos);
    }
  }
  CHECK(particles::settings(parse_scene(base, "s.toml", {"particles.neighbours=cells"}, vgas_test::particles_only())).neighbours ==
        particles::Settings::Neighbours::cells);
  try {
    parse_scene(base + "[particles]\nneighbours = \"verlet\"\n", "s.toml", {}, vgas_test::particles_only());
    FAIL("accepted neighbours = \"verlet\"");
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("s.toml") != std::string::npos);
    CHECK(what.find("particles.neighbours") != std::string::npos);
    CHECK(what.find("\"auto\", \"cells\", \"lists\"") != std::string::npos);
  }
  CHECK_THROWS_AS(parse_scene(base + "[particles]\nshell = 0.1\n", "s.toml", {}, vgas_test::particles_only()), InputError);
}

TEST_CASE("the automatic choice: cells in a dilute gas, a dense gas and a vibrated bed (measured faster)",
          "[particles][unit]") {
  const Scene dilute = parse_scene(gas(0.05, 300, 4), "test", {}, vgas_test::particles_only());
  const Scene dense = parse_scene(gas(0.7, 300, 4), "test", {}, vgas_test::particles_only());
  const Scene bed = parse_scene("[grains]\nlayers = 10\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n", "test", {}, vgas_test::particles_only());
  CHECK_FALSE(use_neighbour_lists(dilute));
  CHECK_FALSE(use_neighbour_lists(dense));
  CHECK_FALSE(use_neighbour_lists(bed));
  // The override wins, and the run reports what it used.
  CHECK_FALSE(use_neighbour_lists(parse_scene(gas(0.7, 300, 4), "test", {"particles.neighbours=cells"}, vgas_test::particles_only())));
  CHECK(run(gas(0.05, 100, 3)).diagnostics.at("neighbour_lists") == 0);
  CHECK(run(gas(0.7, 100, 3)).diagnostics.at("neighbour_lists") == 0);
}

TEST_CASE("neighbours = lists wins over the automatic choice, and the run reports it", "[particles][unit][lists]") {
  CHECK(use_neighbour_lists(parse_scene(gas(0.05, 300, 4), "test", {"particles.neighbours=lists"}, vgas_test::particles_only())));
  CHECK(run(gas(0.7, 100, 3), {"particles.neighbours=lists"}).diagnostics.at("neighbour_lists") == 1);
}

TEST_CASE("neighbour lists: disks in their shells touch only if their anchors could_touch, and lists grow",
          "[particles][unit]") {
  const double d = 1.0, s = shell_for(d, 100.0);
  const NeighbourLists lists(1, d, s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200000; ++k) {
    // Two anchors and one position of each disk inside its square shell.
    const double ax = 2.0 * u(rng), az = 2.0 * u(rng);
    const double x1 = s * u(rng), z1 = s * u(rng), x2 = ax + s * u(rng), z2 = az + s * u(rng);
    if (std::hypot(x2 - x1, z2 - z1) < d) REQUIRE(lists.could_touch(ax, az));
  }
  // Lists grow past their first block and keep their entries.
  NeighbourLists grown(3, d, s);
  for (int j = 0; j < 40; ++j) grown.add(1, j), grown.add(2, 100 + j);
  grown.remove(1, 7);
  CHECK(grown.size(0) == 0);
  CHECK(grown.size(1) == 39);
  CHECK(std::find(grown.begin(1), grown.end(1), 7) == grown.end(1));
  CHECK(*grown.begin(2) == 100);
  CHECK(*(grown.end(2) - 1) == 139);
}

TEST_CASE("cells and lists: the same scene gives the same statistics within errors", "[particles][unit][lists]") {
  // A dense elastic gas and a vibrated bed (gravity, r(v), piston and lid): event order differs
  // between the structures (round-off), so trajectories part; the observables agree within errors.
  const std::string bed = "[grains]\nlayers = 3\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n"
                          "[restitution]\nlaw = \"velocity-dependent\"\n[run]\ncycles = 120\ntransient = 20\nbatches = 20\n";
  for (const std::string& text : {gas(0.6, 300, 60), bed}) {
    const Result cells = run(text, {"particles.neighbours=cells"});
    const Result lists = run(text, {"particles.neighbours=lists"});
    REQUIRE(cells.complete);
    REQUIRE(lists.complete);
    CHECK(lists.diagnostics.at("neighbour_lists") == 1);
    for (auto name : {obs::pressure, obs::T_total, obs::lid_rate}) {
      INFO(name << ": cells " << cells.get(name).value << " +- " << cells.get(name).stderr_ << ", lists "
                << lists.get(name).value << " +- " << lists.get(name).stderr_);
      CHECK(separation(cells.get(name), lists.get(name)) < 3.5);
    }
  }
}
