// The closure sampler's construction on hand-made events (core/run/closure_sampler.hpp): the
// Irving–Kirkwood spread of a pair's transfer along its line of centres, the energy halves and the
// loss at the contact point, the windows' chaining from phase 0, and the delta method's errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <random>

#include "core/run/closure_fields.hpp"
#include "core/run/closure_sampler.hpp"
#include "core/stats/correlated_error.hpp"

using namespace vgas;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

ClosureGrid grid(int windows) {
  ClosureGrid g;
  g.z_lo = 0, g.z_hi = 0.01, g.bins = 10, g.phase_windows = windows, g.near_piston_bins = 2;
  g.width = 0.1, g.mass = 2.0, g.diameter = 0.002, g.g = 0;
  return g;
}

// One measured cycle of `windows` windows, with `during(k)` called inside window k.
template <class F>
void cycle(ClosureSampler& s, int windows, F during) {
  for (int k = 0; k < windows; ++k) {
    s.begin_boundary(k, true);
    s.end_boundary();
    during(k);
  }
}
void close_last(ClosureSampler& s) {
  s.begin_boundary(0, true);
  s.end_boundary();
}

std::vector<double> block_values(const ClosureData& d, int set, const std::string& name) {
  return d.sets[set].sums.at(name);  // one block: the values themselves
}

}  // namespace

TEST_CASE("closure sampler: a pair's transfer is spread along its line of centres, its loss at the contact point",
          "[unit][closure]") {
  ClosureSampler s(grid(1));
  // Disk 1 at z = 4.5 mm, disk 2 at z = 2.5 mm (bins of 1 mm): the segment spans bins 2, 3, 4.
  const double z1 = 0.0045, z2 = 0.0025, rz = z1 - z2, rx = 0.0;
  // Head-on along z with restitution 0.5: v1 = -1, v2 = +1 -> v1' = +0.5, v2' = -0.5 (equal masses).
  cycle(s, 1, [&](int) {
    s.begin_sample(1.0, -1.0, 0.0);  // a window must have time; no disk sampled
    s.pair({z1, z2, rx, rz, 0, -1, 0, 1, 0, 0.5, 0, -0.5, 2.0, -1.0, 0.0});
  });
  close_last(s);
  ClosureData d;
  s.finish(d);
  REQUIRE(d.sets.size() == 2);
  const auto zz = block_values(d, 0, "collisional_zz");
  const double Jz = 2.0 * (0.5 - (-1.0));  // m dv of disk 1
  // J_z r_z in total, in proportion to the segment's length in each bin: 0.5, 1, 0.5 mm of 2 mm.
  CHECK_THAT(zz[2], WithinRel(Jz * rz * 0.25, 1e-12));
  CHECK_THAT(zz[3], WithinRel(Jz * rz * 0.5, 1e-12));
  CHECK_THAT(zz[4], WithinRel(Jz * rz * 0.25, 1e-12));
  CHECK(std::accumulate(zz.begin(), zz.end(), 0.0) == Approx(Jz * rz));
  // Energy: from disk 2 to the contact (J . mean v of disk 2), then to disk 1; the loss in between.
  const double from_2 = 0.5 * Jz * (1 + -0.5), to_1 = 0.5 * Jz * (-1 + 0.5);
  const double loss = 0.5 * 2.0 * (1 + 1) - 0.5 * 2.0 * (0.25 + 0.25);
  CHECK_THAT(from_2 - to_1, WithinRel(loss, 1e-12));
  const auto q = block_values(d, 0, "collisional_energy");
  // The contact point at 3.5 mm: bins 2 and 3 hold the lower half (0.5 + 0.5 mm), 3 and 4 the upper.
  CHECK_THAT(q[2], WithinRel(rz * from_2 * 0.25, 1e-12));
  CHECK_THAT(q[3], WithinRel(rz * (from_2 + to_1) * 0.25, 1e-12));
  CHECK_THAT(q[4], WithinRel(rz * to_1 * 0.25, 1e-12));
  const auto pair_loss = block_values(d, 0, "pair_loss");
  CHECK_THAT(pair_loss[3], WithinRel(loss, 1e-12));
  CHECK(block_values(d, 0, "pairs")[3] == 1);
  // The node sums of the loss: the contact point is in the middle of bin 3, half to each edge.
  const auto nodes = block_values(d, 0, "node_pair_loss");
  CHECK_THAT(nodes[3], WithinRel(0.5 * loss, 1e-12));
  CHECK_THAT(nodes[4], WithinRel(0.5 * loss, 1e-12));
}

TEST_CASE("closure sampler: a horizontal pair puts its whole transfer in its bin", "[unit][closure]") {
  ClosureSampler s(grid(1));
  cycle(s, 1, [&](int) {
    s.begin_sample(1.0, -1.0, 0.0);
    s.pair({0.0055, 0.0055, 0.002, 0.0, -1, 0, 1, 0, 0.5, 0, -0.5, 0, 2.0, -1.0, 0.0});
  });
  close_last(s);
  ClosureData d;
  s.finish(d);
  const auto xx = block_values(d, 0, "collisional_xx");
  CHECK_THAT(xx[5], WithinRel(2.0 * 1.5 * 0.002, 1e-12));
  CHECK(std::accumulate(xx.begin(), xx.end(), 0.0) == Approx(2.0 * 1.5 * 0.002));
}

