// Unit tests of the DSMC level's parts: collision maps, wall bounce, cells, sort, layout, RNG.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "core/model/restitution.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/run/walls.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_layout.hpp"
#include "dsmc/cell_sort.hpp"
#include "dsmc/pair_collision.hpp"
#include "dsmc/random_stream.hpp"
#include "dsmc/wall_bounce.hpp"

using namespace vgas;
using namespace vgas::dsmc;

TEST_CASE("smooth collision: momentum kept, normal speed reversed times r, energy loss (m/4)(1-r^2)G^2", "[dsmc][unit]") {
  const double m = 3e-5;
  RandomStream rng(7);
  for (int k = 0; k < 100; ++k) {
    double sx, sz;
    rng.unit_vector(sx, sz);
    double vxi = rng.normal(), vzi = rng.normal(), vxj = rng.normal(), vzj = rng.normal();
    const double G = (vxi - vxj) * sx + (vzi - vzj) * sz;
    if (G <= 0) continue;
    const double px = vxi + vxj, pz = vzi + vzj;
    const double e0 = 0.5 * m * (vxi * vxi + vzi * vzi + vxj * vxj + vzj * vzj);
    const VelocityDependentRestitution law{0.95, 0.3};
    const double loss = collide_smooth(law, m, sx, sz, G, vxi, vzi, vxj, vzj);
    const double e1 = 0.5 * m * (vxi * vxi + vzi * vzi + vxj * vxj + vzj * vzj);
    CHECK(vxi + vxj == Approx(px).margin(1e-14));
    CHECK(vzi + vzj == Approx(pz).margin(1e-14));
    const double G1 = (vxi - vxj) * sx + (vzi - vzj) * sz;
    CHECK(G1 == Approx(-law(G) * G).margin(1e-14));
    CHECK(e0 - e1 == Approx(loss).margin(1e-18));
    CHECK(loss == Approx(0.25 * m * (1 - law(G) * law(G)) * G * G));
  }
}

TEST_CASE("rough collision: tangential contact speed times -r_t, momentum and energy bookkeeping", "[dsmc][unit]") {
  const double m = 3e-5, d = 0.002, q = 0.5;
  const RoughParams c{0.4, q, 0.5 * d};
  const double I = q * m * d * d / 4;
  RandomStream rng(11);
  for (int k = 0; k < 100; ++k) {
    double sx, sz;
    rng.unit_vector(sx, sz);
    double vxi = rng.normal(), vzi = rng.normal(), vxj = rng.normal(), vzj = rng.normal();
    double wi = 500 * rng.normal(), wj = 500 * rng.normal();
    const double G = (vxi - vxj) * sx + (vzi - vzj) * sz;
    if (G <= 0) continue;
    const double tx = sz, tz = -sx;  // t = (-n_z, n_x) with n = -s
    auto gt = [&] { return (vxi - vxj - 0.5 * d * (wi + wj) * tx) * tx + (vzi - vzj - 0.5 * d * (wi + wj) * tz) * tz; };
    const double gt0 = gt();
    const double px = vxi + vxj, pz = vzi + vzj;
    auto energy = [&] { return 0.5 * m * (vxi * vxi + vzi * vzi + vxj * vxj + vzj * vzj) + 0.5 * I * (wi * wi + wj * wj); };
    const double e0 = energy();
    const double loss = collide_rough(ConstantRestitution{0.8}, c, m, sx, sz, G, vxi, vzi, wi, vxj, vzj, wj);
    CHECK(gt() == Approx(-0.4 * gt0).margin(1e-12));
    CHECK((vxi - vxj) * sx + (vzi - vzj) * sz == Approx(-0.8 * G).margin(1e-13));
    CHECK(vxi + vxj == Approx(px).margin(1e-14));
    CHECK(vzi + vzj == Approx(pz).margin(1e-14));
    CHECK(e0 - energy() == Approx(loss).epsilon(1e-9).margin(1e-18));
  }
}

