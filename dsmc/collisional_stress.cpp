#include "dsmc/collisional_stress.hpp"

#include <cmath>

#include "core/stats/correlated_error.hpp"

namespace vgas::dsmc {

CollisionalStress::CollisionalStress(double z_lo, double z_hi, int bins, double width)
    : z_lo_(z_lo), dz_((z_hi - z_lo) / bins), width_(width), bins_(bins), current_(bins, 0.0) {}

void CollisionalStress::close_cycle(double duration, double weight) {
  if (blocks_.empty() || cycles_in_block_ == 0) blocks_.emplace_back(bins_, 0.0), block_time_.push_back(0.0);
  for (int b = 0; b < bins_; ++b) blocks_.back()[b] += weight * current_[b], current_[b] = 0.0;
  block_time_.back() += duration;
  if (++cycles_in_block_ < cycles_per_block_) return;
  cycles_in_block_ = 0;
  if (static_cast<int>(blocks_.size()) < max_blocks) return;
  // Full: neighbouring blocks merged, twice as many cycles per block from now on.
  const std::size_t half = blocks_.size() / 2;
  for (std::size_t k = 0; k < half; ++k) {
    std::vector<double> merged = blocks_[2 * k];
    for (int b = 0; b < bins_; ++b) merged[b] += blocks_[2 * k + 1][b];
    blocks_[k] = std::move(merged);
    block_time_[k] = block_time_[2 * k] + block_time_[2 * k + 1];
  }
  blocks_.resize(half), block_time_.resize(half);
  cycles_per_block_ *= 2;
}

void CollisionalStress::fill(ProfileSet& p) const {
  auto& value = p.field["p_coll"];
  auto& error = p.field_stderr["p_coll"];
  value.assign(bins_, std::nan("")), error.assign(bins_, std::nan(""));
  std::vector<double> flux(blocks_.size());
  for (int b = 0; b < bins_; ++b) {
    for (std::size_t k = 0; k < blocks_.size(); ++k) flux[k] = blocks_[k][b];
    const CorrelatedMean m = correlated_ratio(flux, block_time_);
    value[b] = m.mean.value / (width_ * dz_);
    error[b] = m.mean.stderr_ / (width_ * dz_);
  }
}

}  // namespace vgas::dsmc