TEST_CASE("closure sampler: windows chain from window 0, and a partial cycle is left out", "[unit][closure]") {
  ClosureSampler s(grid(2));
  // A boundary of window 1 before any window 0: nothing opens, the pair is not counted.
  s.begin_boundary(1, true);
  s.end_boundary();
  CHECK_FALSE(s.open());
  s.pair({0.0045, 0.0025, 0, 0.002, 0, -1, 0, 1, 0, 0.5, 0, -0.5, 2.0, -1.0, 0.0});
  // Two whole cycles, a wall contact in window 1 of each; then a cycle broken after window 0.
  for (int c = 0; c < 2; ++c)
    cycle(s, 2, [&](int k) {
      s.begin_sample(0.25, -1.0, 0.0);
      if (k == 1) s.wall(true, 0.0095, 1.0, -2.0, -0.5, 0.0);
    });
  close_last(s);
  s.begin_sample(0.25, -1.0, 0.0);
  s.wall(true, 0.0095, 1.0, -2.0, -0.5, 0.0);
  s.begin_boundary(1, false);  // the run stops measuring
  s.end_boundary();
  ClosureData d;
  s.finish(d);
  REQUIRE(d.sets.size() == 3);
  REQUIRE(d.sets[0].blocks() == 2);
  CHECK(d.sets[1].sums.at("lid_hits") == std::vector<double>{0, 0});
  CHECK(d.sets[2].sums.at("lid_hits") == std::vector<double>{1, 1});
  CHECK(d.sets[0].sums.at("lid_hits") == std::vector<double>{1, 1});
  CHECK(d.sets[0].time == std::vector<double>{0.5, 0.5});
  CHECK(d.sets[0].sums.at("pairs") == std::vector<double>(2 * 10, 0.0));
  // The wall's loss in its frame (at rest: -gain) and its impulse, at the node sums beside it.
  CHECK(d.sets[2].sums.at("lid_loss")[0] == 0.5);
  const auto impulse = d.sets[2].sums.at("node_wall_impulse");
  CHECK_THAT(impulse[9] + impulse[10], WithinRel(-2.0, 1e-12));
}

TEST_CASE("closure sampler: the piston-frame grid keeps the same sums relative to the piston", "[unit][closure]") {
  ClosureSampler s(grid(1));
  // The piston's surface at z = 1 mm moving up at 2 m/s: its contact height is 2 mm; a disk at
  // 2.5 mm moving at 3 m/s is in the piston frame's bin 0 with 1 m/s relative.
  cycle(s, 1, [&](int) {
    s.begin_sample(0.5, 0.001, 2.0);
    s.sample_disk(0.0025, 0.0, 3.0);
    // A pair 1 mm and 2 mm above the contact height: its transfer in bins 1 of the piston frame.
    s.pair({0.0040, 0.0030, 0, 0.001, 0, 1, 0, 3, 0, 3, 0, 1, 2.0, 0.001, 2.0});
  });
  close_last(s);
  ClosureData d;
  s.finish(d);
  const std::string pf = ClosureSampler::piston_frame;
  CHECK(d.sets[0].sums.at(pf + "w")[0] == 0.5);
  CHECK(d.sets[0].sums.at(pf + "w_vz")[0] == Approx(0.5 * 1.0));
  CHECK(d.sets[0].sums.at("w")[2] == 0.5);  // the lab grid: bin 2 of 1 mm bins
  CHECK(d.sets[0].sums.at("w_vz")[2] == Approx(0.5 * 3.0));
  // The impulse on disk 1 is m (3 - 1) = 4 N s upwards over 1 mm: J_z r_z = 4e-3 in piston-frame bin 1.
  CHECK(d.sets[0].sums.at(pf + "collisional_zz")[1] == Approx(4e-3));
  CHECK(d.sets[0].sums.at(pf + "pairs")[1] == 1);
  // Its energy flux in the piston's frame: J . (mean velocity - piston velocity), an elastic exchange.
  const double from_2 = 0.5 * 4 * (3 + 1) - 4 * 2.0, to_1 = 0.5 * 4 * (1 + 3) - 4 * 2.0;
  CHECK(d.sets[0].sums.at(pf + "collisional_energy")[1] == Approx(1e-3 * 0.5 * (from_2 + to_1)));
}

TEST_CASE("delta method: a ratio's error by correlated_function equals correlated_ratio's", "[unit][closure]") {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0, 1);
  std::vector<double> num, den;
  for (int k = 0; k < 400; ++k) {
    const double d = 10 + noise(rng);
    den.push_back(d), num.push_back(3 * d + 2 * noise(rng));
  }
  const auto by_function = correlated_function({num, den}, [](const std::vector<double>& m) {
    return std::vector<double>{m[0] / m[1]};
  });
  const auto by_ratio = correlated_ratio(num, den).mean;
  CHECK_THAT(by_function[0].value, WithinRel(by_ratio.value, 1e-12));
  CHECK_THAT(by_function[0].stderr_, WithinRel(by_ratio.stderr_, 1e-5));
}
