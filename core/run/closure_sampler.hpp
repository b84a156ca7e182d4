#pragma once
// The coarse-grained fields of the closure test (docs/closure.md), accumulated from a counting
// level's disks, collisions and wall contacts; shared by the particle and DSMC levels.
//
// The construction (Irving–Kirkwood, as in Goldhirsch's coarse graining and MercuryCG) makes the
// balance laws exact: a pair collision moves the impulse J from disk 2 to disk 1 across every height
// between their centres, spread uniformly along the line of centres; its energy moves the same way
// in two halves (from disk 2 to the contact point, then from the contact point to disk 1), and the
// energy lost is deposited at the contact point. With the hat functions W_f(z) of the grid's nodes
// (the bin edges), d/dt sum_i m v_z,i W_f(z_i) = sum_i m v_z,i^2 W_f'(z_i) - m g sum_i W_f(z_i)
// + (collisional transfer) + (wall impulses), exactly for every trajectory, and W_f' is +-1/dz on the
// two bins beside node f: the bin sums of the kinetic and collisional stress are exactly what enters
// the momentum balance of the node. The same holds for mass and energy.
//
// The same bin sums are also kept on a second grid that moves with the piston (heights above its
// contact height, velocities relative to it): the layer the piston drives, unsmeared by the piston's
// motion within a window, where the lab grid's bins are inside the piston for part of the window.
//
// Time integrals over a window of the piston phase are sampled at `samples` times per window and
// cycle, offset by a random fraction of the spacing each cycle (the run's schedule draws it), so
// they are unbiased for any ensemble-mean function of the phase; the node sums at the window's
// boundaries are taken exactly. A window's sums go to its set when it closes; a cycle of windows
// from phase 0 to phase 0 is one unit of the block series that carries the errors.
//
// Units: sampled sums carry weight in s and velocities in m/s (no mass); collisional and wall sums
// are in N s, J and m; see ClosureSampler::field_names().
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/run/result.hpp"

namespace vgas {

struct ClosureGrid {
  double z_lo = 0, z_hi = 0;  // the z grid, bins of equal width
  int bins = 60;
  int phase_windows = 16;     // windows per cycle, from phase 0 (piston lowest)
  int near_piston_bins = 16;  // the piston-frame grid above the piston's contact height (same width)
  double width = 0;           // L, for densities per unit area
  double mass = 0, diameter = 0, g = 0;
  double weight = 1;          // real disks per counted disk (DSMC's W), applied in finish()
};

class ClosureSampler {
 public:
  explicit ClosureSampler(const ClosureGrid& grid);

  // ---- the window boundaries: at phase k / phase_windows, every disk once ----
  // `measuring`: the run is past its transient; windows open only then, and a chain of windows
  // starts only at window 0 (a whole cycle of windows is one block unit).
  void begin_boundary(int window, bool measuring);
  bool boundary_wanted() const { return boundary_wanted_; }
  void boundary_disk(double z, double vx, double vz) {
    if (!boundary_wanted_) return;
    const Hat h = hat(z);
    if (h.bin < 0) return;
    const double e = 0.5 * (vx * vx + vz * vz);
    double* w = boundary_.data();
    const int F = grid_.bins + 1;
    w[h.bin] += 1 - h.s, w[h.bin + 1] += h.s;
    w[F + h.bin] += (1 - h.s) * vz, w[F + h.bin + 1] += h.s * vz;
    w[2 * F + h.bin] += (1 - h.s) * e, w[2 * F + h.bin + 1] += h.s * e;
  }
  void end_boundary();

  // ---- a kinetic sample: `weight` seconds of the open window, every disk once ----
  bool open() const { return open_window_ >= 0; }
  void begin_sample(double weight, double piston_z, double piston_v) {
    sample_weight_ = weight, piston_z_ = piston_z, piston_v_ = piston_v;
    if (open_window_ >= 0) window_time_ += weight;
  }
  void sample_disk(double z, double vx, double vz);

