#include "core/stats/batch_means.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_statistics_double.h>

#include "core/stats/correlated_error.hpp"

namespace vgas {

std::vector<double> CycleSeries::batch_means(int batches) const {
  const std::size_t n = values_.size();
  if (n == 0) return {};
  const std::size_t b = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(batches, 1)), 1, n);
  std::vector<double> out(b, 0.0);
  std::vector<double> count(b, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = i * b / n;  // equal-sized batches of consecutive cycles
    out[k] += values_[i];
    count[k] += 1;
  }
  for (std::size_t k = 0; k < b; ++k) out[k] /= count[k];
  return out;
}

Estimate CycleSeries::mean() const { return correlated_mean(values_).mean; }

Estimate mean_and_stderr(const std::vector<double>& s) {
  Estimate e;
  if (s.empty()) return e;
  e.value = gsl_stats_mean(s.data(), 1, s.size());
  e.stderr_ = s.size() > 1 ? gsl_stats_sd_m(s.data(), 1, s.size(), e.value) / std::sqrt(double(s.size()))
                           : std::numeric_limits<double>::quiet_NaN();
  return e;
}

Estimate ratio_of_means(const std::vector<double>& num, const std::vector<double>& den) {
  Estimate e;
  const std::size_t n = std::min(num.size(), den.size());
  if (n == 0) return e;
  const double a = gsl_stats_mean(num.data(), 1, n), b = gsl_stats_mean(den.data(), 1, n);
  if (b == 0) return e;
  e.value = a / b;
  if (n < 2) return e;
  // Var(a/b) ~ (1/b^2) Var(x - (a/b) y) / n for the batch pairs (x, y).
  std::vector<double> resid(n);
  for (std::size_t i = 0; i < n; ++i) resid[i] = num[i] - e.value * den[i];
  const double sd = gsl_stats_sd(resid.data(), 1, n);
  e.stderr_ = sd / std::sqrt(double(n)) / std::abs(b);
  return e;
}

Estimate scaled(Estimate e, double factor) {
  e.value *= factor;
  e.stderr_ *= std::abs(factor);
  return e;
}

}  // namespace vgas
