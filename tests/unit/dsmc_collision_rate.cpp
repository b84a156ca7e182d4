// The Enskog collision step draws candidates band by band with bounds per band (dsmc/cell_grid.hpp,
// dsmc/enskog_collider.hpp). Whatever the bounds, the collisions must come at the Enskog rate
//   sum_i 1/2 d dt  int dphi chi(cell of the midpoint) n(cell of x_i + d s) <(G)+>_{j in that cell},
// which is computed here by quadrature on a frozen, strongly layered state (a cold dense cluster on
// a hot dilute gas with a drift, rows of very different heights) and compared with the collisions
// counted over many independent steps, within 4 Poisson standard errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/model/restitution.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_sort.hpp"
#include "dsmc/enskog_collider.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/random_stream.hpp"

using namespace vgas;
using namespace vgas::dsmc;

namespace {

constexpr double d = 0.004, mass = 1e-4, width = 0.1;

struct LayeredState {
  CellGrid grid;
  ParticleArrays p;
  CellOccupancy occ;
  std::vector<double> density, area;
  double weight = 0.05;  // cluster nu = 0.28, gas nu = 0.05
};

// Rows: thick ones (3 mm) in the dilute gas below 20 mm, thin ones (0.5 mm) in the cluster above.
LayeredState layered_state(int columns, bool periodic) {
  std::vector<double> edges;
  for (double z = 0; z < 0.0199; z += 0.003) edges.push_back(z);
  for (double z = 0.02; z < 0.0301; z += 0.0005) edges.push_back(z);
  LayeredState s{CellGrid(edges, columns, width, d, periodic), {}, {}, {}, {}};
  RandomStream rng(11);
  const int hot = 150, cold = 450;
  s.p.resize(hot + cold, false);
  for (int i = 0; i < hot + cold; ++i) {
    const bool is_cold = i >= hot;
    const double sigma = is_cold ? 0.1 : 2.0;
    s.p.x[i] = rng.uniform() * width;
    s.p.z[i] = is_cold ? 0.02 + 0.0099 * rng.uniform() : 0.0199 * rng.uniform();
    s.p.vx[i] = sigma * rng.normal() + (is_cold ? 0.0 : 0.5);
    s.p.vz[i] = sigma * rng.normal() + (is_cold ? -0.2 : 1.0);
  }
  CellSorter sorter;
  sorter.sort<false>(s.p, s.grid, s.occ);
  const int cols = s.grid.columns();
  for (int c = 0; c < s.grid.cells(); ++c) {
    const int row = c / cols;
    s.area.push_back((s.grid.row_hi(row) - s.grid.row_lo(row)) * s.grid.column_width());
    s.density.push_back(s.weight * s.occ.count[c] / s.area.back());
  }
  return s;
}

// The Enskog rate of collisions per unit time of the frozen state (midpoint rule in the angle).
double enskog_rate(const LayeredState& s, const std::vector<double>& chi) {
  const int angles = 4000;
  double rate = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i)
    for (int a = 0; a < angles; ++a) {
      const double phi = 2.0 * std::numbers::pi * (a + 0.5) / angles;
      const double sx = std::cos(phi), sz = std::sin(phi);
      const int cp = s.grid.cell_of_point(s.p.x[i] + d * sx, s.p.z[i] + d * sz);
      if (cp < 0 || s.occ.count[cp] == 0) continue;
      int cm = s.grid.cell_of_point(s.p.x[i] + 0.5 * d * sx, s.p.z[i] + 0.5 * d * sz);
      if (cm < 0) cm = s.grid.cell_of_disk(s.p.x[i], s.p.z[i]);
      double g_plus = 0;
      for (int j = s.occ.start[cp]; j < s.occ.start[cp] + s.occ.count[cp]; ++j)
        g_plus += std::max(0.0, (s.p.vx[i] - s.p.vx[j]) * sx + (s.p.vz[i] - s.p.vz[j]) * sz);
      g_plus /= s.occ.count[cp];
      rate += 0.5 * d * chi[cm] * s.density[cp] * g_plus * (2.0 * std::numbers::pi / angles);
    }
  return rate;
}

