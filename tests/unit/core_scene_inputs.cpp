// Scene inputs refused early and clearly (core/io/scene_io.cpp; issue 14): paths that are not scene
// files, endless streams, disk counts that overflow, --set values blamed on --set.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {

// The InputError a call throws (fails the test if it throws nothing).
template <class F>
InputError error_of(F&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError");
  return InputError("", "", "");
}

}  // namespace

TEST_CASE("a scene path that is a directory is refused (it used to run the defaults)", "[scene]") {
  const auto dir = std::filesystem::temp_directory_path();
  const InputError e = error_of([&] { load_scene(dir.string()); });
  CHECK(e.file() == dir.string());
  CHECK_THAT(e.what(), Contains("is a directory"));
}

TEST_CASE("a never-ending stream as the scene stops at 1 MiB", "[scene]") {
  const InputError e = error_of([] { load_scene("/dev/zero"); });
  CHECK(e.file() == "/dev/zero");
  CHECK_THAT(e.what(), Contains("1 MiB"));
}

TEST_CASE("a missing scene file names the file and the reason", "[scene]") {
  const InputError e = error_of([] { load_scene("/no/such/scene.toml"); });
  CHECK(e.file() == "/no/such/scene.toml");
  CHECK_THAT(e.what(), Contains("No such file"));
}

TEST_CASE("disk counts beyond 32 bits are refused, naming the larger factor", "[scene]") {
  // 3e9 layers in a 0.2 m box: N = 3e11 wrapped to a small int before.
  const InputError layers = error_of([] { parse_scene("[grains]\nlayers = 3e9\n[box]\nheight = 1e8\n", "big.toml"); });
  CHECK(layers.key() == "grains.layers");
  CHECK_THAT(layers.what(), Contains("2^31 - 1"));
  CHECK_THAT(layers.what(), Contains("3e+11"));
  const InputError width = error_of([] { parse_scene("[box]\nwidth = 1e7\n", "wide.toml"); });
  CHECK(width.key() == "box.width");
  CHECK_THAT(width.what(), Contains("5e+09"));
  // Just below the limit is still a valid scene as far as counting goes.
  CHECK_NOTHROW(parse_scene("[box]\nwidth = 2000\n", "ok.toml"));
}

TEST_CASE("a bad --set value is blamed on --set, not on the scene file", "[scene]") {
  const std::string text = "[piston]\nfrequency = 20\n";
  const InputError range = error_of([&] { parse_scene(text, "scene.toml", {"piston.frequency=-14"}); });
  CHECK(range.file() == "--set");
  CHECK(range.key() == "piston.frequency");
  CHECK_THAT(range.what(), Contains("allowed"));
  const InputError unknown = error_of([&] { parse_scene(text, "scene.toml", {"piston.frequncy = 3"}); });
  CHECK(unknown.file() == "--set");
  CHECK(unknown.key() == "piston.frequncy");
  // A bad value in the file is still the file's.
  const InputError in_file = error_of([] { parse_scene("[piston]\nfrequency = -1\n", "scene.toml", {"grains.layers=2"}); });
  CHECK(in_file.file() == "scene.toml");
  CHECK(in_file.line() == 2);
}

TEST_CASE("an absurd frequency is refused by the scene, not inside a level", "[scene]") {
  const InputError f = error_of([] { parse_scene("[piston]\nfrequency = 1e12\n", "fast.toml"); });
  CHECK(f.key() == "piston.frequency");
  CHECK_THAT(f.what(), Contains("<= 1e6"));
  // 2e4 Hz with a 2.5 cm stroke: V = 2000 m/s
  const InputError v = error_of([] { parse_scene("[piston]\nfrequency = 2e4\n", "fast.toml"); });
  CHECK(v.key() == "piston.frequency");
  CHECK_THAT(v.what(), Contains("V = 2000 m/s"));
  CHECK_NOTHROW(parse_scene("[piston]\nfrequency = 400\nstroke = 0.00025\n", "ultrasound.toml"));
}
