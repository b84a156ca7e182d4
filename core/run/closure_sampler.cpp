#include "core/run/closure_sampler.hpp"

#include <algorithm>
#include <stdexcept>

namespace vgas {
namespace {

// The sums of a bin, on either grid (docs/closure.md, "What is measured"): kinetic samples (weight in
// s times velocity powers), the collisional transfer spread along the line of centres, and the
// pairs at their contact point.
enum BinField : int {
  k_w, k_vz, k_vx2, k_vz2, k_vz3, k_vx2vz,
  c_zz, c_xx, c_q,
  p_count, p_g, p_g2, p_g3, p_loss,
  bin_field_count
};
constexpr const char* bin_names[bin_field_count] = {
    "w", "w_vz", "w_vx2", "w_vz2", "w_vz3", "w_vx2vz", "collisional_zz", "collisional_xx", "collisional_energy",
    "pairs", "pair_g", "pair_g2", "pair_g3", "pair_loss"};

// The sums of a node of the lab grid: hat-weighted samples, the dissipation at the contact point, the
// walls' impulse and gain, and the change of the hat-weighted number, v_z and kinetic energy per mass
// over the window.
enum NodeField : int { n_w, n_vz, n_loss, n_impulse, n_gain, n_dn, n_dvz, n_de, node_field_count };
constexpr const char* node_names[node_field_count] = {"node_w",         "node_w_vz",        "node_pair_loss",
                                                      "node_wall_impulse", "node_wall_gain", "node_change_n",
                                                      "node_change_vz", "node_change_e"};

// Per wall: contacts, impact speed and its square, energy gain and loss (wall frame), impulse; and
// per bin of impact speed: contacts, energy brought in the wall's frame, energy lost.
enum WallField : int { w_hits, w_speed, w_speed2, w_gain, w_loss, w_impulse, wall_field_count };
constexpr const char* wall_names[wall_field_count] = {"_hits", "_speed", "_speed2", "_gain", "_loss", "_impulse"};
enum SpectrumField : int { s_hits, s_brought, s_lost, spectrum_field_count };
constexpr const char* spectrum_names[spectrum_field_count] = {"_spectrum_hits", "_spectrum_brought", "_spectrum_lost"};

// [choice] The impact spectrum: 10 bins per decade from 1e-4 to 1e2 m/s (the floor speed of a
// piston contact to far above any piston speed); speeds outside go to the end bins.
constexpr double spectrum_lo = 1e-4;
constexpr int spectrum_decades = 6, spectrum_per_decade = 10;
constexpr int spectrum_bins = spectrum_decades * spectrum_per_decade;

}  // namespace

// The flat layout of a window's sums: lab bins, lab nodes, piston-frame bins, walls, spectra.
struct ClosureSampler::Layout {
  struct Entry {
    std::string name;
    int offset, length;
  };
  std::vector<Entry> entries;
  int node_base = 0, wall_base = 0, spectrum_base = 0, size = 0;