TEST_CASE("wall bounce: v' = u - r (v - u), the wall records impulse, work and loss that close the energy",
          "[dsmc][unit]") {
  const double m = 3e-5, d = 0.002;
  double vx = 0.3, vz = -1.0, u = 0.5;
  const walls::Piston piston{ParabolicPiston{0.025, 20.0}, true, 2.0, 0.0125};
  const auto b = bounce_off_wall(piston, ConstantRestitution{0.7}, std::nullopt, d, m, u, vx, vz, nullptr);
  CHECK(vz == Approx(0.5 + 0.7 * 1.5));
  CHECK(vx == 0.3);
  CHECK(b.impulse_z == Approx(m * (vz + 1.0)));
  CHECK(b.gain == Approx(0.5 * m * (vz * vz - 1.0)));
  CycleTotals c;
  piston.record(c, b.impulse_z, b.gain, u);
  CHECK(c.piston_impulse == b.impulse_z);
  CHECK(c.piston_work == Approx(b.impulse_z * u));
  CHECK(c.loss_piston == Approx(c.piston_work - 0.5 * m * (vz * vz - 1.0)));
  CHECK(c.loss_piston > 0);
  CHECK(c.lid_hits == 0);
  // Rough lid: tangential contact speed reversed times r_t.
  double wx = 0.3, wz = 1.0, spin = 100.0;
  const RotationSpec rot{0.5, 0.5};
  const double I = 0.5 * m * d * d / 4;
  const double t_x = 1.0;  // lid: n = -z, t = (-n_z, n_x) = (1, 0)
  const double gt0 = (wx - 0.5 * d * spin * t_x) * t_x;
  const double e0 = 0.5 * m * (wx * wx + wz * wz) + 0.5 * I * spin * spin;
  const walls::Lid lid{0.05};
  const auto r = bounce_off_wall(lid, ConstantRestitution{0.9}, rot, d, m, 0.0, wx, wz, &spin);
  CHECK((wx - 0.5 * d * spin * t_x) * t_x == Approx(-0.5 * gt0));
  CHECK(wz == Approx(-0.9));
  const double e1 = 0.5 * m * (wx * wx + wz * wz) + 0.5 * I * spin * spin;
  CHECK(r.gain == Approx(e1 - e0));
  CycleTotals l;
  lid.record(l, r.impulse_z, r.gain, 0.0);
  CHECK(l.lid_hits == 1);
  CHECK(l.lid_impulse == Approx(1.9 * m));  // counted positive: the lid is pushed up
  CHECK(l.loss_lid == Approx(e0 - e1));
  CHECK(l.loss_lid > 0);
  // A ride (a Zeno cascade ended) records the wall's impulse and loss but no hit.
  lid.record_ride(l, -m, 0.0, 0.0);
  CHECK(l.lid_hits == 1);
  CHECK(l.lid_impulse == Approx(2.9 * m));
}

TEST_CASE("box walls: the centre's band lies between the piston and the lid, the free band inside it",
          "[dsmc][unit]") {
  Scene s;
  const walls::BoxWalls w = walls::box_walls(s);
  const double radius = 0.5 * s.grains.diameter;
  for (double t : {0.0, 0.3 * s.period(), 0.77 * s.period()}) {
    const walls::Band b = walls::centre_band(w, t, radius);
    CHECK(b.lo == piston_position(s.piston_motion(), t) + radius);
    CHECK(b.hi == s.lid_height() - radius);
    // Over a step the piston's surface may rise above its end points: the free band starts higher.
    const double dt = 0.01 * s.period();
    const walls::Band f = walls::free_band(w, t, dt, radius, 0.0);
    CHECK(f.hi == b.hi);
    for (int k = 0; k <= 100; ++k)
      CHECK(f.lo >= piston_position(s.piston_motion(), t + k * dt / 100) + radius);
  }
}

