// Extended-XYZ snapshots (issue 16, core/io/xyz_snapshot.hpp): a known snapshot round-trips exactly,
// and the frame header carries what OVITO needs (cell, columns, periodicity).
#include <catch2/catch.hpp>

#include "core/io/scene_io.hpp"
#include "core/io/xyz_snapshot.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

TEST_CASE("extended XYZ snapshots round-trip", "[core][xyz]") {
  Result r;
  r.level = "particles";
  r.scene = default_scene();
  Snapshot a;
  a.time = 1.25, a.phase = 0.5, a.piston_z = -0.0125;
  a.x = {0.001, 0.1999, 0.1 / 3};
  a.z = {-0.011, 0.02, 1.0 / 7};
  Snapshot b = a;
  b.time = 2.5, b.phase = 0.0, b.x.pop_back(), b.z.pop_back();
  r.snapshots = {a, b};
  const std::string text = xyz_text(r);
  CHECK_THAT(text, Contains("Properties=species:S:1:pos:R:3:radius:R:1"));
  CHECK_THAT(text, Contains("pbc=\"T F F\""));
  CHECK_THAT(text, Contains("Lattice=\"0.2 0 0 0 "));
  const auto frames = read_xyz_text(text);
  REQUIRE(frames.size() == 2);
  for (std::size_t f = 0; f < 2; ++f) {
    const Snapshot& want = r.snapshots[f];
    CHECK(frames[f].time == want.time);
    CHECK(frames[f].phase == want.phase);
    CHECK(frames[f].piston_z == want.piston_z);
    CHECK(frames[f].x == want.x);
    CHECK(frames[f].z == want.z);
  }
}

TEST_CASE("a result without snapshots is refused as XYZ, naming the option", "[core][xyz]") {
  Result r;
  r.scene = default_scene();
  CHECK_THROWS_WITH(write_xyz_file("/tmp/never.xyz", r), Contains("--xyz") && Contains("no snapshots"));
}
