#pragma once
// The Enskog DSMC collision step (docs/physics.md §6; Montanero & Santos, PRE 54, 438, 1996; Frezzotti,
// Phys. Fluids 9, 1329, 1997). A disk i in cell c collides with a partner at x_i + d s at the rate
//   1/2 d chi(nu at x_i + d s / 2) n(x_i + d s) Theta(G) G ds,  G = (v_i - v_j).s,
// j uniform in the partner's cell, n the REAL number density (weight * simulated count / area).
// Candidates are drawn per cell in one of two ways, both exact thinnings of that rate, whichever
// costs less for the cell's bounds (refreshed every step; docs/dsmc.md):
// - uniform: M_c = 1/2 N_c 2 pi d B_c dt candidates, B_c = chi_max n_max w_max over the cell's reach
//   (w_max = dev_c + max_c' (|u_c - u_c'| + dev_c'), dev = the largest |v - u| in a cell), s uniform
//   on the circle, accepted with chi(mid) n(cell of j) Theta(G) G / B_c;
// - by bands (dsmc/cell_grid.hpp): for each band b of c's row, B_b = chi_b (n w)_b with chi_b the
//   largest chi between the two rows and (n w)_b the largest n_c' (dev_c + |u_c - u_c'| + dev_c')
//   over the band's cells, times a_b, its largest share of the circle: M_c = 1/2 N_c 2 pi d dt
//   sum_b B_b a_b candidates, each in band b with probability B_b a_b / sum, s uniform on the arc
//   of i's circle inside the band (share A_i <= a_b), accepted with
//   (A_i / a_b) chi(mid) n(cell of j) Theta(G) G / B_b.
// The bands bound a cold dense layer next to a hot dilute gas band by band, not by the layer's
// density times the gas's speed times the largest chi of the reach; but a candidate costs two asin
// and a sine and cosine more, so a homogeneous gas keeps the uniform draw. Post-collision velocities
// inside the step can exceed the bounds (rarely): such candidates are counted as violations
// (acceptance capped at 1).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/model/kinetic.hpp"
#include "core/run/closure_sampler.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_sort.hpp"
#include "dsmc/collisional_stress.hpp"
#include "dsmc/pair_collision.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/random_stream.hpp"

namespace vgas::dsmc {

inline double norm(double a, double b) { return std::sqrt(a * a + b * b); }

struct CollisionTally {
  long long candidates = 0;
  long long collisions = 0;
  long long violations = 0;  // candidates whose acceptance probability exceeded 1
  long long band_cells = 0;  // cell steps drawn by bands (the rest uniformly)
  double dissipated = 0;     // J, in simulated-disk units
  // The largest collision rate per disk (1/s) a cell with at least `rate_min_count` disks expects
  // this step: the collision kernel in the mean over Maxwellian partners (sets the time step).
  double expected_peak_rate = 0;
  void clear() { *this = CollisionTally{}; }
};

template <class Law, bool Spin>
class EnskogCollider {
 public:
  static constexpr bool spin = Spin;
  EnskogCollider(double diameter, double mass, Law law, RoughParams rough = {-1.0, 0.5, 0.0})
      : d_(diameter), m_(mass), law_(law), rough_(rough) {
    rough_.radius = 0.5 * diameter;
  }

  // `density` holds the real number density of every cell (1/m^2).
  void collide(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ, const std::vector<double>& density,
               double dt, RandomStream& rng, CollisionTally& tally);

  // Per-cell values of the last step (for diagnostics and tests): chi, and the collisions each
  // cell's disks took part in (a collision counts once in each partner's cell).
  const std::vector<double>& chi() const { return chi_; }
  const std::vector<double>& weighted_density() const { return weighted_; }  // what chi is evaluated at (1/m^2)
  // The collision rate per disk each cell holding at least `rate_min_count` disks expected (1/s;
  // 0 for the others and empty cells): CollisionTally::expected_peak_rate is their largest.
  const std::vector<double>& expected_rate() const { return expected_; }
  const std::vector<int>& cell_collisions() const { return cell_collisions_; }
  // Cells with fewer disks do not enter CollisionTally::expected_peak_rate (too noisy).
  void set_rate_min_count(int n) { rate_min_count_ = n; }
  // Where to book each collision's momentum transfer (nullptr: nowhere, at no cost but a branch).
  void set_stress(CollisionalStress* stress) { stress_ = stress; }
  // Where to book each collision for the closure test's fields (nullptr: nowhere, at no cost but a
  // branch), with the piston's height and velocity at this step's collisions.
  void set_closure(ClosureSampler* closure, double piston_z, double piston_v) {
    closure_ = closure, piston_z_ = piston_z, piston_v_ = piston_v;
  }

