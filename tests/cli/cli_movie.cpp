// `vgas run` with [measure] movie_frames, then `vgas plot F.h5 --movie` (issue 16): a looping GIF of
// one vibration cycle, one image per frame; a result without frames is bad input (exit 2).
#include "tests/support/temp_dir.hpp"
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/support/cli_run.hpp"
#include "tests/support/gif_frames.hpp"

using Catch::Matchers::Contains;
using cli_test::run_vgas;

namespace {
// A few milliseconds of a half-layer bed.
const std::string movie_quick = " -q --set grains.layers=0.5 --set run.cycles=4 --set run.transient=1 --set run.batches=2 ";
}  // namespace

TEST_CASE("vgas plot --movie draws the frames of a run as one GIF", "[cli][movie]") {
  vgas_test::TempDir dir("cli_movie");
  for (const char* level : {"particles", "dsmc"}) {
    INFO(level);
    const std::string h5 = dir / (std::string(level) + ".h5");
    const auto ran = run_vgas("run --level " + std::string(level) + movie_quick + "--set measure.movie_frames=6 --out " + h5);
    REQUIRE(ran.status == 0);
    const auto drawn = run_vgas("plot " + h5 + " --movie");
    INFO(drawn.output);
    REQUIRE(drawn.status == 0);
    CHECK_THAT(drawn.output, Contains(std::string(level) + "_movie.gif  (6 frames of one cycle)"));
    const vgas_test::GifInfo gif = vgas_test::read_gif_info(dir / (std::string(level) + "_movie.gif"));
    CHECK(gif.valid);
    CHECK(gif.frames == 6);
  }
  // --out names the GIF.
  REQUIRE(run_vgas("plot " + dir / "particles.h5" + " --movie --out " + dir / "cycle.gif").status == 0);
  CHECK(vgas_test::read_gif_info(dir / "cycle.gif").frames == 6);
}

TEST_CASE("vgas plot --movie on a result without frames exits 2, naming the key", "[cli][movie]") {
  vgas_test::TempDir dir("cli_movie_none");
  REQUIRE(run_vgas("run" + movie_quick + "--out " + dir / "plain.h5").status == 0);
  const auto refused = run_vgas("plot " + dir / "plain.h5" + " --movie");
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output, Contains("plain.h5"));
  CHECK_THAT(refused.output, Contains("--movie"));
  CHECK_THAT(refused.output, Contains("[measure] movie_frames"));
  CHECK_FALSE(std::filesystem::exists(dir / "plain_movie.gif"));
  CHECK(run_vgas("plot " + dir / "plain.h5" + " --movie --xyz " + dir / "f.xyz").status == 2);
  const auto bad = run_vgas("run" + movie_quick + "--set measure.movie_frames=1000");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Contains("measure.movie_frames"));
  CHECK_THAT(bad.output, Contains("[0, 500]"));
}
