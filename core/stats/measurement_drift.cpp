#include "core/stats/measurement_drift.hpp"

#include <cmath>
#include <gsl/gsl_fit.h>
#include <numeric>

#include "core/stats/correlated_error.hpp"

namespace vgas {

std::optional<Drift> drift_between_halves(const std::vector<double>& totals, const std::vector<double>& durations,
                                          int batches) {
  const std::size_t n = totals.size(), half = n / 2;
  const int per_half = batches / 2;
  if (per_half < 2 || durations.size() != n || half < std::size_t(per_half)) return std::nullopt;
  auto rate = [&](std::size_t from, std::size_t to) {
    std::vector<double> t(totals.begin() + from, totals.begin() + to), d(durations.begin() + from, durations.begin() + to);
    // The error of each half from its fluctuations about its own linear trend: a trend (what the
    // test looks for) would otherwise read as a long correlation and hide itself. Removing a line
    // through the half's mean leaves its sum, hence the rate, unchanged.
    const double R = std::accumulate(t.begin(), t.end(), 0.0) / std::accumulate(d.begin(), d.end(), 0.0);
    std::vector<double> index(t.size()), resid(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) index[i] = double(i), resid[i] = t[i] - R * d[i];
    double c0, c1, cov00, cov01, cov11, sumsq;
    gsl_fit_linear(index.data(), 1, resid.data(), 1, t.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
    const double mid = 0.5 * double(t.size() - 1);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] -= c1 * (double(i) - mid);
    return correlated_ratio(t, d).mean;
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
