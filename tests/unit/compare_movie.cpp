// The movie writer (issue 16, `vgas plot --movie`, compare/movie_figure.hpp): a known set of frames
// becomes one looping GIF with one image per frame, the box to scale, and data and a script beside
// it that hold the frames' disks and pistons exactly as given.
#include "compare/levels.hpp"
#include "tests/support/temp_dir.hpp"
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "compare/movie_figure.hpp"
#include "compare/snapshot_figure.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "tests/support/gif_frames.hpp"
#include "tests/support/read_text.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {

// Six frames of a small bed, the piston moving through one stroke; no disk near an edge, so each
// frame's block has exactly its disks.
Result known_movie() {
  Result r;
  r.level = "particles";
  r.scene = default_scene({"grains.layers=0.1", "measure.movie_frames=6"}, compare::scene_sections());
  const PistonMotion motion = r.scene.piston_motion();
  for (int k = 0; k < 6; ++k) {
    Snapshot s;
    s.time = r.scene.movie_frame_time(k), s.phase = k / 6.0, s.piston_z = piston_position(motion, s.time);
    for (int i = 0; i < 10; ++i) s.x.push_back(0.01 + 0.018 * i), s.z.push_back(s.piston_z + 0.001 + 0.0005 * ((i + k) % 5));
    r.movie.push_back(s);
  }
  return r;
}

// The blocks of a gnuplot data file (separated by two blank lines), each as its rows of numbers.
std::vector<std::vector<std::vector<double>>> blocks_of(const std::string& text) {
  std::vector<std::vector<std::vector<double>>> blocks(1);
  std::istringstream lines(text);
  int blank = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) {
      if (++blank == 2 && !blocks.back().empty()) blocks.emplace_back();
      continue;
    }
    blank = 0;
    if (line[0] == '#') continue;
    std::istringstream row(line);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    blocks.back().push_back(v);
  }
  if (blocks.back().empty()) blocks.pop_back();
  return blocks;
}

}  // namespace

TEST_CASE("a known frame set becomes a looping GIF of one image per frame", "[compare][movie]") {
  vgas_test::TempDir dir("movie_gif");
  const Result r = known_movie();
  const std::string stem = dir / "bed_movie";
  compare::write_movie(r, stem, "bed.h5");
  CHECK(dir.files() == std::vector<std::string>{"bed_movie.dat", "bed_movie.gif", "bed_movie.gp"});  // no temporary, no log

  const vgas_test::GifInfo gif = vgas_test::read_gif_info(stem + ".gif");
  CHECK(gif.valid);
  CHECK(gif.loops);
  CHECK(gif.frames == 6);
  const auto [width, height] = compare::snapshot_picture_size(r.scene, 1400);
  CHECK(gif.width == width);
  CHECK(gif.height == height);

  // The data: one block per frame, the disks as given (6 significant digits) with their radius.
  const auto blocks = blocks_of(vgas_test::read_text(stem + ".dat"));
  REQUIRE(blocks.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    INFO("frame " << k);
    REQUIRE(blocks[k].size() == r.movie[k].x.size());
    for (std::size_t i = 0; i < blocks[k].size(); ++i) {
      CHECK(blocks[k][i][0] == Approx(r.movie[k].x[i]).epsilon(1e-5));
      CHECK(blocks[k][i][1] == Approx(r.movie[k].z[i]).epsilon(1e-5));
      CHECK(blocks[k][i][2] == Approx(0.5 * r.scene.grains.diameter));
    }
  }
  // The script: each frame plots its own block with the piston at that frame's position, and by
  // default redraws to the final name (the program drew into a temporary).
  const std::string gp = vgas_test::read_text(stem + ".gp");
  CHECK_THAT(gp, Contains("set terminal gif animate delay"));
  CHECK_THAT(gp, Contains("movie_output = '" + stem + ".gif'"));
  for (int k = 0; k < 6; ++k) {
    CHECK_THAT(gp, Contains(fmt::format("index {} using 1:2:3 with circles", k)));
    CHECK_THAT(gp, Contains(fmt::format("set object 1 rect from 0,{} to {},{} ", -0.5 * r.scene.piston.stroke - r.scene.grains.diameter,
                                        r.scene.box.width, r.movie[k].piston_z)));
    CHECK_THAT(gp, Contains(fmt::format("frame {}/6", k + 1)));
  }
}

TEST_CASE("a result without movie frames is refused, naming the file and what would have them", "[compare][movie]") {
  vgas_test::TempDir dir("movie_none");
  Result r = known_movie();
  r.movie.clear();
  try {
    compare::write_movie(r, dir / "none", "run.h5");
    FAIL("accepted a result without frames");
  } catch (const InputError& e) {
    CHECK(e.file() == "run.h5");
    CHECK(e.key() == "--movie");
    CHECK_THAT(std::string(e.what()), Contains("movie_frames"));
  }
  CHECK(dir.files().empty());
}

TEST_CASE("a movie of about two seconds per cycle", "[compare][movie]") {
  CHECK(compare::movie_frame_delay(24) == 8);
  CHECK(compare::movie_frame_delay(1) == 50);
  CHECK(compare::movie_frame_delay(500) == 2);
}
