#pragma once
// The Enskog DSMC collision step (PHYSICS.md §6; Montanero & Santos, PRE 54, 438, 1996; Frezzotti,
// Phys. Fluids 9, 1329, 1997). Per cell c with N_c simulated disks,
//   M_c = 1/2 N_c 2 pi d (chi n)_max w_max dt
// candidate pairs (randomly rounded); for each: i uniform in c, s uniform on the circle, partner j
// uniform in the cell holding x_i + d s; accepted with probability
//   chi(nu at x_i + d s / 2) n(cell of j) Theta(G) G / ((chi n)_max w_max),  G = (v_i - v_j).s.
// n is the REAL number density (weight * simulated count / area). The majorants are exact bounds
// over the cell's reach, refreshed every step: w_max = dev_c + max_c' (|u_c - u_c'| + dev_c'),
// dev = the largest |v - u| in a cell, so |v_i - v_j| <= w_max; post-collision velocities inside
// the step can exceed it (rarely): such candidates are counted as violations (acceptance capped at 1).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/kinetic.hpp"
#include "dsmc/cell_grid.hpp"
#include "dsmc/cell_sort.hpp"
#include "dsmc/pair_collision.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/random_stream.hpp"

namespace vgas::dsmc {

inline double norm(double a, double b) { return std::sqrt(a * a + b * b); }

struct CollisionTally {
  long long candidates = 0;
  long long collisions = 0;
  long long violations = 0;  // candidates whose acceptance probability exceeded 1
  double dissipated = 0;     // J, in simulated-disk units
  // The largest local Enskog collision frequency 2 n d chi sqrt(pi T/m) over the cells holding at
  // least `rate_min_count` disks (T from the cell's own velocity scatter): sets the time step.
  double peak_rate = 0;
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

  // `density` holds the real number density of every cell (1/m^2), `area` its open area (m^2),
  // `weight` the real disks per simulated disk.
  void collide(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ, const std::vector<double>& density,
               const std::vector<double>& area, double weight, double dt, RandomStream& rng, CollisionTally& tally);

  // Per-cell values of the last step (for diagnostics and tests).
  const std::vector<double>& chi() const { return chi_; }
  // Cells with fewer disks do not enter CollisionTally::peak_rate (too noisy).
  void set_rate_min_count(int n) { rate_min_count_ = n; }

 private:
  double cell_moments(const ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                      const std::vector<double>& area, double weight);

  double d_, m_;
  Law law_;
  RoughParams rough_;  // r_t, q and the radius (core/collision_maps.hpp)
  int rate_min_count_ = 10;
  std::vector<double> ux_, uz_, dev_, chi_;
  std::vector<double> reach_count_, reach_area_;  // sums over the columns in reach, per cell
  static constexpr int chunk = 16;  // candidates prepared at once
  std::array<int, chunk> st_i_{}, st_j_{}, st_cp_{};
  std::array<double, chunk> st_u_{}, st_sx_{}, st_sz_{};
};

// chi is evaluated at the density averaged over the cell's reach (the cells within one diameter,
// weighted by open area): thin rows hold few disks, and chi of a fluctuating count would be biased
// upwards (chi is convex) and would inflate the majorant [choice, docs/dsmc.md].
template <class Law, bool Spin>
double EnskogCollider<Law, Spin>::cell_moments(const ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                                               const std::vector<double>& area, double weight) {
  const int cells = static_cast<int>(occ.count.size());
  const int cols = grid.columns();
  double peak2 = 0;
  ux_.resize(cells), uz_.resize(cells), dev_.resize(cells), chi_.resize(cells);
  // Sums over the reach are separable: first over the columns in reach, per row.
  reach_count_.resize(cells), reach_area_.resize(cells);
  for (int c = 0; c < cells; ++c) {
    const int base = c - c % cols;
    double count = 0, open = 0;
    for (int q : grid.columns_in_reach(c % cols)) count += occ.count[base + q], open += area[base + q];
    reach_count_[c] = count, reach_area_[c] = open;
  }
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
    const int row = c / cols, col = c % cols;
    double count = 0, open = 0;
    for (int k : grid.rows_in_reach(row)) count += reach_count_[k * cols + col], open += reach_area_[k * cols + col];
    const double smooth = open > 0 ? weight * count / open : 0.0;
    chi_[c] = capped_pair_correlation(area_fraction_of(smooth, d_));
    if (n >= rate_min_count_) {  // the square of the rate: one square root at the end, not per cell
      const double T_over_m = 0.5 * sum2 / (n - 1);  // per degree of freedom
      const double r = 2.0 * smooth * d_ * chi_[c];
      peak2 = std::max(peak2, r * r * std::numbers::pi * T_over_m);
    }
  }
  return std::sqrt(peak2);
}