void check_rate(int columns, bool periodic) {
  LayeredState s = layered_state(columns, periodic);
  EnskogCollider<ConstantRestitution, false> collider(d, mass, ConstantRestitution{1.0});
  collider.set_rate_min_count(10);
  RandomStream rng(5);
  CollisionTally tally;
  // About 0.25 collisions per step: the velocity updates inside a step (a cold disk struck by a hot
  // one collides more often afterwards) stay below 0.3% (at 1.3 per step they were +1%).
  const double dt = 1e-5;
  const int steps = 200000;
  long long collisions = 0, candidates = 0, violations = 0, band_cells = 0, cell_steps = 0;
  std::vector<double> per_cell(s.grid.cells(), 0.0);
  for (int k = 0; k < steps; ++k) {
    ParticleArrays copy = s.p;  // frozen: every step starts from the same state
    tally.clear();
    collider.collide(copy, s.grid, s.occ, s.density, dt, rng, tally);
    collisions += tally.collisions, candidates += tally.candidates, violations += tally.violations;
    band_cells += tally.band_cells;
    for (int c : s.occ.count) cell_steps += c > 0;
    for (int c = 0; c < s.grid.cells(); ++c) per_cell[c] += collider.cell_collisions()[c];
  }
  // The rate the time step follows (the kernel in the mean over Maxwellian partners, per cell with
  // at least 10 disks) against the collisions each cell's disks made. Criterion, written before
  // the comparison was run: within -25% ... +50% in every such cell (approximations: the row
  // centre's shares of the circle, chi between the two cells, a drift folded into the spread).
  int compared = 0;
  for (int c = 0; c < s.grid.cells(); ++c) {
    if (s.occ.count[c] < 10) continue;
    const double realised = per_cell[c] / (double(s.occ.count[c]) * dt * steps);
    INFO("cell " << c << " (" << s.occ.count[c] << " disks): expected " << collider.expected_rate()[c] << "/s, realised "
                 << realised << "/s");
    CHECK(collider.expected_rate()[c] >= 0.75 * realised);
    CHECK(collider.expected_rate()[c] <= 1.5 * realised);
    ++compared;
  }
  CHECK(compared >= 4);  // not vacuous: the four-column grid has 4 such cells, the others 27
  CHECK(violations <= 1e-4 * candidates);
  // Both draws of the collider take part: bands in the cluster's thin rows, uniform in the gas.
  CHECK(band_cells > 0);
  CHECK(band_cells < cell_steps);
  // Simulated disks stand for `weight` real disks; n is the real density: the simulated disks'
  // collision count is the real rate of the simulated disks.
  const double expected = enskog_rate(s, collider.chi()) * dt * steps;
  INFO("collisions " << collisions << ", Enskog expectation " << expected << ", acceptance "
                     << double(collisions) / double(candidates));
  REQUIRE(expected > 2e4);  // enough for a 1.4% check at 4 standard errors
  CHECK(std::abs(collisions - expected) < 4.0 * std::sqrt(expected));
}

}  // namespace

TEST_CASE("partner bands: the shares of the circle sum to one inside the box and never exceed their bound",
          "[dsmc][unit]") {
  for (bool periodic : {false, true}) {
    const LayeredState s = layered_state(1, periodic);
    RandomStream rng(3);
    for (int row = 0; row < s.grid.rows(); ++row)
      for (int t = 0; t < 50; ++t) {
        const double z = s.grid.row_lo(row) + rng.uniform() * (s.grid.row_hi(row) - s.grid.row_lo(row));
        double total = 0;
        for (const PartnerBand& b : s.grid.partner_bands(row)) {
          const double lo = std::clamp((b.lo - z) / d, -1.0, 1.0), hi = std::clamp((b.hi - z) / d, -1.0, 1.0);
          const double share = (std::asin(hi) - std::asin(lo)) / std::numbers::pi;
          CHECK(share <= b.max_share);
          total += share;
        }
        // Without periodicity the circle can reach beyond the bottom or the top of the grid.
        const double outside =
            periodic ? 0.0
                     : (std::acos(std::clamp((z - s.grid.z_lo()) / d, -1.0, 1.0)) +
                        std::acos(std::clamp((s.grid.z_hi() - z) / d, -1.0, 1.0))) /
                           std::numbers::pi;
        CHECK(total + outside == Approx(1.0).margin(1e-12));
      }
    for (int row = 0; row < s.grid.rows(); ++row) {
      const auto& own = s.grid.partner_bands(row)[s.grid.own_band(row)];
      CHECK(own.row == row);
      CHECK(own.lo == s.grid.row_lo(row));
    }
  }
}

TEST_CASE("Enskog collider: collisions come at the Enskog rate of a layered state", "[dsmc][unit]") {
  SECTION("rows spanning the width") { check_rate(1, false); }
  SECTION("four columns") { check_rate(4, false); }
  SECTION("periodic in z") { check_rate(1, true); }
}
