// The particle level's movie frames (issue 16): [measure] movie_frames = k gives k frames of the
// cycle after the transient, at phases j / k with the piston where the waveform puts it, and they
// only observe: the run measures the same bit for bit with or without them.
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"
#include "tests/support/same_result.hpp"

using namespace vgas;

namespace {

const char* bed = "[grains]\nlayers = 0.5\n[gravity]\ng = 9.8\n[run]\ntransient = 10\ncycles = 20\n"
                  "[measure]\nsnapshots = { phase = 0.25, count = 2 }\nprofiles = { bins = 20 }\n";

Result run(const std::vector<std::string>& overrides) {
  Progress quiet;
  return particles::solve(parse_scene(bed, "movie", overrides, vgas_test::particles_only()), RunControl{}, quiet);
}

}  // namespace

TEST_CASE("particles: movie frames at the asked phases of one cycle, the piston on its waveform", "[particles][movie]") {
  for (const char* waveform : {"parabolic", "sine"}) {
    INFO(waveform);
    const std::vector<std::string> set = {"measure.movie_frames=8", std::string("piston.waveform=") + waveform};
    const Scene s = parse_scene(bed, "movie", set, vgas_test::particles_only());
    const Result r = run(set);
    REQUIRE(r.movie.size() == 8);
    const PistonMotion motion = s.piston_motion();
    const double radius = 0.5 * s.grains.diameter;
    for (int k = 0; k < 8; ++k) {
      INFO("frame " << k);
      const Snapshot& f = r.movie[k];
      CHECK(f.time == Approx(s.movie_frame_time(k)).epsilon(1e-14));
      CHECK(f.phase == k / 8.0);
      CHECK(f.piston_z == Approx(piston_position(motion, f.time)).margin(1e-15));
      REQUIRE(f.x.size() == static_cast<std::size_t>(s.disk_count()));
      for (std::size_t i = 0; i < f.x.size(); ++i) {
        CHECK(f.x[i] >= 0);
        CHECK(f.x[i] < s.box.width);
        CHECK(f.z[i] >= f.piston_z + radius * (1 - 1e-9));
        CHECK(f.z[i] <= s.lid_height() - radius * (1 - 1e-9));
      }
    }
    // One whole stroke: lowest at the first frame, highest half a cycle later.
    CHECK(r.movie[0].piston_z == Approx(-0.5 * s.piston.stroke).margin(1e-12));
    CHECK(r.movie[4].piston_z == Approx(0.5 * s.piston.stroke).margin(1e-12));
    // The bed moves between frames.
    CHECK(r.movie[0].z != r.movie[4].z);
  }
}

TEST_CASE("particles: movie frames change no measurement, and 0 frames is the run without the key", "[particles][movie]") {
  const Result plain = run({});
  const Result zero = run({"measure.movie_frames=0"});
  const Result with = run({"measure.movie_frames=12"});
  CHECK(plain.movie.empty());
  CHECK(zero.movie.empty());
  CHECK(with.movie.size() == 12);
  vgas_test::require_same_measurements(plain, zero);
  vgas_test::require_same_measurements(plain, with);
}
