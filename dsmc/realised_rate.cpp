#include "dsmc/realised_rate.hpp"

#include <algorithm>

namespace vgas::dsmc {

void RealisedRate::add_step(const std::vector<int>& count, const std::vector<int>& collisions, double dt) {
  if (collisions_.size() != count.size()) {
    collisions_.assign(count.size(), 0.0), disk_time_.assign(count.size(), 0.0), disk_steps_.assign(count.size(), 0.0);
    steps_ = 0;
  }
  for (std::size_t c = 0; c < count.size(); ++c) {
    collisions_[c] += collisions[c];
    disk_time_[c] += count[c] * dt;
    disk_steps_[c] += count[c];
  }
  ++steps_;
}

double RealisedRate::close_window() {
  double best = 0;
  const double needed = static_cast<double>(min_count_) * steps_;
  for (std::size_t c = 0; c < collisions_.size(); ++c)
    if (disk_steps_[c] >= needed && disk_time_[c] > 0) best = std::max(best, collisions_[c] / disk_time_[c]);
  std::fill(collisions_.begin(), collisions_.end(), 0.0);
  std::fill(disk_time_.begin(), disk_time_.end(), 0.0);
  std::fill(disk_steps_.begin(), disk_steps_.end(), 0.0);
  steps_ = 0;
  return best;
}

}  // namespace vgas::dsmc