TEST_CASE("cell grid: lookup matches the edges and the reach covers one diameter", "[dsmc][unit]") {
  const std::vector<double> edges{0.0, 0.001, 0.0015, 0.004, 0.01, 0.02};
  const CellGrid g(edges, 4, 0.2, 0.002, false);
  RandomStream rng(3);
  for (int k = 0; k < 10000; ++k) {
    const double z = rng.uniform() * 0.02, x = rng.uniform() * 0.2;
    const int c = g.cell_of_disk(x, z);
    const int row = c / 4, col = c % 4;
    CHECK(z >= g.row_lo(row));
    CHECK(z < g.row_hi(row));
    CHECK(col == static_cast<int>(x / 0.05));
  }
  CHECK(g.cell_of_point(0.1, -1e-9) == -1);
  CHECK(g.cell_of_point(0.1, 0.02) == -1);
  CHECK(g.cell_of_point(-0.01, 0.0005) == 3);  // x wraps
  const CellGrid periodic({0.0, 0.01, 0.02, 0.03, 0.04}, 1, 0.1, 0.002, true);
  CHECK(periodic.cell_of_point(0.0, 0.041) == 0);
  // Equal rows take the arithmetic lookup: still exact against the edges, also at the edges.
  std::vector<double> equal(38);
  for (int k = 0; k < 38; ++k) equal[k] = 0.0 + 0.027 * k / 37;
  const CellGrid u(equal, 1, 0.1, 0.002, true);
  for (int k = 0; k < 20000; ++k) {
    const double z = k < 37 ? equal[k] : rng.uniform() * 0.027;
    const int row = u.cell_of_disk(0.05, z);
    CHECK(z >= u.row_lo(row));
    CHECK(z < u.row_hi(row));
  }
}

namespace {
// The share of a disk of radius R centred at height z that lies in [lo, hi), by GSL quadrature of
// its chord length, and that share averaged over z in [a, b]: an independent check of the grid's
// analytic weights.
double quadrature(double (*f)(double, void*), void* data, double lo, double hi) {
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(500);
  gsl_function F{f, data};
  double result = 0, error = 0;
  const gsl_error_handler_t* old = gsl_set_error_handler_off();
  const int status = gsl_integration_qags(&F, lo, hi, 1e-14, 1e-10, 500, w, &result, &error);
  gsl_set_error_handler(old);
  gsl_integration_workspace_free(w);
  REQUIRE(error < 1e-8);  // reached or not, the estimate must be good enough for the checks
  (void)status;
  return result;
}
struct ShareArgs {
  double z, R, lo, hi;
};
double chord(double y, void* data) {
  const auto* a = static_cast<const ShareArgs*>(data);
  const double u = (y - a->z) / a->R;
  return std::abs(u) < 1 ? 2.0 * a->R * std::sqrt(1 - u * u) / (std::numbers::pi * a->R * a->R) : 0.0;
}
double share_at(double z, void* data) {
  ShareArgs a = *static_cast<const ShareArgs*>(data);
  a.z = z;
  const double lo = std::max(a.lo, z - a.R), hi = std::min(a.hi, z + a.R);
  return hi > lo ? quadrature(chord, &a, lo, hi) : 0.0;
}
double mean_share(double a, double b, double lo, double hi, double R) {
  ShareArgs args{0, R, lo, hi};
  return quadrature(share_at, &args, a, b) / (b - a);
}
}  // namespace

TEST_CASE("cell grid: the weighted density's rows are a disk of diameter d averaged over the row", "[dsmc][unit]") {
  const double d = 0.002;
  // Graded rows from the wall at 0: thin ones (0.2 d) under thicker ones (up to 1.5 d) and a wall at
  // the top.
  const std::vector<double> edges{0.0, 0.0004, 0.0008, 0.0012, 0.002, 0.0035, 0.005, 0.0054, 0.006};
  const CellGrid g(edges, 1, 0.1, d, false);
  for (int k = 0; k < g.rows(); ++k) {
    double sum = 0;
    for (const DensityWeight& e : g.weighted_density_rows(k)) {
      INFO("row " << k << ", partner row " << e.row);
      const double expected = mean_share(edges[k], edges[k + 1], edges[e.row], edges[e.row + 1], 0.5 * d);
      CHECK(e.weight == Approx(expected).margin(1e-7));
      sum += e.weight;
    }
    // The disk's share inside the box: below 1 within d/2 of a wall, 1 elsewhere.
    const double inside = mean_share(edges[k], edges[k + 1], 0.0, 0.006, 0.5 * d);
    CHECK(sum == Approx(inside).margin(1e-7));
    if (edges[k] >= 0.5 * d && edges[k + 1] <= 0.006 - 0.5 * d) CHECK(sum == Approx(1.0).margin(1e-12));
  }
  // Every row within d/2 and none farther: row 0 [0, 0.2 d] reaches up to 0.7 d (rows 0, 1, 2, 3).
  std::set<int> rows0;
  for (const DensityWeight& e : g.weighted_density_rows(0)) rows0.insert(e.row);
  CHECK(rows0 == std::set<int>{0, 1, 2, 3});
  // A periodic grid folds the images onto their rows: the weights sum to 1 everywhere.
  const CellGrid periodic({0.0, 0.0007, 0.0014, 0.0021, 0.0028}, 1, 0.1, d, true);
  for (int k = 0; k < periodic.rows(); ++k) {
    double sum = 0;
    for (const DensityWeight& e : periodic.weighted_density_rows(k)) sum += e.weight;
    CHECK(sum == Approx(1.0).margin(1e-12));
  }
}

