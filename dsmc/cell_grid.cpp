#include "dsmc/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vgas::dsmc {

CellGrid::CellGrid(std::vector<double> z_edges, int columns, double width, double reach, bool periodic_z)
    : edges_(std::move(z_edges)), columns_(std::max(columns, 1)), width_(width), periodic_z_(periodic_z) {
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

  // Rows within `reach` of row k: every row whose span comes closer than `reach` to row k's span.
  row_reach_.assign(n, {});
  for (int k = 0; k < n; ++k) {
    const double lo = edges_[k] - reach, hi = edges_[k + 1] + reach;
    if (!periodic_z_) {  // a contiguous range: rows j with edges_[j+1] > lo and edges_[j] < hi
      const int first = static_cast<int>(std::upper_bound(edges_.begin() + 1, edges_.end(), lo) - edges_.begin()) - 1;
      const int last = static_cast<int>(std::lower_bound(edges_.begin(), edges_.end() - 1, hi) - edges_.begin()) - 1;
      for (int j = std::max(first, 0); j <= std::min(last, n - 1); ++j) row_reach_[k].push_back(j);
      continue;
    }
    for (int j = 0; j < n; ++j) {
      bool near = edges_[j + 1] > lo && edges_[j] < hi;
      if (periodic_z_ && !near)  // images one period up and down
        near = (edges_[j + 1] + height > lo && edges_[j] + height < hi) ||
               (edges_[j + 1] - height > lo && edges_[j] - height < hi);
      if (near) row_reach_[k].push_back(j);
    }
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
