#include "dsmc/realised_rate.hpp"

#include <algorithm>

namespace vgas::dsmc {

RealisedRate::RealisedRate(int min_count, double memory_steps)
    : min_count_(min_count),
      keep_(1.0 - 1.0 / std::max(memory_steps, 1.0)),
      ready_weight_(0.5 * std::max(memory_steps, 1.0)) {}

void RealisedRate::reset() {
  collisions_.clear(), disk_time_.clear(), disk_steps_.clear();
  weight_ = 0;
}

void RealisedRate::add_step(const std::vector<int>& count, const std::vector<int>& collisions, double dt) {
  if (collisions_.size() != count.size()) {
    reset();
    collisions_.assign(count.size(), 0.0), disk_time_.assign(count.size(), 0.0), disk_steps_.assign(count.size(), 0.0);
  }
  weight_ = keep_ * weight_ + 1.0;
  const double needed = static_cast<double>(min_count_) * weight_;
  double best = 0;
  bool qualified = false;
  for (std::size_t c = 0; c < count.size(); ++c) {
    collisions_[c] = keep_ * collisions_[c] + collisions[c];
    disk_time_[c] = keep_ * disk_time_[c] + count[c] * dt;
    disk_steps_[c] = keep_ * disk_steps_[c] + count[c];
    if (disk_steps_[c] >= needed && disk_time_[c] > 0) best = std::max(best, collisions_[c] / disk_time_[c]), qualified = true;
  }
  if (qualified && weight_ >= ready_weight_) rate_ = best, has_rate_ = true;
}

}  // namespace vgas::dsmc