TEST_CASE("counting sort: a permutation grouped by cell", "[dsmc][unit]") {
  const CellGrid g({0.0, 0.005, 0.01}, 3, 0.3, 0.002, false);
  ParticleArrays p;
  p.resize(1000, false);
  RandomStream rng(5);
  for (int i = 0; i < 1000; ++i) p.x[i] = rng.uniform() * 0.3, p.z[i] = rng.uniform() * 0.01, p.vx[i] = i, p.vz[i] = -i;
  CellSorter sorter;
  CellOccupancy occ;
  const VelocitySums s = sorter.sort<false>(p, g, occ);
  std::set<double> seen(p.vx.begin(), p.vx.end());
  CHECK(seen.size() == 1000);
  CHECK(std::accumulate(occ.count.begin(), occ.count.end(), 0) == 1000);
  for (int c = 0; c < g.cells(); ++c)
    for (int i = occ.start[c]; i < occ.start[c] + occ.count[c]; ++i) {
      CHECK(g.cell_of_disk(p.x[i], p.z[i]) == c);
      CHECK(p.vz[i] == -p.vx[i]);
    }
  CHECK(s.vx2 == Approx(999.0 * 1000.0 * 1999.0 / 6.0));
}

TEST_CASE("layout: rows no taller than cell_per_mfp x the mean free path unless that leaves too few disks", "[dsmc][unit]") {
  DensityHistogram h(0.0, 0.04, 400);
  // A dense bottom half (nu ~ 0.4) and a dilute top half; 1 sample.
  RandomStream rng(9);
  const int sims = 20000;
  for (int i = 0; i < sims; ++i) {
    const double z = i < 0.9 * sims ? rng.uniform() * 0.02 : 0.02 + rng.uniform() * 0.02;
    h.add(z, 1.0);
  }
  h.close_sample(0.0);
  LayoutKnobs k;
  k.weight = 0.05;  // 1000 real disks, 900 of them in 0.2 m x 0.02 m: nu = 0.71 ... dense
  k.min_per_cell = 20;
  const auto edges = plan_row_edges(h, k);
  REQUIRE(edges.front() == 0.0);
  REQUIRE(edges.back() == Approx(0.04));
  for (std::size_t r = 0; r + 1 < edges.size(); ++r) {
    CHECK(edges[r + 1] > edges[r]);
    const double zc = 0.5 * (edges[r] + edges[r + 1]);
    const double n = (zc < 0.02 ? 0.9 : 0.1) * sims * k.weight / (0.2 * 0.02);
    const double count = (zc < 0.02 ? 0.9 : 0.1) * sims * (edges[r + 1] - edges[r]) / 0.02;
    const double nu = std::min(M_PI * n * 4e-6 / 4, 0.81);
    const double chi = (1 - 7 * nu / 16) / ((1 - nu) * (1 - nu));
    const double mfp = 1 / (std::sqrt(8.0) * n * 0.002 * (nu < 0.69 ? chi : 0));
    INFO("row " << r << " height " << edges[r + 1] - edges[r] << " count " << count << " mfp " << mfp);
    if (count > 2 * k.min_per_cell) CHECK(edges[r + 1] - edges[r] <= k.cell_per_mfp * mfp * 1.2 + 1e-4);
    CHECK(count >= 0.5 * k.min_per_cell);
  }
}

