// The DSMC level's movie frames (issue 16): k frames of the cycle after the transient, each at a
// time step within a step of phase j / k, the piston where the waveform puts it at that step's time; and
// they only observe: the run measures the same bit for bit with or without them.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/io/scene_io.hpp"
#include "dsmc/solve.hpp"
#include "tests/support/level_sections.hpp"
#include "tests/support/same_result.hpp"

using namespace vgas;

namespace {

const char* bed = "[grains]\nlayers = 0.5\n[gravity]\ng = 9.8\n[run]\ntransient = 6\ncycles = 20\n"
                  "[measure]\nsnapshots = { phase = 0.25, count = 2 }\nprofiles = { bins = 20 }\n";

Result run(const std::vector<std::string>& overrides) {
  Progress quiet;
  return dsmc::solve(parse_scene(bed, "movie", overrides, vgas_test::dsmc_only()), RunControl{}, quiet);
}

double phase_distance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1 - d);
}

}  // namespace

TEST_CASE("dsmc: movie frames near the asked phases of one cycle, the piston on its waveform", "[dsmc][movie]") {
  for (const char* waveform : {"parabolic", "sine"}) {
    INFO(waveform);
    const std::vector<std::string> set = {"measure.movie_frames=10", std::string("piston.waveform=") + waveform};
    const Scene s = parse_scene(bed, "movie", set, vgas_test::dsmc_only());
    const Result r = run(set);
    REQUIRE(r.movie.size() == 10);
    const PistonMotion motion = s.piston_motion();
    // The steps are at most period / steps_per_period long (200 by default), usually finer; a frame
    // is taken at the step nearest its time, within one step where the step length changes.
    const double step = 1.0 / dsmc::settings(s).steps_per_period;
    for (int k = 0; k < 10; ++k) {
      INFO("frame " << k);
      const Snapshot& f = r.movie[k];
      CHECK(std::abs(f.time - s.movie_frame_time(k)) <= step * s.period() * (1 + 1e-9));
      CHECK(phase_distance(f.phase, k / 10.0) <= step * (1 + 1e-9));
      CHECK(f.phase == s.piston_phase(f.time));
      CHECK(f.piston_z == piston_position(motion, f.time));
      CHECK(f.x.size() == r.movie[0].x.size());
      if (k > 0) CHECK(f.time > r.movie[k - 1].time);
    }
    CHECK(r.movie[0].piston_z == Approx(-0.5 * s.piston.stroke).margin(1e-3 * s.piston.stroke));
    CHECK(r.movie[5].piston_z == Approx(0.5 * s.piston.stroke).margin(1e-3 * s.piston.stroke));
  }
}

TEST_CASE("dsmc: movie frames change no measurement, and 0 frames is the run without the key", "[dsmc][movie]") {
  const Result plain = run({});
  const Result zero = run({"measure.movie_frames=0"});
  const Result with = run({"measure.movie_frames=12"});
  CHECK(plain.movie.empty());
  CHECK(zero.movie.empty());
  CHECK(with.movie.size() == 12);
  vgas_test::require_same_measurements(plain, zero);
  vgas_test::require_same_measurements(plain, with);
}
