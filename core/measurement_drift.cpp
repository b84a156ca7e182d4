#include "core/measurement_drift.hpp"

#include <cmath>

#include "core/batch_means.hpp"

namespace vgas {

std::optional<Drift> drift_between_halves(const std::vector<double>& totals, const std::vector<double>& durations,
                                          int batches) {
  const std::size_t n = totals.size(), half = n / 2;
  const int per_half = batches / 2;
  if (per_half < 2 || durations.size() != n || half < std::size_t(per_half)) return std::nullopt;
  auto rate = [&](std::size_t from, std::size_t to) {
    CycleSeries t, d;
    for (std::size_t i = from; i < to; ++i) t.add(totals[i]), d.add(durations[i]);
    return ratio_of_means(t.batch_means(per_half), d.batch_means(per_half));
  };
  const Estimate first = rate(0, half), second = rate(n - half, n);
  const double whole = 0.5 * (first.value + second.value);
  if (!(std::abs(whole) > 0) || !std::isfinite(first.stderr_) || !std::isfinite(second.stderr_)) return std::nullopt;
  Drift d;
  d.relative = (second.value - first.value) / std::abs(whole);
  d.relative_stderr = std::hypot(first.stderr_, second.stderr_) / std::abs(whole);
  return d;
}

}  // namespace vgas
