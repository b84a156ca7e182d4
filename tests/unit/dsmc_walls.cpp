// A wall that only the tests know (tests/support/rising_ceiling.hpp), driven by DSMC's streamer through
// the concept of core/run/walls.hpp: the proof that a new wall is its type plus its place in a tuple
// of walls, with no branch in the streamer. The test wall is a ceiling rising at constant speed (a box
// that opens), whose contact and bounce have closed forms without gravity.
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

#include "core/model/flight.hpp"
#include "core/model/restitution.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/run/walls.hpp"
#include "core/scene/scene.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/wall_streaming_paths.hpp"
#include "tests/support/rising_ceiling.hpp"

using namespace vgas;
using namespace vgas::dsmc;
using vgas_test::RisingCeiling;

namespace {

using OpeningBox = std::tuple<RisingCeiling, walls::Piston>;

Scene elastic_box_without_gravity() {
  Scene s;
  s.gravity.reset();
  s.wall_restitution = RestitutionLaw(ConstantRestitution{1.0});
  return s;
}

}  // namespace

TEST_CASE("a test-only wall through the streamer: contact time, bounce and totals as its closed form",
          "[dsmc][unit]") {
  const Scene s = elastic_box_without_gravity();
  const BasicWallStreamer<OpeningBox> streamer(s);
  const RisingCeiling ceiling = RisingCeiling::for_scene(s);
  const double radius = 0.5 * s.grains.diameter, m = s.grains.mass;
  ParticleArrays p;
  p.resize(1, false);
  const double v = 1.5, gap = 0.002, dt = 0.01;
  p.x[0] = 0.5 * s.box.width, p.vx[0] = 0.0;
  p.z[0] = ceiling.touching_centre(0.0, radius) - gap, p.vz[0] = v;
  CycleTotals totals;
  StreamChecks checks;
  streamer.stream<false, false>(p, 0.0, dt, totals, checks);
  // Meets the ceiling at tau = gap / (v - u); leaves at 2u - v (an elastic wall moving at u).
  const double u = ceiling.speed, tau = gap / (v - u), v_after = 2.0 * u - v;
  const double z_contact = ceiling.touching_centre(tau, radius);
  CHECK(p.vz[0] == Approx(v_after).epsilon(1e-12));
  CHECK(p.z[0] == Approx(z_contact + v_after * (dt - tau)).epsilon(1e-12));
  CHECK(totals.lid_hits == 1);
  CHECK(totals.lid_impulse == Approx(m * (v - v_after)).epsilon(1e-12));
  // Elastic: the disk's energy change is the wall's work, nothing lost (round-off of the work only).
  const double work = m * (v_after - v) * u;
  CHECK(std::abs(totals.loss_lid) < 1e-12 * std::abs(work));
  CHECK(totals.piston_impulse == 0);
  CHECK(checks.rides == 0);
  CHECK(checks.outside == 0);
  // The streamer's band follows the test wall, not a lid.
  CHECK(streamer.centre_band(dt).hi == ceiling.touching_centre(dt, radius));
}

TEST_CASE("the level's walls through the same streamer: a disk at the lid bounces as off the lid", "[dsmc][unit]") {
  const Scene s = elastic_box_without_gravity();
  const WallStreamer streamer(s);
  const double radius = 0.5 * s.grains.diameter, m = s.grains.mass;
  ParticleArrays p;
  p.resize(1, false);
  const double v = 1.5, gap = 0.002, dt = 0.01;
  p.x[0] = 0.5 * s.box.width, p.vx[0] = 0.0;
  p.z[0] = s.lid_height() - radius - gap, p.vz[0] = v;
  CycleTotals totals;
  StreamChecks checks;
  streamer.stream<false, false>(p, 0.0, dt, totals, checks);
  CHECK(p.vz[0] == Approx(-v).epsilon(1e-14));
  CHECK(p.z[0] == Approx(s.lid_height() - radius - v * (dt - gap / v)).epsilon(1e-12));
  CHECK(totals.lid_hits == 1);
  CHECK(totals.lid_impulse == Approx(2.0 * m * v).epsilon(1e-14));
  CHECK(std::abs(totals.loss_lid) < 1e-14 * m * v * v);
}