 private:
  void cell_moments(const ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                    const std::vector<double>& density);
  // The bounds of the uniform draw for one cell (see the top of the file).
  struct UniformBounds {
    double majorant = 0;  // chi_max n_max w_max
    double chi_n = 0;     // chi_max n_max (over the occupied cells)
    double chi_all = 0;   // the largest chi of the reach, empty cells included (midpoints)
    double far = 0;       // max_c' (|u_c - u_c'| + dev_c')
  };
  void collide_uniform(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                       const std::vector<double>& density, int c, long long m, const UniformBounds& b,
                       RandomStream& rng, CollisionTally& tally);
  void collide_by_bands(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                        const std::vector<double>& density, int c, long long m, RandomStream& rng,
                        CollisionTally& tally);
  // E[G+] for a disk of cell c and a partner of cell cc in band b, G = (v_i - v_j).s: G is taken
  // normal with mean (u_c - u_cc).<s> (the two streams approach or recede) and variance from both
  // cells' velocity spreads and the drift across the band's directions; E[(mu + sigma Z)+] is
  // (mu + sqrt(mu^2 + 2 sigma^2 / pi)) / 2, exact for mu = 0 and for |mu| >> sigma when the streams
  // approach, a few % high in between and high when they recede (the rate errs on the fast side).
  double mean_approach(const PartnerBand& b, int c, int cc) const {
    const double dux = ux_[c] - ux_[cc], duz = uz_[c] - uz_[cc];
    const double mu = duz * b.centre_sz;
    const double var = var_[c] + var_[cc] + dux * dux * (1.0 - b.centre_sz2) + duz * duz * (b.centre_sz2 - b.centre_sz * b.centre_sz);
    return 0.5 * (mu + std::sqrt(mu * mu + 2.0 * var / std::numbers::pi));
  }
  // The post-collision map for an accepted pair, and the bounds of the two cells kept valid.
  void collide_pair(ParticleArrays& p, int i, int j, int c, int cp, double sx, double sz, double G,
                    CollisionTally& tally);

