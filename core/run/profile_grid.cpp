#include "core/run/profile_grid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/stats/correlated_error.hpp"

namespace vgas {

ProfileAccumulator::ProfileAccumulator(double z_lo, double z_hi, int bins, double width, double mass, int phase_bins,
                                       bool time_average)
    : z_lo_(z_lo), z_hi_(z_hi), inv_dz_(bins / (z_hi - z_lo)), width_(width), mass_(mass), bins_(bins),
      phase_bins_(phase_bins), time_average_(time_average || phase_bins <= 0) {
  sets_.resize(1 + std::max(phase_bins, 0));
  for (std::size_t k = 0; k < sets_.size(); ++k) {
    sets_[k].current = empty_sums();
    sets_[k].batches.reserve(max_blocks + 1);
    if (k > 0) {
      sets_[k].phase_lo = double(k - 1) / phase_bins;
      sets_[k].phase_hi = double(k) / phase_bins;
    }
  }
}

ProfileAccumulator::Sums ProfileAccumulator::empty_sums() const {
  Sums s;
  s.data.assign(4 * std::size_t(bins_), 0.0);
  return s;
}

void ProfileAccumulator::add_time(double weight, double phase) {
  sets_[0].current_time += weight;
  if (phase_bins_ > 0) sets_[1 + phase_bin(phase)].current_time += weight;
}

void ProfileAccumulator::next_batch() {
  if (++cycles_in_block_ < cycles_per_block_) return;
  cycles_in_block_ = 0;
  // Every set closes its block together, an empty phase set with an empty block, so block k is the
  // same cycles in every set (T_bed sums the phase sets block by block). Nothing is closed when no
  // sample fell in the block at all (a run's last, already closed block).
  if (sets_[0].current_time <= 0) return;
  for (auto& s : sets_) {
    s.batches.push_back(std::move(s.current));
    s.time.push_back(s.current_time);
    s.current = empty_sums();
    s.current_time = 0;
  }
  if (sets_[0].batches.size() < std::size_t(max_blocks)) return;
  for (auto& s : sets_) merge_neighbours(s);
  cycles_per_block_ *= 2;
}

void ProfileAccumulator::merge_neighbours(Set& s) {
  const std::size_t half = s.batches.size() / 2;
  for (std::size_t k = 0; k < half; ++k) {
    Sums& a = s.batches[2 * k];
    const Sums& b = s.batches[2 * k + 1];
    for (std::size_t i = 0; i < a.data.size(); ++i) a.data[i] += b.data[i];
    if (k > 0) s.batches[k] = std::move(a);
    s.time[k] = s.time[2 * k] + s.time[2 * k + 1];
  }
  // An odd block out stays, as the last (every set closes its blocks together since 2026-12-23, so
  // all hold max_blocks here; kept for safety).
  if (s.batches.size() % 2 == 1 && half > 0) {
    s.batches[half] = std::move(s.batches.back());
    s.time[half] = s.time.back();
    s.batches.resize(half + 1), s.time.resize(half + 1);
  } else if (s.batches.size() % 2 == 0) {
    s.batches.resize(half), s.time.resize(half);
  }
}

ProfileSet ProfileAccumulator::finish(const Set& s) const {
  ProfileSet p;
  p.phase_lo = s.phase_lo;
  p.phase_hi = s.phase_hi;
  const double dz = (z_hi_ - z_lo_) / bins_;
  for (int b = 0; b < bins_; ++b) p.z.push_back(z_lo_ + (b + 0.5) * dz);
  const std::size_t nb = s.batches.size();
  auto& n = p.field["n"];
  auto& T = p.field["T"];
  auto& Tx = p.field["T_x"];
  auto& Tz = p.field["T_z"];
  auto& uz = p.field["u_z"];
  for (auto* f : {&n, &T, &Tx, &Tz, &uz}) f->assign(bins_, std::nan(""));
  for (auto name : {"n", "T", "T_x", "T_z", "u_z"}) p.field_stderr[name].assign(bins_, std::nan(""));
  double total_time = 0;
  for (double t : s.time) total_time += t;
  if (nb == 0 || total_time <= 0) return p;
  std::vector<double> w(nb), vx2(nb), vz(nb), centred(nb), kinetic(nb);
  for (int b = 0; b < bins_; ++b) {
    // Pooled values over all blocks; errors from the correlated block series of each bin, a
    // temperature or a mean velocity as a ratio to the bin's weight (delta method).
    double W = 0, X2 = 0, Z = 0, Z2 = 0;
    for (auto& bs : s.batches) W += bs.w(b), X2 += bs.vx2(b), Z += bs.vz(b), Z2 += bs.vz2(b);
    n[b] = W / total_time / (width_ * dz);
    for (std::size_t k = 0; k < nb; ++k) w[k] = s.batches[k].w(b);
    p.field_stderr["n"][b] = correlated_ratio(w, s.time).mean.stderr_ / (width_ * dz);
    if (!(W > 0)) continue;
    uz[b] = Z / W;
    Tx[b] = mass_ * X2 / W;
    Tz[b] = mass_ * (Z2 / W - uz[b] * uz[b]);
    T[b] = 0.5 * (Tx[b] + Tz[b]);
    for (std::size_t k = 0; k < nb; ++k) {
      const Sums& bs = s.batches[k];
      vx2[k] = bs.vx2(b), vz[k] = bs.vz(b);
      // Second moment about the pooled mean flow: its ratio to w is T_z / m, linearised in u_z.
      centred[k] = bs.vz2(b) - 2 * uz[b] * bs.vz(b) + uz[b] * uz[b] * bs.w(b);
      kinetic[k] = 0.5 * (vx2[k] + centred[k]);
    }
    p.field_stderr["u_z"][b] = correlated_ratio(vz, w).mean.stderr_;
    p.field_stderr["T_x"][b] = mass_ * correlated_ratio(vx2, w).mean.stderr_;
    p.field_stderr["T_z"][b] = mass_ * correlated_ratio(centred, w).mean.stderr_;
    p.field_stderr["T"][b] = mass_ * correlated_ratio(kinetic, w).mean.stderr_;
  }
  return p;
}

std::vector<ProfileSet> ProfileAccumulator::result() const {
  std::vector<ProfileSet> out;
  for (auto& s : sets_) out.push_back(finish(s));
  return out;
}

Estimate ProfileAccumulator::bed_temperature() const {
  // T_bed = sum W T / sum W over the (z, phase) bins, T of each bin about that bin's own mean
  // velocity u (docs/physics.md §3.4): the kinetic energy minus the mean flow's, so the bed's
  // coherent oscillation with the piston is not counted. Over the phase sets when there are
  // any (the time average's u(z) ~ 0 would keep the oscillation in), else over the time average.
  // Each set j counts by its rates per sampled second, E_j / t_j and W_j / t_j (E its thermal
  // energy about its pooled u, W its weight, t its sampled time): a time-uniform average even where
  // the phase bins got unequal sampling time (DSMC's drifting sample phases), T_bed = A / B with
  // A = sum_j E_j / t_j, B = sum_j W_j / t_j.
  // Error (delta method): block k moves A by sum_j (e_kj - (E_j / t_j) t_kj) / t_j and B alike, its
  // own energy about each bin's pooled u linearised in u; a block that sampled a set for less time
  // moves both by its deviation from the set's own rates, not by the missing time (which would
  // read a phase-bin coverage as a temperature change). The blocks are the same cycles in every
  // set (next_batch).
  const std::size_t first = phase_bins_ > 0 ? 1 : 0;
  const std::size_t nb = sets_[first].batches.size();
  if (nb == 0) return {};
  struct SetSums {
    std::vector<double> e, w;  // per block: thermal energy about the pooled u of each bin, weight
    const std::vector<double>* time = nullptr;  // per block: the set's sampled time
    double E = 0, W = 0, t = 0;
  };
  std::vector<SetSums> per_set;
  std::vector<double> u(bins_);
  double A = 0, B = 0;
  for (std::size_t j = first; j < sets_.size(); ++j) {
    const Set& s = sets_[j];
    SetSums ss;
    ss.time = &s.time;
    for (double dt : s.time) ss.t += dt;
    if (!(ss.t > 0)) continue;
    for (int b = 0; b < bins_; ++b) {
      double W = 0, Z = 0;
      for (auto& bs : s.batches) W += bs.w(b), Z += bs.vz(b);
      u[b] = W > 0 ? Z / W : 0.0;
    }
    ss.e.assign(nb, 0.0), ss.w.assign(nb, 0.0);
    for (std::size_t k = 0; k < nb; ++k) {
      const Sums& bs = s.batches[k];
      for (int b = 0; b < bins_; ++b) {
        ss.e[k] += 0.5 * mass_ * (bs.vx2(b) + bs.vz2(b) - 2 * u[b] * bs.vz(b) + u[b] * u[b] * bs.w(b));
        ss.w[k] += bs.w(b);
      }
      ss.E += ss.e[k], ss.W += ss.w[k];
    }
    A += ss.E / ss.t, B += ss.W / ss.t;
    per_set.push_back(std::move(ss));
  }
  if (!(B > 0)) return {};
  const double R = A / B;
  // correlated_ratio(num, den) with den = B / nb every block and num = R den + the block's
  // linearised move of A - R B: its residual series is that move, its value R.
  std::vector<double> num(nb, R * B / nb), den(nb, B / nb);
  for (const SetSums& ss : per_set) {
    const double eps = ss.E / ss.t, omega = ss.W / ss.t;
    for (std::size_t k = 0; k < nb; ++k) {
      const double t_k = (*ss.time)[k];
      num[k] += ((ss.e[k] - eps * t_k) - R * (ss.w[k] - omega * t_k)) / ss.t;
    }
  }
  return correlated_ratio(num, den).mean;
}

ProfileAccumulator bed_temperature_grid(const BedGrid& grid, double z_lo, double z_hi, double width, double mass) {
  return ProfileAccumulator(z_lo, z_hi, grid.z_bins, width, mass, grid.phase_bins, false);
}

double real_disk_contrast(double simulated_contrast, double simulated_disks, double real_disks) {
  if (simulated_disks <= 1) return simulated_contrast;
  const double scale = (real_disks - 1) / (simulated_disks - 1);
  return std::sqrt(std::max(0.0, 1 + scale * (simulated_contrast * simulated_contrast - 1)));
}

int clustering_columns(double width, double diameter) {
  return std::max(4, static_cast<int>(width / (5.0 * diameter)));
}

Clustering clustering_measure(const std::vector<double>& x, double width, int columns) {
  Clustering c;
  const std::size_t N = x.size();
  if (N == 0 || columns < 2) return c;
  std::vector<double> count(columns, 0.0);
  for (double xi : x) {
    double u = std::fmod(xi, width) / width;
    if (u < 0) u += 1;
    count[std::min(columns - 1, static_cast<int>(u * columns))] += 1;
  }
  const double mean = double(N) / columns;
  double var = 0;
  for (double k : count) var += (k - mean) * (k - mean);
  var /= (columns - 1);
  const double cv = std::sqrt(var) / mean;
  // Multinomial counts with a fixed total: E[sum (k - N/c)^2] = N (1 - 1/c), so with the (c - 1)
  // denominator above the expected variance is N/c and cv_random = sqrt(c / N).
  c.contrast = cv / std::sqrt(double(columns) / double(N));
  const int q = std::max(1, columns / 4);
  double best = 0;
  for (int start = 0; start < columns; ++start) {
    double sum = 0;
    for (int k = 0; k < q; ++k) sum += count[(start + k) % columns];
    best = std::max(best, sum);
  }
  c.densest_quarter_fraction = best / double(N);
  return c;
}

}  // namespace vgas
