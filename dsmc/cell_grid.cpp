#include "dsmc/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vgas::dsmc {

namespace {

// The share of the circle of radius d around height z that lies in [lo, hi): the height offset
// d sin(phi) of a uniform angle has the arcsine law, P(sin(phi) <= y) = 1/2 + asin(y) / pi.
double circle_share(double z, double lo, double hi, double d) {
  const double a = std::clamp((lo - z) / d, -1.0, 1.0), b = std::clamp((hi - z) / d, -1.0, 1.0);
  return (std::asin(b) - std::asin(a)) / std::numbers::pi;
}

// Its maximum over z in [z0, z1]: between the points where an end of the band is exactly d away,
// both ends move inside [-1, 1] (where the share is convex in z: the arcsine density is convex) or
// one end stays outside (monotone), so the maximum sits at an end of such a piece.
double max_circle_share(double z0, double z1, double lo, double hi, double d) {
  double best = std::max(circle_share(z0, lo, hi, d), circle_share(z1, lo, hi, d));
  for (double z : {lo - d, lo + d, hi - d, hi + d})
    if (z > z0 && z < z1) best = std::max(best, circle_share(z, lo, hi, d));
  return best;
}

// A band's share of the circle around height z and the mean and mean square of sin(phi) over the
// directions into it: phi is uniform on [asin(y_lo), asin(y_hi)] (and its mirror in x).
PartnerBand with_centre_moments(PartnerBand b, double z, double d) {
  const double lo = std::asin(std::clamp((b.lo - z) / d, -1.0, 1.0)), hi = std::asin(std::clamp((b.hi - z) / d, -1.0, 1.0));
  b.centre_share = (hi - lo) / std::numbers::pi;
  if (hi > lo) {
    b.centre_sz = (std::cos(lo) - std::cos(hi)) / (hi - lo);
    b.centre_sz2 = 0.5 - (std::sin(2 * hi) - std::sin(2 * lo)) / (4 * (hi - lo));
  }
  return b;
}

// The weighted density's kernel projected on z: a uniform disk of radius R seen from a height offset
// u R has the cumulative share C(u) = 1/2 + (u sqrt(1 - u^2) + asin(u)) / pi; G is its integral
// from -1, so that averages of C over a row are differences of G.
double integrated_disk_share(double u) {
  if (u <= -1.0) return 0.0;
  if (u >= 1.0) return u;
  const double s = std::sqrt(1.0 - u * u);
  return (u * std::asin(u) + s - s * s * s / 3.0) / std::numbers::pi + 0.5 * u;
}

// The share of a disk of radius R centred at a height uniform in [a, b] that lies in [lo, hi).
double mean_disk_share(double a, double b, double lo, double hi, double R) {
  const auto G = [R](double z) { return integrated_disk_share(z / R); };
  return R * (G(hi - a) - G(hi - b) - G(lo - a) + G(lo - b)) / (b - a);
}

}  // namespace

CellGrid::CellGrid(std::vector<double> z_edges, int columns, double width, double reach, bool periodic_z)
    : edges_(std::move(z_edges)), columns_(std::max(columns, 1)), width_(width), periodic_z_(periodic_z), reach_(reach) {
  if (edges_.size() < 2) throw std::invalid_argument("CellGrid: at least one row is needed");
  column_width_ = width_ / columns_;
  inv_column_width_ = 1.0 / column_width_;
  const int n = rows();
  const double height = edges_.back() - edges_.front();
  double smallest = height;
  for (int k = 0; k < n; ++k) smallest = std::min(smallest, edges_[k + 1] - edges_[k]);
  uniform_rows_ = true;
  for (int k = 0; k <= n; ++k)
    uniform_rows_ = uniform_rows_ && std::abs(edges_[k] - (edges_.front() + height * k / n)) <= 1e-12 * height;
  inv_row_ = n / height;
  // Fine bins no larger than a quarter of the smallest row: the hint is then off by at most one.
  fine_bins_ = static_cast<int>(std::clamp(std::ceil(4.0 * height / smallest), 1.0, 4.0e6));
  inv_fine_ = fine_bins_ / height;
  fine_to_row_.resize(fine_bins_);
  for (int f = 0, k = 0; f < fine_bins_; ++f) {
    const double zf = edges_.front() + (f + 0.5) / inv_fine_;
    while (k + 1 < n && zf >= edges_[k + 1]) ++k;
    fine_to_row_[f] = k;
  }

  // Partner bands: every row (or image) whose span comes closer than `reach` to row k's span, so a
  // point of row k at distance `reach` from the partner can lie in it.
  if (periodic_z_ && height <= reach)  // the images one period up and down would not suffice
    throw std::invalid_argument("CellGrid: a periodic grid must be taller than the reach");
  bands_.assign(n, {});
  own_band_.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    const double lo = edges_[k] - reach, hi = edges_[k + 1] + reach;
    for (int image : periodic_z_ ? std::vector<int>{-1, 0, 1} : std::vector<int>{0})
      for (int j = 0; j < n; ++j) {
        const double b_lo = edges_[j] + image * height, b_hi = edges_[j + 1] + image * height;
        if (!(b_hi > lo && b_lo < hi)) continue;
        // A hair more than the exact maximum: the rounding of the shares must not exceed it.
        const double share = (1.0 + 1e-12) * max_circle_share(edges_[k], edges_[k + 1], b_lo, b_hi, reach);
        if (share > 0) bands_[k].push_back(with_centre_moments({j, b_lo, b_hi, share, 0, 0, 0}, 0.5 * (edges_[k] + edges_[k + 1]), reach));
      }
    std::sort(bands_[k].begin(), bands_[k].end(), [](const PartnerBand& a, const PartnerBand& b) { return a.lo < b.lo; });
    for (int b = 0; b < static_cast<int>(bands_[k].size()); ++b)
      if (bands_[k][b].row == k && bands_[k][b].lo == edges_[k]) own_band_[k] = b;
  }
  // The weighted density's rows: those within half a reach, a subset of the bands (images of a
  // periodic grid summed onto their row).
  density_weights_.assign(n, {});
  for (int k = 0; k < n; ++k)
    for (const PartnerBand& band : bands_[k]) {
      const double R = 0.5 * reach;
      if (band.lo >= edges_[k + 1] + R || band.hi <= edges_[k] - R) continue;  // out of the disk's reach
      const double w = mean_disk_share(edges_[k], edges_[k + 1], band.lo, band.hi, R);
      if (!(w > 0)) continue;
      auto& list = density_weights_[k];
      auto same = std::find_if(list.begin(), list.end(), [&](const DensityWeight& e) { return e.row == band.row; });
      if (same == list.end())
        list.push_back({band.row, w});
      else
        same->weight += w;
    }
  column_reach_.assign(columns_, {});
  const int span = static_cast<int>(std::ceil(reach / column_width_));
  for (int c = 0; c < columns_; ++c) {
    if (2 * span + 1 >= columns_) {
      for (int j = 0; j < columns_; ++j) column_reach_[c].push_back(j);
      continue;
    }
    for (int o = -span; o <= span; ++o) column_reach_[c].push_back(((c + o) % columns_ + columns_) % columns_);
  }
}

}  // namespace vgas::dsmc
