// Movie frames in the scene and the result file (issue 16, `vgas plot --movie`): the key
// [measure] movie_frames, the frame times, and /movie in the HDF5 layout (docs/hdf5-layout.md).
#include "tests/support/temp_dir.hpp"
#include <catch2/catch.hpp>

#include "core/io/hdf5_util.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {

InputError rejection(const std::string& toml) {
  try {
    parse_scene(toml, "movie.toml", {});
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted a bad scene:\n" << toml);
  throw std::logic_error("unreachable");
}

// A known snapshot set: frames of different sizes and exact binary values that must come back.
std::vector<Snapshot> known_frames(int count) {
  std::vector<Snapshot> frames;
  for (int k = 0; k < count; ++k) {
    Snapshot s;
    s.time = 3.0 + k / 7.0, s.phase = k / static_cast<double>(count), s.piston_z = -0.0125 + 1e-3 * k / 3.0;
    for (int i = 0; i <= k % 4; ++i) s.x.push_back(0.2 * i / 9.0 + k * 1e-17), s.z.push_back(1.0 / (i + k + 3));
    frames.push_back(s);
  }
  return frames;
}

}  // namespace

TEST_CASE("[measure] movie_frames: default none, validated with file, key and range", "[scene][movie]") {
  CHECK(default_scene().measure.movie_frames == 0);
  CHECK(parse_scene("[measure]\nmovie_frames = 24\n", "movie.toml", {}).measure.movie_frames == 24);
  CHECK(default_scene({"measure.movie_frames=12"}).measure.movie_frames == 12);
  for (const std::string bad : {"-1", "501", "2.5", "\"24\""}) {
    INFO(bad);
    const InputError e = rejection("[measure]\nmovie_frames = " + bad + "\n");
    CHECK(e.file() == "movie.toml");
    CHECK(e.key() == "measure.movie_frames");
    CHECK(e.line() == 2);
    CHECK_THAT(std::string(e.what()), Contains("an integer in [0, 500]"));
  }
}

TEST_CASE("a scene without movie frames describes itself as before the key existed", "[scene][movie]") {
  // The scene's values go into every result file: 0 frames must add nothing there.
  CHECK_FALSE(scene_to_json(default_scene()).at("measure").contains("movie_frames"));
  CHECK(scene_to_json(default_scene({"measure.movie_frames=24"})).at("measure").at("movie_frames") == 24);
}

TEST_CASE("movie frames are due at evenly spaced phases of the cycle after the transient", "[scene][movie]") {
  for (const char* waveform : {"parabolic", "sine"}) {
    INFO(waveform);
    const Scene s = default_scene({"measure.movie_frames=8", "run.transient=5", std::string("piston.waveform=") + waveform});
    const PistonMotion motion = s.piston_motion();
    CHECK(s.movie_frame_time(0) >= 5 * s.period());
    CHECK(piston_position(motion, s.movie_frame_time(0)) == Approx(-0.5 * s.piston.stroke).margin(1e-12));
    for (int k = 0; k < 8; ++k) {
      const double phase = s.piston_phase(s.movie_frame_time(k));
      CHECK(std::min(std::abs(phase - k / 8.0), 1 - std::abs(phase - k / 8.0)) < 1e-9);
      if (k > 0) CHECK(s.movie_frame_time(k) - s.movie_frame_time(k - 1) == Approx(s.period() / 8));
    }
  }
}

TEST_CASE("movie frames round-trip through the result file bit for bit", "[result][movie]") {
  vgas_test::TempDir dir("movie_io");
  Result r;
  r.level = "dsmc";
  r.scene = default_scene({"measure.movie_frames=12"});
  r.movie = known_frames(12);
  r.snapshots = known_frames(2);  // snapshots and frames are kept apart
  r.snapshots[1].time = 99;
  write_result_file(dir / "m.h5", r);
  const Result back = read_result_file(dir / "m.h5");
  REQUIRE(back.movie.size() == 12);  // "10" and "11" sort before "2" in the file; the order is kept
  REQUIRE(back.snapshots.size() == 2);
  CHECK(back.snapshots[1].time == 99);
  CHECK(back.scene.measure.movie_frames == 12);
  for (std::size_t k = 0; k < 12; ++k) {
    INFO("frame " << k);
    CHECK(back.movie[k].time == r.movie[k].time);
    CHECK(back.movie[k].phase == r.movie[k].phase);
    CHECK(back.movie[k].piston_z == r.movie[k].piston_z);
    CHECK(back.movie[k].x == r.movie[k].x);
    CHECK(back.movie[k].z == r.movie[k].z);
  }
}

TEST_CASE("a result without movie frames has no /movie group", "[result][movie]") {
  vgas_test::TempDir dir("movie_none");
  Result r;
  r.level = "particles";
  r.scene = default_scene();
  r.snapshots = known_frames(1);
  write_result_file(dir / "r.h5", r);
  auto f = h5::open_file_readonly(dir / "r.h5");
  CHECK(h5::exists(f.id(), "snapshots"));
  CHECK_FALSE(h5::exists(f.id(), "movie"));
  CHECK(read_result_file(dir / "r.h5").movie.empty());
}
