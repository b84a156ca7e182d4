#include "hydro/cycle_profiles.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "hydro/knudsen.hpp"

namespace vgas::hydro {

CycleProfiles::CycleProfiles(const CycleModel& model, double z_lo, double z_hi, int bins, int phase_bins)
    : model_(model), z_lo_(z_lo), dz_((z_hi - z_lo) / bins), bins_(bins), phase_bins_(phase_bins) {
  sets_.resize(1 + std::max(0, phase_bins));
  for (auto& s : sets_) {
    s.n.assign(bins, 0.0);
    s.nT.assign(bins, 0.0);
    s.nTz.assign(bins, 0.0);
    s.nTx.assign(bins, 0.0);
    s.nu.assign(bins, 0.0);
    s.nKn.assign(bins, 0.0);
  }
}

void CycleProfiles::add(const double* y, double phase) {
  const int K = model_.cells();
  const auto z = model_.heights(y);
  std::vector<double> zc(K), n(K), T(K), Tz(K), Tx(K);
  double zcm = 0;
  for (int j = 0; j < K; ++j) {
    zc[j] = 0.5 * (z[j] + z[j + 1]);
    n[j] = model_.number_density(y, j);
    T[j] = model_.temperature(y, j);
    std::tie(Tz[j], Tx[j]) = model_.temperatures_zx(y, j);
    zcm += model_.cell_mass()[j] * zc[j];
  }
  phases_.push_back(phase);
  z_cm_.push_back(zcm / model_.mass_per_width());
  const auto Kn = local_knudsen(model_.gas(), zc, n, T, model_.g());
  int k = phase_bins_ > 0 ? 1 + std::min(phase_bins_ - 1, int(phase * phase_bins_)) : 0;
  for (Sums* s : {&sets_[0], k > 0 ? &sets_[k] : nullptr}) {
    if (!s) continue;
    ++s->samples;
    for (int j = 0; j < K; ++j) {
      const double u = 0.5 * (y[model_.u_index(j)] + y[model_.u_index(j + 1)]);
      // The bins the cell overlaps, each getting its share of the cell's disks. An edge past the
      // piston's lowest position or the lid (by the integrator's tolerance) is clamped to the range,
      // so every set holds all the disks.
      const double z_hi = z_lo_ + bins_ * dz_;
      const double a = std::clamp(z[j], z_lo_, z_hi), c = std::clamp(z[j + 1], z_lo_, z_hi);
      const double per_length = model_.cell_mass()[j] / std::max(c - a, 1e-12 * dz_);
      const int b0 = std::min(bins_ - 1, int(std::floor((a - z_lo_) / dz_)));
      const int b1 = std::min(bins_ - 1, int(std::floor((c - z_lo_) / dz_)));
      for (int b = b0; b <= b1; ++b) {
        const double lo = z_lo_ + b * dz_;
        const double overlap = c > a ? std::min(c, lo + dz_) - std::max(a, lo) : 1e-12 * dz_;
        if (overlap <= 0) continue;
        const double w = per_length * overlap / dz_;
        s->n[b] += w;
        s->nT[b] += w * T[j];
        s->nTz[b] += w * Tz[j];
        s->nTx[b] += w * Tx[j];
        s->nu[b] += w * u;
        s->nKn[b] += w * Kn[j];
      }
    }
  }
}

ProfileSet CycleProfiles::finish(const Sums& s, double lo, double hi) const {
  ProfileSet p;
  p.phase_lo = lo;
  p.phase_hi = hi;
  auto& n = p.field["n"];
  auto& T = p.field["T"];
  auto& u = p.field["u_z"];
  auto& Tz = p.field["T_z"];
  auto& Tx = p.field["T_x"];
  auto& Kn = p.field["Kn"];
  for (int b = 0; b < bins_; ++b) {
    p.z.push_back(z_lo_ + (b + 0.5) * dz_);
    const double N = s.n[b];
    // Bins the gas never reaches have n = 0 and no temperature (NaN, as at the other levels).
    const double none = std::nan("");
    n.push_back(s.samples > 0 ? N / s.samples : 0.0);
    T.push_back(N > 0 ? s.nT[b] / N : none);
    Tz.push_back(N > 0 ? s.nTz[b] / N : none);
    Tx.push_back(N > 0 ? s.nTx[b] / N : none);
    u.push_back(N > 0 ? s.nu[b] / N : none);
    Kn.push_back(N > 0 ? s.nKn[b] / N : none);
  }
  for (const auto& [name, values] : p.field) p.field_stderr[name] = std::vector<double>(values.size(), 0.0);
  return p;
}

std::vector<ProfileSet> CycleProfiles::result() const {
  std::vector<ProfileSet> out{finish(sets_[0], 0.0, 1.0)};
  for (int k = 1; k <= phase_bins_; ++k)
    out.push_back(finish(sets_[k], double(k - 1) / phase_bins_, double(k) / phase_bins_));
  return out;
}

}  // namespace vgas::hydro