  Layout(int B, int K) {
    auto add = [&](const std::string& name, int length) {
      entries.push_back({name, size, length});
      size += length;
    };
    for (const char* n : bin_names) add(n, B);
    node_base = size;
    for (const char* n : node_names) add(n, B + 1);
    for (const char* n : bin_names) add(std::string(piston_frame) + n, K);
    wall_base = size;
    for (const char* wall : {"piston", "lid"})
      for (const char* n : wall_names) add(std::string(wall) + n, 1);
    spectrum_base = size;
    for (const char* wall : {"piston", "lid"})
      for (const char* n : spectrum_names) add(std::string(wall) + n, spectrum_bins);
  }
};

std::vector<std::string> ClosureSampler::field_names() {
  std::vector<std::string> names;
  for (const auto& e : Layout(1, 1).entries) names.push_back(e.name);
  return names;
}

std::vector<double> ClosureSampler::impact_speed_edges() {
  std::vector<double> e;
  for (int k = 0; k <= spectrum_bins; ++k) e.push_back(spectrum_lo * std::pow(10.0, double(k) / spectrum_per_decade));
  return e;
}

ClosureSampler::ClosureSampler(const ClosureGrid& grid) : grid_(grid) {
  if (grid.bins < 1 || grid.phase_windows < 1 || grid.near_piston_bins < 1 || !(grid.z_hi > grid.z_lo))
    throw std::invalid_argument("ClosureSampler: an empty grid");
  dz_ = (grid.z_hi - grid.z_lo) / grid.bins;
  inv_dz_ = grid.bins / (grid.z_hi - grid.z_lo);
  const Layout layout(grid.bins, grid.near_piston_bins);
  stride_ = layout.size;
  node_base_ = layout.node_base, wall_base_ = layout.wall_base, spectrum_base_ = layout.spectrum_base;
  lab_ = BinGrid{grid.bins, 0};
  piston_ = BinGrid{grid.near_piston_bins, layout.node_base + node_field_count * (grid.bins + 1)};
  window_.assign(stride_, 0.0);
  boundary_.assign(3 * (grid.bins + 1), 0.0);
  sets_.resize(grid.phase_windows);
  for (auto& s : sets_) s.current.assign(stride_, 0.0), s.cycle.assign(stride_, 0.0);
}

void ClosureSampler::begin_boundary(int window, bool measuring) {
  boundary_window_ = window;
  boundary_measuring_ = measuring;
  // The node sums close the open window and open the next one; a chain starts at window 0.
  boundary_wanted_ = measuring && (open_window_ >= 0 || window == 0);
  if (boundary_wanted_) std::fill(boundary_.begin(), boundary_.end(), 0.0);
}

void ClosureSampler::end_boundary() {
  const int F = grid_.bins + 1;
  const int P = grid_.phase_windows;
  double* node = window_.data() + node_base_;
  if (open_window_ >= 0) {
    if (boundary_wanted_ && boundary_window_ == (open_window_ + 1) % P) {
      for (int f = 0; f < F; ++f) {
        node[n_dn * F + f] += boundary_[f];
        node[n_dvz * F + f] += boundary_[F + f];
        node[n_de * F + f] += boundary_[2 * F + f];
      }
      close_window();
    } else {
      // Not the boundary this window ends at (the run stopped measuring): the window is dropped.
      std::fill(window_.begin(), window_.end(), 0.0);
      window_time_ = 0;
      open_window_ = -1;
    }
  }
  const bool chain = boundary_window_ == 0 || last_closed_ == (boundary_window_ + P - 1) % P;
  if (boundary_wanted_ && boundary_measuring_ && chain) {
    if (boundary_window_ == 0)  // a new cycle of windows: nothing of a broken one is kept
      for (auto& t : sets_) std::fill(t.cycle.begin(), t.cycle.end(), 0.0), t.cycle_time = 0;
    for (int f = 0; f < F; ++f) {
      node[n_dn * F + f] -= boundary_[f];
      node[n_dvz * F + f] -= boundary_[F + f];
      node[n_de * F + f] -= boundary_[2 * F + f];
    }
    open_window_ = boundary_window_;
  }
  last_closed_ = -1;
  boundary_wanted_ = false;
}

void ClosureSampler::close_window() {
  Set& s = sets_[open_window_];
  for (int k = 0; k < stride_; ++k) s.cycle[k] += window_[k];
  s.cycle_time += window_time_;
  std::fill(window_.begin(), window_.end(), 0.0);
  window_time_ = 0;
  last_closed_ = open_window_;
  // Windows chain from window 0 only, so the last one closing completes a cycle.
  const bool cycle_done = open_window_ == grid_.phase_windows - 1;
  open_window_ = -1;
  if (!cycle_done) return;
  // A whole cycle of windows: it joins the current block of every set.
  for (auto& t : sets_) {
    for (int k = 0; k < stride_; ++k) t.current[k] += t.cycle[k];
    t.current_time += t.cycle_time;
    std::fill(t.cycle.begin(), t.cycle.end(), 0.0);
    t.cycle_time = 0;
  }
  if (++cycles_in_block_ < cycles_per_block_) return;
  cycles_in_block_ = 0;
  for (auto& t : sets_) {
    t.blocks.push_back(t.current);
    t.block_time.push_back(t.current_time);
    std::fill(t.current.begin(), t.current.end(), 0.0);
    t.current_time = 0;
  }
  if (static_cast<int>(sets_[0].blocks.size()) < max_blocks) return;
  for (auto& t : sets_) {
    const std::size_t half = t.blocks.size() / 2;
    for (std::size_t b = 0; b < half; ++b) {
      std::vector<double> merged = t.blocks[2 * b];
      for (int k = 0; k < stride_; ++k) merged[k] += t.blocks[2 * b + 1][k];
      t.blocks[b] = std::move(merged);
      t.block_time[b] = t.block_time[2 * b] + t.block_time[2 * b + 1];
    }
    t.blocks.resize(half), t.block_time.resize(half);
  }
  cycles_per_block_ *= 2;
}

void ClosureSampler::sample_bins(const BinGrid& g, double u, double vx, double vz) {
  const int b = g.bin_of(u);
  if (b < 0) return;
  double* o = window_.data() + g.base + b;
  const int n = g.bins;
  const double w = sample_weight_, vx2 = vx * vx, vz2 = vz * vz;
  o[k_w * n] += w;
  o[k_vz * n] += w * vz;
  o[k_vx2 * n] += w * vx2;
  o[k_vz2 * n] += w * vz2;
  o[k_vz3 * n] += w * vz2 * vz;
  o[k_vx2vz * n] += w * vx2 * vz;
}

void ClosureSampler::sample_disk(double z, double vx, double vz) {
  const Hat h = hat(z);
  if (h.bin >= 0) {
    sample_bins(lab_, lab_u(z), vx, vz);
    double* node = window_.data() + node_base_;
    const int F = grid_.bins + 1;
    const double w = sample_weight_;
    node[n_w * F + h.bin] += w * (1 - h.s), node[n_w * F + h.bin + 1] += w * h.s;
    node[n_vz * F + h.bin] += w * vz * (1 - h.s), node[n_vz * F + h.bin + 1] += w * vz * h.s;
  }
  sample_bins(piston_, (z - piston_z_ - 0.5 * grid_.diameter) * inv_dz_, vx, vz - piston_v_);
}

void ClosureSampler::spread(const BinGrid& g, int f, double a, double b, double length, double value) {
  double* o = window_.data() + g.base + f * g.bins;
  const double lo = std::min(a, b), hi = std::max(a, b);
  const int first = g.bin_of(lo), last = g.bin_of(hi);
  if (first < 0 && last < 0) return;
  if (first == last) {
    // A horizontal pair (length 0) puts its whole transfer at its height.
    o[first] += value * (length > 0 ? (hi - lo) / length : 1.0);
    return;
  }
  // On the piston-frame grid a segment may run past its top: the part inside is kept.
  for (int k = std::max(first, 0); k <= (last < 0 ? g.bins - 1 : last); ++k) {
    const double overlap = std::min(hi, k + 1.0) - std::max(lo, double(k));
    if (overlap > 0) o[k] += value * overlap / length;
  }
}

void ClosureSampler::pair_on(const BinGrid& g, double origin, double frame_v, const Pair& p) {
  const double m = grid_.mass;
  const double Jx = m * (p.v1nx - p.v1x), Jz = m * (p.v1nz - p.v1z);  // the impulse on disk 1
  // Energy carried from disk 2 to the contact point, and from there to disk 1: J . (mean velocity
  // in the grid's frame).
  const double from_2 = 0.5 * (Jx * (p.v2x + p.v2nx) + Jz * (p.v2z + p.v2nz)) - Jz * frame_v;
  const double to_1 = 0.5 * (Jx * (p.v1x + p.v1nx) + Jz * (p.v1z + p.v1nz)) - Jz * frame_v;
  // Heights in the grid's bin units.
  const bool lab = &g == &lab_;
  const double u1 = lab ? lab_u(p.z1) : (p.z1 - origin) * inv_dz_, u2 = lab ? lab_u(p.z2) : (p.z2 - origin) * inv_dz_;
  const double uc = 0.5 * (u1 + u2);
  const double length = std::abs(u1 - u2);
  spread(g, c_zz, u2, u1, length, Jz * p.rz);
  spread(g, c_xx, u2, u1, length, Jx * p.rx);
  spread(g, c_q, u2, uc, length, p.rz * from_2);
  spread(g, c_q, uc, u1, length, p.rz * to_1);
  const int b = g.bin_of(uc);
  if (b < 0) return;
  double* o = window_.data() + g.base + b;
  const int n = g.bins;
  o[p_count * n] += 1;
  o[p_g * n] += p.g_n;
  o[p_g2 * n] += p.g_n * p.g_n;
  o[p_g3 * n] += p.g_n * p.g_n * p.g_n;
  o[p_loss * n] += from_2 - to_1;
}

void ClosureSampler::pair(const Pair& p) {
  if (open_window_ < 0) return;
  pair_on(lab_, grid_.z_lo, 0.0, p);
  pair_on(piston_, p.piston_z + 0.5 * grid_.diameter, p.piston_v, p);
  const Hat h = hat(0.5 * (p.z1 + p.z2));
  if (h.bin < 0) return;
  const double m = grid_.mass;
  const double loss = 0.5 * m * (p.v1x * p.v1x + p.v1z * p.v1z + p.v2x * p.v2x + p.v2z * p.v2z - p.v1nx * p.v1nx -
                                 p.v1nz * p.v1nz - p.v2nx * p.v2nx - p.v2nz * p.v2nz);
  double* node = window_.data() + node_base_ + n_loss * (grid_.bins + 1);
  node[h.bin] += loss * (1 - h.s), node[h.bin + 1] += loss * h.s;
}

int ClosureSampler::speed_bin(double w) const {
  if (!(w > spectrum_lo)) return 0;
  const int k = static_cast<int>(std::log10(w / spectrum_lo) * spectrum_per_decade);
  return std::min(k, spectrum_bins - 1);
}

void ClosureSampler::wall(bool lid, double z, double impact_speed, double impulse, double gain, double u) {
  if (open_window_ < 0) return;
  double* o = window_.data();
  const double loss = impulse * u - gain;  // the energy lost in the wall's frame
  double* wall = o + wall_base_ + (lid ? wall_field_count : 0);
  wall[w_hits] += 1;
  wall[w_speed] += impact_speed;
  wall[w_speed2] += impact_speed * impact_speed;
  wall[w_gain] += gain;
  wall[w_loss] += loss;
  wall[w_impulse] += impulse;
  double* spectrum = o + spectrum_base_ + (lid ? spectrum_field_count * spectrum_bins : 0);
  const int k = speed_bin(impact_speed);
  spectrum[s_hits * spectrum_bins + k] += 1;
  spectrum[s_brought * spectrum_bins + k] += 0.5 * grid_.mass * impact_speed * impact_speed;
  spectrum[s_lost * spectrum_bins + k] += loss;
  const Hat h = hat(z);
  if (h.bin < 0) return;
  double* node = o + node_base_;
  const int F = grid_.bins + 1;
  node[n_impulse * F + h.bin] += impulse * (1 - h.s), node[n_impulse * F + h.bin + 1] += impulse * h.s;
  node[n_gain * F + h.bin] += gain * (1 - h.s), node[n_gain * F + h.bin + 1] += gain * h.s;
}

void ClosureSampler::finish(ClosureData& out) const {
  out = ClosureData{};
  out.z_lo = grid_.z_lo, out.z_hi = grid_.z_hi, out.bins = grid_.bins;
  out.width = grid_.width, out.mass = grid_.mass, out.diameter = grid_.diameter, out.g = grid_.g;
  out.near_piston_width = dz_;
  out.near_piston_bins = grid_.near_piston_bins;
  out.impact_speed_edges = impact_speed_edges();
  const int P = grid_.phase_windows;
  std::vector<std::vector<std::vector<double>>> blocks(P);  // [window][block][flat]
  std::vector<std::vector<double>> times(P);
  for (int k = 0; k < P; ++k) {
    blocks[k] = sets_[k].blocks;
    times[k] = sets_[k].block_time;
    if (cycles_in_block_ > 0) blocks[k].push_back(sets_[k].current), times[k].push_back(sets_[k].current_time);
  }
  const std::size_t nb = times[0].size();
  if (nb == 0) return;
  const Layout layout(grid_.bins, grid_.near_piston_bins);
  out.sets.resize(P + 1);
  for (int k = 0; k <= P; ++k) {
    ClosureSet& s = out.sets[k];
    s.phase_lo = k == 0 ? 0.0 : double(k - 1) / P;
    s.phase_hi = k == 0 ? 1.0 : double(k) / P;
    const int first = k == 0 ? 0 : k - 1, last = k == 0 ? P : k;  // the windows summed
    s.time.assign(nb, 0.0);
    for (std::size_t b = 0; b < nb; ++b)
      for (int j = first; j < last; ++j) s.time[b] += times[j][b];
    for (const auto& e : layout.entries) {
      auto& v = s.sums[e.name];
      v.assign(nb * e.length, 0.0);
      for (std::size_t b = 0; b < nb; ++b)
        for (int j = first; j < last; ++j)
          for (int i = 0; i < e.length; ++i) v[b * e.length + i] += grid_.weight * blocks[j][b][e.offset + i];
    }
  }
}

}  // namespace vgas
