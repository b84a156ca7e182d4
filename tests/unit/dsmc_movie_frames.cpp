// The DSMC level's movie frames (issue 16): k frames of the cycle after the transient, each at the
// exact time of phase j / k (the disks streamed there on a copy), the piston where the waveform puts
// it then; and they only observe: the run measures the same bit for bit with or without them.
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

TEST_CASE("dsmc: movie frames at the asked phases of one cycle, the piston on its waveform", "[dsmc][movie]") {
  for (const char* waveform : {"parabolic", "sine"}) {
    INFO(waveform);
    const std::vector<std::string> set = {"measure.movie_frames=10", std::string("piston.waveform=") + waveform};
    const Scene s = parse_scene(bed, "movie", set, vgas_test::dsmc_only());
    const Result r = run(set);
    REQUIRE(r.movie.size() == 10);
    const PistonMotion motion = s.piston_motion();
    const double radius = 0.5 * s.grains.diameter;
    // At the schedule's exact times (core/run/run_schedule.hpp), the disks streamed there.
    for (int k = 0; k < 10; ++k) {
      INFO("frame " << k);
      const Snapshot& f = r.movie[k];
      CHECK(f.time == Approx(s.movie_frame_time(k)).epsilon(1e-14));
      CHECK(f.phase == k / 10.0);
      CHECK(phase_distance(s.piston_phase(f.time), k / 10.0) < 1e-12);
      CHECK(f.piston_z == piston_position(motion, f.time));
      REQUIRE(f.x.size() == r.movie[0].x.size());
      for (std::size_t i = 0; i < f.x.size(); ++i) {
        CHECK(f.x[i] >= 0);
        CHECK(f.x[i] < s.box.width);
        CHECK(f.z[i] >= f.piston_z + radius * (1 - 1e-9));
        CHECK(f.z[i] <= s.lid_height() - radius * (1 - 1e-9));
      }
      if (k > 0) CHECK(f.time > r.movie[k - 1].time);
    }
    CHECK(r.movie[0].piston_z == Approx(-0.5 * s.piston.stroke).margin(1e-12));
    CHECK(r.movie[5].piston_z == Approx(0.5 * s.piston.stroke).margin(1e-12));
    CHECK(r.movie[0].z != r.movie[5].z);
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

TEST_CASE("dsmc: the reads at exact times change no measurement and no other read", "[dsmc][movie]") {
  // Each reads a copy of the disks streamed from the step's start to its time (dsmc/vibrated_box.hpp,
  // state_at): the profiles and snapshots are the same bit for bit with a time series and movie frames.
  const Result plain = run({});
  Result with = run({"measure.time_series.interval=0.0013", "measure.movie_frames=7"});
  CHECK(plain.time_series.t.empty());
  CHECK(with.time_series.t.size() > 300);
  CHECK(with.movie.size() == 7);
  REQUIRE(plain.snapshots.size() == 2);
  with.time_series = TimeSeries{};
  vgas_test::require_same_measurements(plain, with);
}
