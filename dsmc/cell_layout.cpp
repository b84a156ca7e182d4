#include "dsmc/cell_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/model/kinetic.hpp"
#include "dsmc/enskog_collider.hpp"

namespace vgas::dsmc {

DensityHistogram::DensityHistogram(double z_lo, double z_hi, int bins)
    : z_lo_(z_lo), dz_((z_hi - z_lo) / bins), inv_dz_(bins / (z_hi - z_lo)), count_(bins, 0.0), v2_(bins, 0.0),
      open_(bins, 0.0) {}

void DensityHistogram::close_sample(double lowest_centre) {
  samples_ += 1;
  const int n = bins();
  // A bin counts as open for the fraction of it above the lowest possible centre.
  for (int b = 0; b < n; ++b) {
    const double lo = z_lo_ + b * dz_;
    if (lo >= lowest_centre) {
      for (int c = b; c < n; ++c) open_[c] += 1;
      break;
    }
    open_[b] += std::clamp((lo + dz_ - lowest_centre) / dz_, 0.0, 1.0);
  }
}

void DensityHistogram::clear() {
  std::fill(count_.begin(), count_.end(), 0.0);
  std::fill(v2_.begin(), v2_.end(), 0.0);
  std::fill(open_.begin(), open_.end(), 0.0);
  samples_ = 0;
}

namespace {
struct BinState {
  double sims;  // mean simulated disks in the bin
  double mfp;   // local mean free path (inf where empty)
  double scale; // gravity scale height T/(m g) (inf without gravity or when empty)
};
BinState bin_state(const DensityHistogram& h, int b, const LayoutKnobs& k) {
  const double inf = std::numeric_limits<double>::infinity();
  const double sims = h.mean_count(b);
  if (sims <= 0) return {0.0, inf, inf};
  const double n = sims * k.weight / (k.width * h.bin_width());
  const double mfp = enskog_mean_free_path(n, k.diameter, capped_pair_correlation(area_fraction_of(n, k.diameter)));
  const double T = 0.5 * k.mass * h.mean_v2(b);
  const double scale = k.gravity > 0 ? T / (k.mass * k.gravity) : inf;
  return {sims, mfp, scale};
}
}  // namespace

std::vector<double> plan_row_edges(const DensityHistogram& h, const LayoutKnobs& k) {
  const int bins = h.bins();
  const double dz = h.bin_width();
  const double height = bins * dz;
  const double needed = static_cast<double>(k.min_per_cell) * std::max(k.columns, 1);
  std::vector<int> cuts{0};
  double sims = 0, limit = k.max_row_fraction * height;
  for (int b = 0; b < bins; ++b) {
    const BinState s = bin_state(h, b, k);
    sims += s.sims;
    limit = std::min({limit, k.cell_per_mfp * s.mfp, 0.25 * s.scale});
    const double size = (b + 1 - cuts.back()) * dz;
    // Close the row when it has enough disks and one more bin would make it too tall.
    if (sims >= needed && size + dz > limit) {
      cuts.push_back(b + 1);
      sims = 0, limit = k.max_row_fraction * height;
    }
  }
  if (cuts.back() != bins) {
    if (cuts.size() > 1 && sims < needed) cuts.back() = bins;  // too few left: merge into the last row
    else cuts.push_back(bins);
  }
  std::vector<double> edges;
  for (int c : cuts) edges.push_back(h.z_lo() + c * dz);
  edges.back() = h.z_lo() + height;
  return edges;
}

double shortest_collision_time(const DensityHistogram& h, const std::vector<double>& edges, const LayoutKnobs& k) {
  double best = std::numeric_limits<double>::infinity();
  const double dz = h.bin_width();
  for (std::size_t r = 0; r + 1 < edges.size(); ++r) {
    const int a = static_cast<int>(std::lround((edges[r] - h.z_lo()) / dz));
    const int b = std::min(static_cast<int>(std::lround((edges[r + 1] - h.z_lo()) / dz)), h.bins());
    double sims = 0, v2 = 0;
    for (int i = a; i < b; ++i) sims += h.mean_count(i), v2 += h.mean_count(i) * h.mean_v2(i);
    if (sims <= 0 || b <= a) continue;
    const double n = sims * k.weight / (k.width * (b - a) * dz);
    const double T = 0.5 * k.mass * v2 / sims;
    const double chi = capped_pair_correlation(area_fraction_of(n, k.diameter));
    const double rate = 2.0 * n * k.diameter * chi * std::sqrt(std::numbers::pi * T / k.mass);
    if (rate > 0) best = std::min(best, 1.0 / rate);
  }
  return best;
}

}  // namespace vgas::dsmc
