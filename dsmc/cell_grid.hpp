#pragma once
// The collision cells of the DSMC level (docs/physics.md §6): rows along z with arbitrary (graded) edges,
// each row split into `columns` equal columns over the periodic width (columns = 1: cells spanning
// the full width). x is always periodic; z is periodic only for the homogeneous test box.
//
// Each cell knows its "reach": the cells that can hold the partner of a disk in it, i.e. every cell
// within one diameter (the Enskog partner sits at distance d, docs/physics.md §6): the columns in reach
// and the partner bands (below). The majorants of the collision rate are maxima over the reach.
//
// Each row also knows its partner bands: the rows in reach as height intervals in unwrapped
// coordinates (a periodic grid lists the images one period up or down separately), each with the
// largest share of the circle of radius `reach` around a point of the row that falls in the band.
// The collider draws a band first and the partner's direction within it (dsmc/enskog_collider.hpp).
#include <cmath>
#include <vector>

namespace vgas::dsmc {

// One row's share of the weighted density of another (see CellGrid::weighted_density_rows).
struct DensityWeight {
  int row;
  double weight;
};

struct PartnerBand {
  int row;          // the row holding the partner
  double lo, hi;    // its height interval, unwrapped (an image of the row for a periodic grid)
  double max_share; // the largest share of the circle around a point of the own row inside [lo, hi)
  // Around the own row's centre (for the collision rate's estimate): that share, and the mean and
  // mean square of the height component s_z of a direction into the band.
  double centre_share, centre_sz, centre_sz2;
};

class CellGrid {
 public:
  // `z_edges` ascending (rows k span [z_edges[k], z_edges[k+1])); `reach` = d.
  CellGrid(std::vector<double> z_edges, int columns, double width, double reach, bool periodic_z);

  int rows() const { return static_cast<int>(edges_.size()) - 1; }
  int columns() const { return columns_; }
  int cells() const { return rows() * columns_; }
  double width() const { return width_; }
  double column_width() const { return column_width_; }
  double z_lo() const { return edges_.front(); }
  double z_hi() const { return edges_.back(); }
  double row_lo(int k) const { return edges_[k]; }
  double row_hi(int k) const { return edges_[k + 1]; }
  const std::vector<double>& edges() const { return edges_; }

  // Row of a height inside [z_lo, z_hi) (clamped to the first/last row outside).
  int row_of_clamped(double z) const {
    int k;
    if (uniform_rows_) {  // equal rows: arithmetic, checked against the edges only near one
      const double r = (z - edges_.front()) * inv_row_;
      k = static_cast<int>(r);
      k = k < 0 ? 0 : (k >= rows() ? rows() - 1 : k);
      const double frac = r - k;
      if (frac > 1e-9 && frac < 1.0 - 1e-9) return k;
    } else {
      int f = static_cast<int>((z - edges_.front()) * inv_fine_);
      f = f < 0 ? 0 : (f >= fine_bins_ ? fine_bins_ - 1 : f);
      k = fine_to_row_[f];
    }
    while (k > 0 && z < edges_[k]) --k;  // the fine lookup is a hint; the edges are exact
    while (k + 1 < rows() && z >= edges_[k + 1]) ++k;
    return k;
  }
  int column_of(double x) const {
    int c = static_cast<int>(x * inv_column_width_);
    return c < 0 ? 0 : (c >= columns_ ? columns_ - 1 : c);
  }
  // Cell of a disk centre (clamped into the grid: disks are always inside the box).
  int cell_of_disk(double x, double z) const { return row_of_clamped(z) * columns_ + column_of(x); }
  // Cell of an arbitrary point (e.g. where an Enskog partner must sit): x wraps; z wraps for a
  // periodic grid, otherwise -1 outside [z_lo, z_hi) (no partner beyond a wall).
  int cell_of_point(double x, double z) const {
    if (x < 0 || x >= width_) x -= width_ * std::floor(x / width_);
    if (z < edges_.front() || z >= edges_.back()) {
      if (!periodic_z_) return -1;
      const double h = edges_.back() - edges_.front();
      z -= h * std::floor((z - edges_.front()) / h);
      if (z >= edges_.back()) z = edges_.front();
    }
    return row_of_clamped(z) * columns_ + column_of(x);
  }

  // Columns within one reach of column c (including itself).
  const std::vector<int>& columns_in_reach(int c) const { return column_reach_[c]; }
  // The partner bands of row k, ascending in height; own_band(k) is the index of row k itself.
  const std::vector<PartnerBand>& partner_bands(int k) const { return bands_[k]; }
  int own_band(int k) const { return own_band_[k]; }
  // The rows whose densities make up row k's weighted density, the density chi is evaluated at
  // (Fischer & Methfessel, Phys. Rev. A 22, 2836, 1980): the mean density over a disk of diameter
  // `reach` centred at a point of row k, averaged over row k's height. Rows beyond a wall have
  // density 0, so next to a wall the weights sum to less than 1.
  const std::vector<DensityWeight>& weighted_density_rows(int k) const { return density_weights_[k]; }
  double reach() const { return reach_; }

 private:
  std::vector<double> edges_;
  int columns_;
  double width_, column_width_, inv_column_width_;
  bool periodic_z_;
  bool uniform_rows_ = false;
  double inv_row_ = 0;
  int fine_bins_ = 1;
  double inv_fine_ = 0;
  std::vector<int> fine_to_row_;
  std::vector<std::vector<int>> column_reach_;
  double reach_;
  std::vector<std::vector<PartnerBand>> bands_;
  std::vector<int> own_band_;
  std::vector<std::vector<DensityWeight>> density_weights_;
};

}  // namespace vgas::dsmc