  double d_, m_;
  Law law_;
  RoughParams rough_;  // r_t, q and the radius (core/model/collision_maps.hpp)
  std::vector<double> ux_, uz_, dev_, chi_, var_, weighted_, expected_;
  std::vector<int> cell_collisions_;
  int rate_min_count_ = 10;
  CollisionalStress* stress_ = nullptr;
  ClosureSampler* closure_ = nullptr;
  double piston_z_ = 0, piston_v_ = 0;
  long long sweeps_ = 0;
  static constexpr int chunk = 16;  // candidates prepared at once
  std::array<int, chunk> st_i_{}, st_j_{}, st_cp_{}, st_band_{};
  std::array<double, chunk> st_u_{}, st_share_{}, st_sx_{}, st_sz_{};
  std::vector<double> band_chi_, band_nw_, band_cum_;  // per partner band of the current cell
};

// chi is evaluated at the weighted density of the row holding the midpoint (Fischer & Methfessel,
// Phys. Rev. A 22, 2836, 1980; dsmc/cell_grid.hpp): the mean density over a disk of diameter d,
// within the cell's column. Averaged over a wider reach (the choice until 2026-12-23), chi could
// not answer density waves one diameter long, and the gas at rest layered at area fractions above
// ~0.5 (P 16-23% below its own Enskog pressure at 0.6; docs/validation/2026-12-23-dsmc-dense.md).
template <class Law, bool Spin>
void EnskogCollider<Law, Spin>::cell_moments(const ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                                             const std::vector<double>& density) {
  const int cells = static_cast<int>(occ.count.size());
  const int cols = grid.columns();
  ux_.resize(cells), uz_.resize(cells), dev_.resize(cells), chi_.resize(cells), var_.resize(cells), weighted_.resize(cells);
  cell_collisions_.assign(cells, 0);
  expected_.assign(cells, 0.0);
  for (int c = 0; c < cells; ++c) {
    const int a = occ.start[c], n = occ.count[c];
    double sx = 0, sz = 0;
    for (int i = a; i < a + n; ++i) sx += p.vx[i], sz += p.vz[i];
    const double ux = n > 0 ? sx / n : 0.0, uz = n > 0 ? sz / n : 0.0;
    double dev2 = 0, sum2 = 0;
    for (int i = a; i < a + n; ++i) {
      const double dx = p.vx[i] - ux, dz = p.vz[i] - uz;
      const double c2 = dx * dx + dz * dz;
      dev2 = std::max(dev2, c2);
      sum2 += c2;
    }
    ux_[c] = ux, uz_[c] = uz, dev_[c] = std::sqrt(dev2);
    var_[c] = n > 1 ? 0.5 * sum2 / (n - 1) : 0.0;  // per velocity component
    const int row = c / cols, col = c % cols;
    double weighted = 0;
    for (const DensityWeight& e : grid.weighted_density_rows(row)) weighted += e.weight * density[e.row * cols + col];
    weighted_[c] = weighted;
    chi_[c] = capped_pair_correlation(area_fraction_of(weighted, d_));
  }
}

// A candidate of the band draw costs about this many candidates of the uniform draw (measured
// with `vgas bench dsmc`: 37 against 19 ns per candidate in the standard case).
inline constexpr double band_candidate_cost = 2.0;

template <class Law, bool Spin>
void EnskogCollider<Law, Spin>::collide(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                                        const std::vector<double>& density, double dt, RandomStream& rng,
                                        CollisionTally& tally) {
  cell_moments(p, grid, occ, density);
  const int cols = grid.columns();
  const double rate_factor = std::numbers::pi * d_ * dt;  // 1/2 * 2 pi d dt
  // The cells are swept upward and downward on alternate steps. A collision changes velocities inside
  // the step, and a disk struck by a partner in a cell swept earlier carries that energy into its own
  // cell's turn: one sweep direction alone pumps heat along it (an elastic gas at rest at area
  // fraction 0.6 ran 12% hotter at the lid than at the piston with 0.2 collisions per disk per
  // step; docs/validation/2026-12-23-dsmc-dense.md). Alternating cancels it at first order in dt.
  const bool downward = (sweeps_++ & 1) != 0;
  for (int k = 0; k < grid.cells(); ++k) {
    const int c = downward ? grid.cells() - 1 - k : k;
    const int nc = occ.count[c];
    if (nc == 0) continue;
    const int row = c / cols, col = c % cols;
    const std::vector<PartnerBand>& bands = grid.partner_bands(row);
    const int nb = static_cast<int>(bands.size());
    band_chi_.resize(nb), band_nw_.resize(nb), band_cum_.resize(nb);
    // One pass over the reach for both draws. Per band: the largest chi (empty cells too: the
    // midpoint may lie in one) and the largest n w, w = dev_c + |u_c - u_c'| + dev_c' bounding
    // |v_i - v_j| for a partner in c'. For the uniform draw: chi_max and n_max over the occupied
    // cells, and the farthest reach of a partner's velocity (a periodic image seen twice is harmless).
    UniformBounds u;
    double n_max = 0, chi_max = 0, expected_rate = 0;
    const double column_share = 1.0 / static_cast<double>(grid.columns_in_reach(col).size());
    for (int b = 0; b < nb; ++b) {
      const int k = bands[b].row;
      double chi = 0, nw = 0;
      for (int q : grid.columns_in_reach(col)) {
        const int cc = k * cols + q;
        chi = std::max(chi, chi_[cc]);
        if (occ.count[cc] == 0) continue;
        if (nc >= rate_min_count_) expected_rate += bands[b].centre_share * column_share * 0.5 * (chi_[c] + chi_[cc]) *
                                                    density[cc] * mean_approach(bands[b], c, cc);
        const double reach = norm(ux_[c] - ux_[cc], uz_[c] - uz_[cc]) + dev_[cc];
        nw = std::max(nw, density[cc] * (dev_[c] + reach));
        u.far = std::max(u.far, reach);
        n_max = std::max(n_max, density[cc]);
        chi_max = std::max(chi_max, chi_[cc]);
      }
      band_chi_[b] = chi, band_nw_[b] = nw;
      u.chi_all = std::max(u.chi_all, chi);
    }
    // Per disk: d times the integral over the circle of chi n E[G+] (the shares of the circle sum to
    // 1 inside the box).
    expected_[c] = d_ * 2.0 * std::numbers::pi * expected_rate;
    if (nc >= rate_min_count_) tally.expected_peak_rate = std::max(tally.expected_peak_rate, expected_[c]);
    u.chi_n = chi_max * n_max;
    u.majorant = u.chi_n * (dev_[c] + u.far);
    // The midpoint lies between the own band and the partner's: chi there is bounded by the running
    // maximum from the own band outward. Then the bands' bounds B_b a_b, cumulated.
    const int own = grid.own_band(row);
    for (int b = own + 1; b < nb; ++b) band_chi_[b] = std::max(band_chi_[b], band_chi_[b - 1]);
    for (int b = own - 1; b >= 0; --b) band_chi_[b] = std::max(band_chi_[b], band_chi_[b + 1]);
    double total = 0;
    for (int b = 0; b < nb; ++b) {
      const double bound = band_chi_[b] * band_nw_[b] * bands[b].max_share;
      total += bound > 0 ? bound : 0.0;
      band_cum_[b] = total;
    }
    if (!(u.majorant > 0) || !(total > 0)) continue;
    // The draw chosen from the bounds alone (before any candidate): both are exact.
    const bool by_bands = band_candidate_cost * total < u.majorant;
    const double expected = rate_factor * nc * (by_bands ? total : u.majorant);
    const long long m = static_cast<long long>(expected + rng.uniform());
    tally.candidates += m;
    if (by_bands) {
      ++tally.band_cells;
      collide_by_bands(p, grid, occ, density, c, m, rng, tally);
    } else {
      collide_uniform(p, grid, occ, density, c, m, u, rng, tally);
    }
  }
}

template <class Law, bool Spin>
void EnskogCollider<Law, Spin>::collide_uniform(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                                                const std::vector<double>& density, int c, long long m,
                                                const UniformBounds& b, RandomStream& rng, CollisionTally& tally) {
  const int nc = occ.count[c], a = occ.start[c];
  const double far = b.far, w_max = dev_[c] + far;
  const double inv_chi_n = 1.0 / b.chi_n, pre = b.chi_all * inv_chi_n;
  const double u_scale = w_max * 0x1.0p-32;
  const double ux = ux_[c], uz = uz_[c];
  // Two stages per chunk of candidates: first everything that needs no velocity (the random words,
  // i, u, s, the partner's cell and j: independent candidates with hardly a branch, which the CPU
  // overlaps), then, in order, the tests on the current velocities (collisions change them on the
  // way) with one combined branch. Same acceptance rule as one candidate at a time.
  for (long long done = 0; done < m; done += chunk) {
    const int batch = static_cast<int>(std::min<long long>(chunk, m - done));
    for (int k = 0; k < batch; ++k) {
      // Word 1: the low half picks i, the high half is u, uniform on [0, w_max), which serves both
      // the thinning and the final test (accept iff u < chi n G / (chi n)_max: probability
      // chi n G / ((chi n)_max w_max) as required). Word 2: the direction s and j in its cell.
      const std::uint64_t w1 = rng.word(), w2 = rng.word();
      const int i = a + static_cast<int>(RandomStream::index_from(static_cast<std::uint32_t>(w1), nc));
      double sx, sz;
      rng.unit_vector_from(static_cast<std::uint32_t>(w2), sx, sz);
      const int cp = grid.cell_of_point(p.x[i] + d_ * sx, p.z[i] + d_ * sz);
      const int np = cp < 0 ? 0 : occ.count[cp];
      // No partner (beyond a wall, empty cell): j = i, which the second stage rejects.
      const int pick = static_cast<int>(RandomStream::index_from(static_cast<std::uint32_t>(w2 >> 32), np));
      st_i_[k] = i, st_j_[k] = np == 0 ? i : occ.start[cp] + pick, st_cp_[k] = cp;
      st_u_[k] = static_cast<double>(w1 >> 32) * u_scale;
      st_sx_[k] = sx, st_sz_[k] = sz;
    }
    for (int k = 0; k < batch; ++k) {
      const int i = st_i_[k], j = st_j_[k];
      const double u = st_u_[k], sx = st_sx_[k], sz = st_sz_[k];
      // Thinning: chi n G / (chi n)_max <= w_i = |v_i - u_c| + far, so u >= w_i rejects (tested as
      // t = u - far >= |v_i - u_c|, without a square root; the uniform is reused below).
      const double cx = p.vx[i] - ux, cz = p.vz[i] - uz;
      const double c2 = cx * cx + cz * cz;
      const double t = u - far;
      const bool thinned = (t >= 0) & (t * t >= c2);
      const double G = (p.vx[i] - p.vx[j]) * sx + (p.vz[i] - p.vz[j]) * sz;
      // chi at the midpoint is at most chi_all: most candidates (all with G <= 0, and j = i) fail
      // this bound before the midpoint's cell is looked up.
      const int cp = st_cp_[k] < 0 ? c : st_cp_[k];
      const double nG = density[cp] * G;
      if (thinned | !(u < nG * pre) | (j == i)) continue;
      int cm = grid.cell_of_point(p.x[i] + 0.5 * d_ * sx, p.z[i] + 0.5 * d_ * sz);
      if (cm < 0) cm = c;
      const double accept = chi_[cm] * nG * inv_chi_n;  // times w_max: u's scale
      if (accept > std::sqrt(c2) + far) ++tally.violations;  // acceptance probability above 1
      if (u >= accept) continue;
      collide_pair(p, i, j, c, cp, sx, sz, G, tally);
    }
  }
}

template <class Law, bool Spin>
void EnskogCollider<Law, Spin>::collide_by_bands(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                                                 const std::vector<double>& density, int c, long long m,
                                                 RandomStream& rng, CollisionTally& tally) {
  const int nc = occ.count[c], a = occ.start[c];
  const std::vector<PartnerBand>& bands = grid.partner_bands(c / grid.columns());
  const int nb = static_cast<int>(bands.size());
  const double inv_d = 1.0 / d_;
  // One uniform U on [0, total) picks the band (with probability B_b a_b / total) and, less the
  // bands below, gives u uniform on [0, B_b a_b) for the acceptance: accept iff
  // u < A_i chi(mid) n G. The candidates of all bands come in one random sequence, as in the
  // uniform draw (a fixed order of directions biases the updates of velocities inside the step).
  const double U_scale = band_cum_.back() * 0x1.0p-32;
  for (long long done = 0; done < m; done += chunk) {
    const int batch = static_cast<int>(std::min<long long>(chunk, m - done));
    for (int k = 0; k < batch; ++k) {
      // Word 1: the low half picks i, the high half the band and u. Word 2: the low 31 bits place
      // the direction in the band's arc, bit 31 its side (+x or -x), the high half picks j.
      const std::uint64_t w1 = rng.word(), w2 = rng.word();
      const int i = a + static_cast<int>(RandomStream::index_from(static_cast<std::uint32_t>(w1), nc));
      const double U = static_cast<double>(w1 >> 32) * U_scale;
      const int b = std::min(
          static_cast<int>(std::upper_bound(band_cum_.begin(), band_cum_.end(), U) - band_cum_.begin()), nb - 1);
      const PartnerBand& band = bands[b];
      // sin(phi) of a uniform angle has the arcsine law: the angles whose partner height lies in
      // the band are [asin(y_lo), asin(y_hi)] (and their mirror images in x).
      const double y_lo = std::clamp((band.lo - p.z[i]) * inv_d, -1.0, 1.0);
      const double y_hi = std::clamp((band.hi - p.z[i]) * inv_d, -1.0, 1.0);
      const double phi_lo = std::asin(y_lo), phi_hi = std::asin(y_hi);
      const double v = static_cast<double>(w2 & 0x7fffffffu) * 0x1.0p-31;
      const double phi = phi_lo + v * (phi_hi - phi_lo);
      const double sz = std::sin(phi), cx = std::cos(phi);
      const double sx = (w2 & 0x80000000u) ? -cx : cx;
      const int cp = grid.cell_of_point(p.x[i] + d_ * sx, p.z[i] + d_ * sz);
      const int np = cp < 0 ? 0 : occ.count[cp];
      // No partner (beyond a wall, empty cell): j = i, which the second stage rejects.
      const int pick = static_cast<int>(RandomStream::index_from(static_cast<std::uint32_t>(w2 >> 32), np));
      st_i_[k] = i, st_j_[k] = np == 0 ? i : occ.start[cp] + pick, st_cp_[k] = cp;
      st_u_[k] = U - (b > 0 ? band_cum_[b - 1] : 0.0);
      st_band_[k] = b;
      st_share_[k] = (phi_hi - phi_lo) * std::numbers::inv_pi;
      st_sx_[k] = sx, st_sz_[k] = sz;
    }
    for (int k = 0; k < batch; ++k) {
      const int i = st_i_[k], j = st_j_[k];
      const double u = st_u_[k], sx = st_sx_[k], sz = st_sz_[k];
      const int b = st_band_[k];
      const double chi_b = band_chi_[b], bound = band_cum_[b] - (b > 0 ? band_cum_[b - 1] : 0.0);
      const double G = (p.vx[i] - p.vx[j]) * sx + (p.vz[i] - p.vz[j]) * sz;
      const int cp = st_cp_[k] < 0 ? c : st_cp_[k];
      const double snG = st_share_[k] * density[cp] * G;
      // chi at the midpoint is at most chi_b: most candidates (all with G <= 0, and j = i) fail this
      // bound before the midpoint's cell is looked up.
      if (!(u < snG * chi_b) | (j == i)) continue;
      int cm = grid.cell_of_point(p.x[i] + 0.5 * d_ * sx, p.z[i] + 0.5 * d_ * sz);
      if (cm < 0) cm = c;
      const double accept = chi_[cm] * snG;
      if (accept > bound) ++tally.violations;  // acceptance probability above 1
      if (u >= accept) continue;
      collide_pair(p, i, j, c, cp, sx, sz, G, tally);
    }
  }
}

template <class Law, bool Spin>
void EnskogCollider<Law, Spin>::collide_pair(ParticleArrays& p, int i, int j, int c, int cp, double sx, double sz,
                                             double G, CollisionTally& tally) {
  ++tally.collisions;
  ++cell_collisions_[c], ++cell_collisions_[cp];
  const double vz_j = p.vz[j];
  const double vx_i = p.vx[i], vz_i = p.vz[i], vx_j = p.vx[j];  // for the closure fields
  if constexpr (Spin) {
    tally.dissipated +=
        collide_rough(law_, rough_, m_, sx, sz, G, p.vx[i], p.vz[i], p.spin[i], p.vx[j], p.vz[j], p.spin[j]);
  } else {
    tally.dissipated += collide_smooth(law_, m_, sx, sz, G, p.vx[i], p.vz[i], p.vx[j], p.vz[j]);
  }
  if (stress_) {
    const double gain_j = m_ * (p.vz[j] - vz_j);  // i gains the opposite
    stress_->add(p.z[i], p.z[j], p.z[j] > p.z[i] ? gain_j : -gain_j);
  }
  if (closure_) [[unlikely]] {
    // Both disks' velocities change (the symmetric map); the momentum moves between the two centres
    // where they are: j is a disk of the cell holding x_i + d s, not at that point, so the heights
    // are z_i and z_j (which makes the balances at the nodes exact). The horizontal separation is
    // the contact geometry's, -d s_x: j's x lies anywhere in its cell's column, which may span the box.
    closure_->pair({p.z[i], p.z[j], -d_ * sx, p.z[i] - p.z[j], vx_i, vz_i, vx_j, vz_j, p.vx[i], p.vz[i], p.vx[j], p.vz[j],
                    G, piston_z_, piston_v_});
  }
  // Keep the bounds of the two cells valid for the cells still to come.
  dev_[c] = std::max(dev_[c], norm(p.vx[i] - ux_[c], p.vz[i] - uz_[c]));
  dev_[cp] = std::max(dev_[cp], norm(p.vx[j] - ux_[cp], p.vz[j] - uz_[cp]));
}

}  // namespace vgas::dsmc
