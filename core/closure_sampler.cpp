#include "core/closure_sampler.hpp"

#include <algorithm>
#include <stdexcept>

namespace vgas {
namespace {

enum class Kind { bins, nodes, near_piston, scalar, speeds };

// Every raw sum of a window (docs/closure.md, "What is measured"). The order is the flat layout.
enum Field : int {
  // per bin: kinetic samples (weight s x velocity powers), collisional transfer, pairs at contact
  k_w, k_vz, k_vx2, k_vz2, k_vz3, k_vx2vz,
  c_zz, c_xx, c_q,
  p_count, p_g, p_g2, p_g3, p_loss,
  // per node: hat-weighted samples, dissipation at the contact point, wall impulse and gain, and the
  // change of the hat-weighted number, v_z and kinetic energy per mass over the window
  n_w, n_vz, n_loss, n_impulse, n_gain, n_dn, n_dvz, n_de,
  // per bin of the piston-frame grid: samples of the velocity relative to the piston
  q_w, q_vz, q_vz2, q_vx2,
  // per wall: contacts, impact speed and its square, energy gain and loss (wall frame), impulse
  wp_hits, wp_speed, wp_speed2, wp_gain, wp_loss, wp_impulse,
  wl_hits, wl_speed, wl_speed2, wl_gain, wl_loss, wl_impulse,
  // per wall and bin of impact speed: contacts, energy brought in the wall frame, energy lost
  sp_hits, sp_brought, sp_lost, sl_hits, sl_brought, sl_lost,
  field_count
};

struct FieldInfo {
  const char* name;
  Kind kind;
};
constexpr std::array<FieldInfo, field_count> fields{{
    {"w", Kind::bins}, {"w_vz", Kind::bins}, {"w_vx2", Kind::bins}, {"w_vz2", Kind::bins}, {"w_vz3", Kind::bins},
    {"w_vx2vz", Kind::bins},
    {"collisional_zz", Kind::bins}, {"collisional_xx", Kind::bins}, {"collisional_energy", Kind::bins},
    {"pairs", Kind::bins}, {"pair_g", Kind::bins}, {"pair_g2", Kind::bins}, {"pair_g3", Kind::bins},
    {"pair_loss", Kind::bins},
    {"node_w", Kind::nodes}, {"node_w_vz", Kind::nodes}, {"node_pair_loss", Kind::nodes},
    {"node_wall_impulse", Kind::nodes}, {"node_wall_gain", Kind::nodes}, {"node_change_n", Kind::nodes},
    {"node_change_vz", Kind::nodes}, {"node_change_e", Kind::nodes},
    {"piston_frame_w", Kind::near_piston}, {"piston_frame_w_vz", Kind::near_piston},
    {"piston_frame_w_vz2", Kind::near_piston}, {"piston_frame_w_vx2", Kind::near_piston},
    {"piston_hits", Kind::scalar}, {"piston_speed", Kind::scalar}, {"piston_speed2", Kind::scalar},
    {"piston_gain", Kind::scalar}, {"piston_loss", Kind::scalar}, {"piston_impulse", Kind::scalar},
    {"lid_hits", Kind::scalar}, {"lid_speed", Kind::scalar}, {"lid_speed2", Kind::scalar},
    {"lid_gain", Kind::scalar}, {"lid_loss", Kind::scalar}, {"lid_impulse", Kind::scalar},
    {"piston_spectrum_hits", Kind::speeds}, {"piston_spectrum_brought", Kind::speeds},
    {"piston_spectrum_lost", Kind::speeds}, {"lid_spectrum_hits", Kind::speeds},
    {"lid_spectrum_brought", Kind::speeds}, {"lid_spectrum_lost", Kind::speeds},
}};

// [choice] The impact spectrum: 10 bins per decade from 1e-4 to 1e2 m/s (the floor speed of a
// piston contact to far above any piston speed); speeds outside go to the end bins.
constexpr double spectrum_lo = 1e-4;
constexpr int spectrum_decades = 6, spectrum_per_decade = 10;
constexpr int spectrum_bins = spectrum_decades * spectrum_per_decade;

}  // namespace

std::vector<std::string> ClosureSampler::field_names() {
  std::vector<std::string> names;
  for (const auto& f : fields) names.emplace_back(f.name);
  return names;
}

std::vector<double> ClosureSampler::impact_speed_edges() {
  std::vector<double> e;
  for (int k = 0; k <= spectrum_bins; ++k) e.push_back(spectrum_lo * std::pow(10.0, double(k) / spectrum_per_decade));
  return e;
}

ClosureSampler::ClosureSampler(const ClosureGrid& grid) : grid_(grid) {
  if (grid.bins < 1 || grid.phase_windows < 1 || !(grid.z_hi > grid.z_lo))
    throw std::invalid_argument("ClosureSampler: an empty grid");
  dz_ = (grid.z_hi - grid.z_lo) / grid.bins;
  inv_dz_ = grid.bins / (grid.z_hi - grid.z_lo);
  offset_.resize(field_count);
  for (int f = 0; f < field_count; ++f) {
    offset_[f] = stride_;
    switch (fields[f].kind) {
      case Kind::bins: stride_ += grid.bins; break;
      case Kind::nodes: stride_ += grid.bins + 1; break;
      case Kind::near_piston: stride_ += grid.near_piston_bins; break;
      case Kind::scalar: stride_ += 1; break;
      case Kind::speeds: stride_ += spectrum_bins; break;
    }
  }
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
  if (open_window_ >= 0) {
    if (boundary_wanted_ && boundary_window_ == (open_window_ + 1) % P) {
      for (int f = 0; f < F; ++f) {
        window_[offset_[n_dn] + f] += boundary_[f];
        window_[offset_[n_dvz] + f] += boundary_[F + f];
        window_[offset_[n_de] + f] += boundary_[2 * F + f];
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
      window_[offset_[n_dn] + f] -= boundary_[f];
      window_[offset_[n_dvz] + f] -= boundary_[F + f];
      window_[offset_[n_de] + f] -= boundary_[2 * F + f];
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

void ClosureSampler::sample_disk(double z, double vx, double vz) {
  const double w = sample_weight_;
  double* o = window_.data();
  const Hat h = hat(z);
  if (h.bin >= 0) {
    const int b = h.bin;
    const double vx2 = vx * vx, vz2 = vz * vz;
    o[offset_[k_w] + b] += w;
    o[offset_[k_vz] + b] += w * vz;
    o[offset_[k_vx2] + b] += w * vx2;
    o[offset_[k_vz2] + b] += w * vz2;
    o[offset_[k_vz3] + b] += w * vz2 * vz;
    o[offset_[k_vx2vz] + b] += w * vx2 * vz;
    o[offset_[n_w] + b] += w * (1 - h.s), o[offset_[n_w] + b + 1] += w * h.s;
    o[offset_[n_vz] + b] += w * vz * (1 - h.s), o[offset_[n_vz] + b + 1] += w * vz * h.s;
  }
  const double above = z - piston_z_ - 0.5 * grid_.diameter;
  if (above >= 0) {
    const double u = above * inv_dz_;
    if (u < grid_.near_piston_bins) {
      const int k = static_cast<int>(u);
      const double rel = vz - piston_v_;
      o[offset_[q_w] + k] += w;
      o[offset_[q_vz] + k] += w * rel;
      o[offset_[q_vz2] + k] += w * rel * rel;
      o[offset_[q_vx2] + k] += w * vx * vx;
    }
  }
}

void ClosureSampler::spread(int f, double a, double b, double length, double value) {
  double* o = window_.data() + offset_[f];
  const double lo = std::min(a, b), hi = std::max(a, b);
  const int first = bin_of(lo), last = bin_of(hi);
  if (first < 0 || last < 0) return;  // a centre outside the grid: cannot happen in the box
  if (first == last) {
    // A horizontal pair (length 0) puts its whole transfer at its height.
    o[first] += value * (length > 0 ? (hi - lo) / length : 1.0);
    return;
  }
  for (int k = first; k <= last; ++k) {
    const double edge_lo = grid_.z_lo + k * dz_, edge_hi = edge_lo + dz_;
    const double overlap = std::min(hi, edge_hi) - std::max(lo, edge_lo);
    if (overlap > 0) o[k] += value * overlap / length;
  }
}

void ClosureSampler::pair(double z1, double z2, double rx, double rz, double v1x, double v1z, double v2x, double v2z,
                          double v1nx, double v1nz, double v2nx, double v2nz, double g_n) {
  if (open_window_ < 0) return;
  const double m = grid_.mass;
  const double Jx = m * (v1nx - v1x), Jz = m * (v1nz - v1z);  // the impulse on disk 1
  // Energy carried from disk 2 to the contact point, and from there to disk 1 (J . mean velocity).
  const double from_2 = 0.5 * (Jx * (v2x + v2nx) + Jz * (v2z + v2nz));
  const double to_1 = 0.5 * (Jx * (v1x + v1nx) + Jz * (v1z + v1nz));
  const double loss = from_2 - to_1;
  const double zc = 0.5 * (z1 + z2), length = std::abs(rz);
  spread(c_zz, z2, z1, length, Jz * rz);
  spread(c_xx, z2, z1, length, Jx * rx);
  spread(c_q, z2, zc, length, rz * from_2);
  spread(c_q, zc, z1, length, rz * to_1);
  const Hat h = hat(zc);
  if (h.bin < 0) return;
  double* o = window_.data();
  o[offset_[p_count] + h.bin] += 1;
  o[offset_[p_g] + h.bin] += g_n;
  o[offset_[p_g2] + h.bin] += g_n * g_n;
  o[offset_[p_g3] + h.bin] += g_n * g_n * g_n;
  o[offset_[p_loss] + h.bin] += loss;
  o[offset_[n_loss] + h.bin] += loss * (1 - h.s), o[offset_[n_loss] + h.bin + 1] += loss * h.s;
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
  const int base = lid ? wl_hits : wp_hits;
  o[offset_[base]] += 1;
  o[offset_[base + 1]] += impact_speed;
  o[offset_[base + 2]] += impact_speed * impact_speed;
  o[offset_[base + 3]] += gain;
  o[offset_[base + 4]] += loss;
  o[offset_[base + 5]] += impulse;
  const int spectrum = lid ? sl_hits : sp_hits, k = speed_bin(impact_speed);
  o[offset_[spectrum] + k] += 1;
  o[offset_[spectrum + 1] + k] += 0.5 * grid_.mass * impact_speed * impact_speed;
  o[offset_[spectrum + 2] + k] += loss;
  const Hat h = hat(z);
  if (h.bin < 0) return;
  o[offset_[n_impulse] + h.bin] += impulse * (1 - h.s), o[offset_[n_impulse] + h.bin + 1] += impulse * h.s;
  o[offset_[n_gain] + h.bin] += gain * (1 - h.s), o[offset_[n_gain] + h.bin + 1] += gain * h.s;
}

void ClosureSampler::finish(ClosureData& out) const {
  out = ClosureData{};
  out.z_lo = grid_.z_lo, out.z_hi = grid_.z_hi, out.bins = grid_.bins;
  out.width = grid_.width, out.mass = grid_.mass, out.diameter = grid_.diameter, out.g = grid_.g;
  out.near_piston_width = dz_;
  out.impact_speed_edges = impact_speed_edges();
  const int P = grid_.phase_windows;
  std::vector<std::vector<std::vector<double>>> blocks(P);  // [set][block][flat]
  std::vector<std::vector<double>> times(P);
  for (int k = 0; k < P; ++k) {
    blocks[k] = sets_[k].blocks;
    times[k] = sets_[k].block_time;
    if (cycles_in_block_ > 0) blocks[k].push_back(sets_[k].current), times[k].push_back(sets_[k].current_time);
  }
  const std::size_t nb = times[0].size();
  if (nb == 0) return;
  out.sets.resize(P + 1);
  for (int k = 0; k <= P; ++k) {
    ClosureSet& s = out.sets[k];
    s.phase_lo = k == 0 ? 0.0 : double(k - 1) / P;
    s.phase_hi = k == 0 ? 1.0 : double(k) / P;
    s.time.assign(nb, 0.0);
    for (int f = 0; f < field_count; ++f) {
      const int len = (f + 1 < field_count ? offset_[f + 1] : stride_) - offset_[f];
      auto& v = s.sums[fields[f].name];
      v.assign(nb * len, 0.0);
      for (std::size_t b = 0; b < nb; ++b)
        for (int j = (k == 0 ? 0 : k - 1); j < (k == 0 ? P : k); ++j)
          for (int i = 0; i < len; ++i) v[b * len + i] += grid_.weight * blocks[j][b][offset_[f] + i];
    }
    for (std::size_t b = 0; b < nb; ++b)
      for (int j = (k == 0 ? 0 : k - 1); j < (k == 0 ? P : k); ++j) s.time[b] += times[j][b];
  }
}

}  // namespace vgas