template <class Law, bool Spin>
void EnskogCollider<Law, Spin>::collide(ParticleArrays& p, const CellGrid& grid, const CellOccupancy& occ,
                                        const std::vector<double>& density, const std::vector<double>& area,
                                        double weight, double dt, RandomStream& rng, CollisionTally& tally) {
  tally.peak_rate = std::max(tally.peak_rate, cell_moments(p, grid, occ, area, weight));
  const int cols = grid.columns();
  const double rate_factor = std::numbers::pi * d_ * dt;  // 1/2 * 2 pi d dt
  for (int c = 0; c < grid.cells(); ++c) {
    const int nc = occ.count[c];
    if (nc == 0) continue;
    const int row = c / cols, col = c % cols;
    // chi_all also covers the empty cells: the midpoint may lie in one (it bounds chi there for the
    // early rejection below; the majorant uses the occupied cells only, as before).
    double chi_max = 0, chi_all = 0, n_max = 0, far = 0;
    for (int k : grid.rows_in_reach(row))
      for (int q : grid.columns_in_reach(col)) {
        const int cc = k * cols + q;
        chi_all = std::max(chi_all, chi_[cc]);
        if (occ.count[cc] == 0) continue;
        chi_max = std::max(chi_max, chi_[cc]);
        n_max = std::max(n_max, density[cc]);
        const double du = norm(ux_[c] - ux_[cc], uz_[c] - uz_[cc]);
        far = std::max(far, du + dev_[cc]);
      }
    const double w_max = dev_[c] + far;
    const double majorant = chi_max * n_max * w_max;
    if (!(majorant > 0)) continue;
    const double expected = rate_factor * nc * majorant;
    const long long m = static_cast<long long>(expected + rng.uniform());
    tally.candidates += m;
    const double inv_chi_n = 1.0 / (chi_max * n_max), pre = chi_all * inv_chi_n;
    const double u_scale = w_max * 0x1.0p-32;
    const double ux = ux_[c], uz = uz_[c];
    const int a = occ.start[c];
    // Two stages per chunk of candidates: first everything that needs no velocity (the random
    // words, i, u, s, the partner's cell and j: independent candidates with hardly a branch, which
    // the CPU overlaps), then, in order, the tests on the current velocities (collisions change
    // them on the way) with one combined branch. Same acceptance rule as one candidate at a time.
    for (long long done = 0; done < m; done += chunk) {
      const int batch = static_cast<int>(std::min<long long>(chunk, m - done));
      for (int k = 0; k < batch; ++k) {
        // Word 1: the low half picks i, the high half is u, uniform on [0, w_max), which serves
        // both the thinning and the final test (accept iff u < chi n G / (chi n)_max: probability
        // chi n G / ((chi n)_max w_max) as required). Word 2: the direction s and j in its cell.
        const std::uint64_t w1 = rng.word(), w2 = rng.word();
        const int i = a + static_cast<int>(RandomStream::index_from(static_cast<std::uint32_t>(w1), nc));
        double sx, sz;
        rng.unit_vector_from(static_cast<std::uint32_t>(w2), sx, sz);
        const int cp = grid.cell_of_point(p.x[i] + d_ * sx, p.z[i] + d_ * sz);
        const int np = cp < 0 ? 0 : occ.count[cp];
        // No partner (beyond a wall, empty cell): j = i, which the second stage rejects.
        const int pick = static_cast<int>(RandomStream::index_from(static_cast<std::uint32_t>(w2 >> 32), np));
        const int j = np == 0 ? i : occ.start[cp] + pick;
        st_i_[k] = i, st_j_[k] = j, st_cp_[k] = cp;
        st_u_[k] = static_cast<double>(w1 >> 32) * u_scale;
        st_sx_[k] = sx, st_sz_[k] = sz;
      }
      for (int k = 0; k < batch; ++k) {
        const int i = st_i_[k], j = st_j_[k];
        const double u = st_u_[k], sx = st_sx_[k], sz = st_sz_[k];
        // Thinning: G <= w_i = |v_i - u_c| + far <= w_max, so u >= w_i rejects (tested as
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
        ++tally.collisions;
        if constexpr (Spin) {
          tally.dissipated += collide_rough(law_, rough_, m_, sx, sz, G, p.vx[i], p.vz[i], p.spin[i], p.vx[j],
                                            p.vz[j], p.spin[j]);
        } else {
          tally.dissipated += collide_smooth(law_, m_, sx, sz, G, p.vx[i], p.vz[i], p.vx[j], p.vz[j]);
        }
        // Keep the bounds of the two cells valid for the cells still to come.
        dev_[c] = std::max(dev_[c], norm(p.vx[i] - ux_[c], p.vz[i] - uz_[c]));
        dev_[cp] = std::max(dev_[cp], norm(p.vx[j] - ux_[cp], p.vz[j] - uz_[cp]));
      }
    }
  }
}

}  // namespace vgas::dsmc