TEST_CASE("histogram: a disk riding the piston in a bin open a sliver of the time fakes no dense layer", "[dsmc][unit]") {
  // A gas of 200 disks spread over 4 cm, sampled 100 times with the piston's exclusion height
  // sweeping bin 0 (0 ... 0.1 mm) up to within 1e-9 of its top, once; there a disk rides the piston.
  const double dz = 1e-4;
  DensityHistogram h(0.0, 0.04, 400);
  RandomStream rng(3);
  for (int s = 0; s < 100; ++s) {
    const double low = s == 0 ? dz - 1e-9 : dz;  // bin 0 open for 1e-5 of one sample, else shut
    if (s == 0) h.add(low, 1.0);                 // the riding disk
    for (int i = 0; i < 200; ++i) h.add(dz + rng.uniform() * (0.04 - dz), 1.0);
    h.close_sample(low);
  }
  // The gas above: ~0.5 disks per bin per sample. Bin 0 counts as open at least a tenth of the
  // samples, so its one disk is 0.1 per sample, not 1e5.
  CHECK(h.mean_count(200) == Approx(0.5).margin(0.1));
  CHECK(h.mean_count(0) == Approx(1.0 / (DensityHistogram::min_open_share * 100)));
  LayoutKnobs k;
  k.weight = 1.0, k.width = 0.2;
  // The shortest collision time over rows of 10 bins is that of the gas (mean_count ~ 0.5 per bin),
  // within a factor of 3 for the sliver row's lower density: not 1e5 times shorter.
  std::vector<double> edges;
  for (int r = 0; r <= 40; ++r) edges.push_back(r * 10 * dz);
  const double n = 200 / (0.2 * 0.04), T = 0.5 * k.mass * 1.0;
  const double rate_gas = 2 * n * k.diameter * std::sqrt(std::numbers::pi * T / k.mass);  // chi ~ 1 (nu = 8e-5)
  const double tau = shortest_collision_time(h, edges, k);
  CHECK(tau * rate_gas > 1.0 / 3);
  CHECK(tau * rate_gas < 3.0);
}

TEST_CASE("random stream: same seed gives same numbers and unit vectors are unit and uniform", "[dsmc][unit]") {
  RandomStream a(42), b(42);
  for (int k = 0; k < 100; ++k) CHECK(a.uniform() == b.uniform());
  double mx = 0, mz = 0, mxx = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    double x, z;
    a.unit_vector(x, z);
    CHECK(std::abs(x * x + z * z - 1) < 1e-12);
    mx += x, mz += z, mxx += x * x;
  }
  // Uniform on the circle: <x> = <z> = 0, <x^2> = 1/2 (standard errors 1/sqrt(2n), 1/sqrt(8n)).
  CHECK(std::abs(mx / n) < 4 / std::sqrt(2.0 * n));
  CHECK(std::abs(mz / n) < 4 / std::sqrt(2.0 * n));
  CHECK(std::abs(mxx / n - 0.5) < 4 / std::sqrt(8.0 * n));
}

TEST_CASE("random stream: unit vectors from 32 bits are unit, uniform and at the right angle", "[dsmc][unit]") {
  const RandomStream r(1);
  RandomStream a(43);
  double mx = 0, mz = 0, mxx = 0, mxz = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    double x, z;
    r.unit_vector_from(static_cast<std::uint32_t>(a.word()), x, z);
    CHECK(std::abs(x * x + z * z - 1) < 1e-14);
    mx += x, mz += z, mxx += x * x, mxz += x * z;
  }
  CHECK(std::abs(mx / n) < 4 / std::sqrt(2.0 * n));
  CHECK(std::abs(mz / n) < 4 / std::sqrt(2.0 * n));
  CHECK(std::abs(mxx / n - 0.5) < 4 / std::sqrt(8.0 * n));
  CHECK(std::abs(mxz / n) < 4 / std::sqrt(8.0 * n));
  // The angle is 2 pi (b + 1/2) / 2^32, also at the ends and the table's arc boundaries.
  for (std::uint32_t b : {0u, 1u, 0xffffffu, 0x1000000u, 0x7fffffffu, 0x80000000u, 0xfeffffffu, 0xffffffffu}) {
    double x, z;
    r.unit_vector_from(b, x, z);
    const double angle = 2.0 * std::numbers::pi * (static_cast<double>(b) + 0.5) * 0x1.0p-32;
    CHECK(std::abs(x - std::cos(angle)) < 1e-15);
    CHECK(std::abs(z - std::sin(angle)) < 1e-15);
  }
}
