#include "core/profile_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/batch_means.hpp"

namespace vgas {

ProfileAccumulator::ProfileAccumulator(double z_lo, double z_hi, int bins, double width, double mass, int phase_bins)
    : z_lo_(z_lo), z_hi_(z_hi), inv_dz_(bins / (z_hi - z_lo)), width_(width), mass_(mass), bins_(bins),
      phase_bins_(phase_bins) {
  sets_.resize(1 + std::max(phase_bins, 0));
  for (std::size_t k = 0; k < sets_.size(); ++k) {
    sets_[k].current = empty_sums();
    if (k > 0) {
      sets_[k].phase_lo = double(k - 1) / phase_bins;
      sets_[k].phase_hi = double(k) / phase_bins;
    }
  }
}

ProfileAccumulator::Sums ProfileAccumulator::empty_sums() const {
  Sums s;
  s.w.assign(bins_, 0.0);
  s.vx2.assign(bins_, 0.0);
  s.vz.assign(bins_, 0.0);
  s.vz2.assign(bins_, 0.0);
  return s;
}

void ProfileAccumulator::add_time(double weight, double phase) {
  sets_[0].current_time += weight;
  if (phase_bins_ > 0) sets_[1 + phase_bin(phase)].current_time += weight;
}

void ProfileAccumulator::next_batch() {
  for (auto& s : sets_) {
    if (s.current_time <= 0) continue;
    s.batches.push_back(s.current);
    s.time.push_back(s.current_time);
    s.current = empty_sums();
    s.current_time = 0;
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
  for (int b = 0; b < bins_; ++b) {
    // Pooled values over all batches, errors from the scatter of the batch values.
    double W = 0, X2 = 0, Z = 0, Z2 = 0;
    for (auto& bs : s.batches) W += bs.w[b], X2 += bs.vx2[b], Z += bs.vz[b], Z2 += bs.vz2[b];
    n[b] = W / total_time / (width_ * dz);
    if (W > 0) {
      uz[b] = Z / W;
      Tx[b] = mass_ * X2 / W;
      Tz[b] = mass_ * (Z2 / W - uz[b] * uz[b]);
      T[b] = 0.5 * (Tx[b] + Tz[b]);
    }
    std::vector<double> bn, bT, bTx, bTz, bu;
    for (std::size_t k = 0; k < nb; ++k) {
      const Sums& bs = s.batches[k];
      bn.push_back(bs.w[b] / s.time[k] / (width_ * dz));
      if (bs.w[b] > 0) {
        const double u = bs.vz[b] / bs.w[b], tx = mass_ * bs.vx2[b] / bs.w[b],
                     tz = mass_ * (bs.vz2[b] / bs.w[b] - u * u);
        bu.push_back(u), bTx.push_back(tx), bTz.push_back(tz), bT.push_back(0.5 * (tx + tz));
      }
    }
    p.field_stderr["n"][b] = mean_and_stderr(bn).stderr_;
    if (bT.size() == nb) {
      p.field_stderr["T"][b] = mean_and_stderr(bT).stderr_;
      p.field_stderr["T_x"][b] = mean_and_stderr(bTx).stderr_;
      p.field_stderr["T_z"][b] = mean_and_stderr(bTz).stderr_;
      p.field_stderr["u_z"][b] = mean_and_stderr(bu).stderr_;
    }
  }
  return p;
}

std::vector<ProfileSet> ProfileAccumulator::result() const {
  std::vector<ProfileSet> out;
  for (auto& s : sets_) out.push_back(finish(s));
  return out;
}

Estimate ProfileAccumulator::bed_temperature() const {
  // Per batch: sum_b n_b T_b / sum_b n_b, with n_b ~ w_b (same bin width), T_b from the bin's own mean.
  const Set& s = sets_[0];
  std::vector<double> values;
  auto bed_T = [this](const Sums& bs) {
    double num = 0, den = 0;
    for (int b = 0; b < bins_; ++b) {
      if (bs.w[b] <= 0) continue;
      const double u = bs.vz[b] / bs.w[b];
      const double t = 0.5 * mass_ * (bs.vx2[b] / bs.w[b] + bs.vz2[b] / bs.w[b] - u * u);
      num += bs.w[b] * t;
      den += bs.w[b];
    }
    return den > 0 ? num / den : std::nan("");
  };
  for (auto& bs : s.batches) values.push_back(bed_T(bs));
  Estimate e = mean_and_stderr(values);
  // Pooled value (all batches together) as the estimate; the batch scatter as its error.
  Sums all = empty_sums();
  for (auto& bs : s.batches)
    for (int b = 0; b < bins_; ++b)
      all.w[b] += bs.w[b], all.vx2[b] += bs.vx2[b], all.vz[b] += bs.vz[b], all.vz2[b] += bs.vz2[b];
  if (!s.batches.empty()) e.value = bed_T(all);
  return e;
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