  // ---- events ----
  // A pair collision: disk 1 at height z1, disk 2 at z2, separation (rx, rz) = r1 - r2 (periodic
  // image), velocities before (v1, v2) and after (v1n, v2n), normal approach speed g_n > 0; the
  // piston's height and velocity then.
  struct Pair {
    double z1, z2, rx, rz;
    double v1x, v1z, v2x, v2z, v1nx, v1nz, v2nx, v2nz;
    double g_n;
    double piston_z, piston_v;
  };
  void pair(const Pair& p);
  // A wall contact of a disk at height z: the disk's impulse (N s) and energy gain (J), the wall's
  // velocity u and the normal impact speed relative to the wall.
  void wall(bool lid, double z, double impact_speed, double impulse, double gain, double u);

  // The sums of the complete cycles of windows (partial cycles are left out), with set 0 the sum
  // of the windows.
  void finish(ClosureData& out) const;

  // The named sums (B bins, B + 1 nodes, K piston-frame bins, S speed bins, or 1).
  static std::vector<std::string> field_names();
  // The piston-frame grid's sums are named with this prefix before the lab grid's bin names.
  static constexpr const char* piston_frame = "piston_frame_";
  static constexpr int max_blocks = 64;  // [choice] ~1 MB per window; the errors' own error ~10%
  static std::vector<double> impact_speed_edges();

 private:
  struct Hat {
    int bin;   // -1 outside the grid
    double s;  // position within the bin, 0..1
  };
  // The lab grid's position of a height in bin units. The grid spans exactly the heights a centre
  // reaches, so a disk touching a wall sits on its edge, up to round-off: those are kept inside.
  double lab_u(double z) const {
    const double u = (z - grid_.z_lo) * inv_dz_;
    if (u < 0 && u > -1e-6) return 0.0;
    if (u >= grid_.bins && u < grid_.bins + 1e-6) return grid_.bins * (1 - 1e-15);
    return u;
  }
  Hat hat(double z) const {
    const double u = lab_u(z);
    if (!(u >= 0 && u < grid_.bins)) return {-1, 0};
    const int b = static_cast<int>(u);
    return {b, u - b};
  }
  // One of the two grids of bin sums: the lab's (origin z_lo) or the piston's (origin its contact
  // height, moving).
  struct BinGrid {
    int bins = 0;
    int base = 0;  // offset of its first bin field in a window's sums
    int bin_of(double u) const { return (u >= 0 && u < bins) ? static_cast<int>(u) : -1; }
  };
  // Adds value * (overlap of [a, b] with each bin) / length to the grid's bin field `f`, a and b in
  // bin units of the grid (a segment of the line of centres); a horizontal one goes whole into its bin.
  void spread(const BinGrid& g, int f, double a, double b, double length, double value);
  void sample_bins(const BinGrid& g, double u, double vx, double vz);
  void pair_on(const BinGrid& g, double origin, double frame_v, const Pair& p);
  int speed_bin(double w) const;
  void close_window();

  ClosureGrid grid_;
  double dz_, inv_dz_;
  struct Layout;  // the flat layout of a window's sums (closure_sampler.cpp)
  int stride_ = 0, node_base_ = 0, wall_base_ = 0, spectrum_base_ = 0;
  BinGrid lab_, piston_;
  std::vector<double> window_;    // the open window's sums
  std::vector<double> boundary_;  // the node sums at the current boundary (n, v_z, e)
  bool boundary_wanted_ = false;
  int boundary_window_ = -1;
  bool boundary_measuring_ = false;
  int open_window_ = -1;
  int last_closed_ = -1;  // the window closed at the current boundary, if any
  double sample_weight_ = 0, piston_z_ = 0, piston_v_ = 0;
  double window_time_ = 0;  // the samples' weights: the window's length
  // Per window k: its closed blocks, the current block (whole cycles only) and the cycle being
  // measured; the cycles per block double when max_blocks are full.
  struct Set {
    std::vector<std::vector<double>> blocks;
    std::vector<double> block_time;
    std::vector<double> current, cycle;
    double current_time = 0, cycle_time = 0;
  };
  std::vector<Set> sets_;
  int cycles_per_block_ = 1, cycles_in_block_ = 0;
};

}  // namespace vgas
