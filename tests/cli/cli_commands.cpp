// The `vgas` command line (docs/architecture.md, "Errors"): exit 0 on success, 2 on bad input with a message
// naming the key. Runs the built executable (VGAS_EXE) from the repository root.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

using cli_test::Outcome;
Outcome vgas(const std::string& args) { return cli_test::run_vgas(args); }

std::vector<fs::path> scenes_in(const fs::path& dir, bool broken) {
  std::vector<fs::path> out;
  for (auto& e : fs::recursive_directory_iterator(fs::path(VGAS_SOURCE_DIR) / dir)) {
    if (e.path().extension() != ".toml") continue;
    const bool in_broken = e.path().parent_path().filename() == "broken";
    if (in_broken == broken) out.push_back(fs::relative(e.path(), VGAS_SOURCE_DIR));
  }
  return out;
}

// A broken scene states what the error must name on its first line: "# expect: KEY".
std::string expected_in(const fs::path& scene) {
  std::ifstream in(fs::path(VGAS_SOURCE_DIR) / scene);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  return first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : std::string();
}

}  // namespace

TEST_CASE("vgas check accepts every shipped scene", "[cli]") {
  const auto scenes = scenes_in("data/scenes", false);
  REQUIRE(scenes.size() >= 10);
  for (auto& scene : scenes) {
    INFO(scene.string());
    const Outcome o = vgas("check '" + scene.string() + "'");
    INFO(o.output);
    CHECK(o.status == 0);
    CHECK_THAT(o.output, Contains("disks N"));
    CHECK_THAT(o.output, Contains("max piston speed V"));
  }
  const Outcome embedded = vgas("check");
  CHECK(embedded.status == 0);
  CHECK_THAT(embedded.output, Contains("<embedded default>"));
}

TEST_CASE("vgas check rejects broken scenes with exit 2, naming the key", "[cli]") {
  const auto scenes = scenes_in("data/scenes/broken", true);
  REQUIRE(scenes.size() >= 6);
  for (auto& scene : scenes) {
    const std::string expected = expected_in(scene);
    INFO(scene.string() << " (expects " << expected << ")");
    REQUIRE_FALSE(expected.empty());
    const Outcome o = vgas("check '" + scene.string() + "'");
    INFO(o.output);
    CHECK(o.status == 2);
    CHECK_THAT(o.output, Contains("error"));
    CHECK_THAT(o.output, Contains(expected));
    CHECK_THAT(o.output, Contains(scene.filename().string()));
  }
  const Outcome missing = vgas("check data/scenes/no_such_scene.toml");
  CHECK(missing.status == 2);
  CHECK_THAT(missing.output, Contains("no_such_scene.toml"));
}

TEST_CASE("vgas check --set", "[cli]") {
  const Outcome ok = vgas("check data/scenes/default.toml --set piston.frequency=14 --set grains.layers=3");
  INFO(ok.output);
  CHECK(ok.status == 0);
  CHECK_THAT(ok.output, Contains("f = 14 Hz"));
  CHECK_THAT(ok.output, Contains("300"));
  const Outcome inline_key = vgas("check --set measure.profiles.bins=40");
  CHECK(inline_key.status == 0);
  CHECK_THAT(inline_key.output, Contains("40 bins"));

  const Outcome bad_key = vgas("check data/scenes/default.toml --set piston.frequncy=14");
  INFO(bad_key.output);
  CHECK(bad_key.status == 2);
  CHECK_THAT(bad_key.output, Contains("piston.frequncy"));
  const Outcome bad_section = vgas("check --set pistn.frequency=14");
  CHECK(bad_section.status == 2);
  CHECK_THAT(bad_section.output, Contains("pistn"));
  const Outcome bad_value = vgas("check --set piston.frequency=-14");
  CHECK(bad_value.status == 2);
  CHECK_THAT(bad_value.output, Contains("piston.frequency"));
  CHECK_THAT(bad_value.output, Contains("allowed"));
  const Outcome no_value = vgas("check --set piston.frequency");
  CHECK(no_value.status == 2);
}

TEST_CASE("every subcommand's --help exits 0", "[cli]") {
  for (const char* sub : {"", "check", "run", "scan", "compare", "paper", "accuracy", "bench", "plot"}) {
    INFO("vgas " << sub << " --help");
    const Outcome o = vgas(std::string(sub) + " --help");
    CHECK(o.status == 0);
    CHECK_THAT(o.output, Contains("Usage") || Contains("usage") || Contains("OPTIONS") || Contains("Options"));
  }
}

TEST_CASE("bad command lines exit 2", "[cli]") {
  CHECK(vgas("").status == 2);              // a subcommand is required
  CHECK(vgas("frobnicate").status == 2);    // unknown subcommand
  CHECK(vgas("check --no-such-flag").status == 2);
  const Outcome run = vgas("run --level bogus");
  INFO(run.output);
  CHECK(run.status == 2);
  CHECK_THAT(run.output, Contains("bogus"));
  const Outcome bench = vgas("bench bogus");
  CHECK(bench.status == 2);
  CHECK_THAT(bench.output, Contains("bogus"));
  // A level's benchmark takes no scene: refused before any row runs (bench particles once ran and
  // ignored it).
  const Outcome bench_scene = vgas("bench particles data/scenes/default.toml");
  CHECK(bench_scene.status == 2);
  CHECK_THAT(bench_scene.output, Contains("only `bench lammps` takes a scene"));
  const Outcome scan_levels = vgas("scan data/scenes/default.toml --levels bogus --out /nonexistent/x.h5");
  CHECK(scan_levels.status == 2);
  const Outcome scan_freq = vgas("scan data/scenes/default.toml --freq 30:10:2 --out /nonexistent/x.h5");
  CHECK(scan_freq.status == 2);
  CHECK_THAT(scan_freq.output, Contains("--freq"));
  const Outcome scan_layers = vgas("scan data/scenes/default.toml --layers abc --out /nonexistent/x.h5");
  CHECK(scan_layers.status == 2);
  CHECK_THAT(scan_layers.output, Contains("--layers"));
  const Outcome run_broken = vgas("run data/scenes/broken/unknown_key.toml --level particles");
  CHECK(run_broken.status == 2);
  CHECK_THAT(run_broken.output, Contains("box.widht"));
}
