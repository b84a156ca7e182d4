#include "core/correlated_error.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_statistics_double.h>
#include <limits>

namespace vgas {

namespace {

// Error of the mean of `x` about `mean` (Wolff 2004, Sec. 3.3, the UWerr algorithm).
CorrelatedMean gamma_method(const std::vector<double>& x, double mean) {
  CorrelatedMean out;
  out.mean.value = mean;
  const std::size_t n = x.size();
  if (n < 2) return out;
  std::vector<double> dev(n);
  for (std::size_t i = 0; i < n; ++i) dev[i] = x[i] - mean;
  // Gamma(t) = sum_i dev_i dev_{i+t} / (n - t); gsl_stats_covariance_m would divide by n - t - 1.
  auto gamma = [&](std::size_t t) {
    double s = 0;
    for (std::size_t i = 0; i + t < n; ++i) s += dev[i] * dev[i + t];
    return s / double(n - t);
  };
  std::vector<double> G{gamma(0)};
  if (!(G[0] > 0)) {  // all samples equal: no fluctuation to propagate
    out.mean.stderr_ = 0;
    return out;
  }
  const std::size_t t_max = n / 2;
  std::size_t W = t_max;
  double summed_rho = 0;
  for (std::size_t t = 1; t <= t_max; ++t) {
    G.push_back(gamma(t));
    summed_rho += G[t] / G[0];
    const double tau = summed_rho <= 0 ? std::numeric_limits<double>::min()
                                       : gamma_method_S / std::log((summed_rho + 1) / summed_rho);
    if (std::exp(-double(t) / tau) - tau / std::sqrt(double(t) * double(n)) < 0) {
      W = t;
      break;
    }
  }
  auto C = [&](double bias) {
    double c = G[0] + bias;
    for (std::size_t t = 1; t <= W && t < G.size(); ++t) c += 2 * (G[t] + bias);
    return c;
  };
  const double c0 = C(0.0);
  const double c = C(c0 / double(n));  // each Gamma(t) is biased low by Var(mean) ~ C / n
  out.mean.stderr_ = std::sqrt(std::abs(c) / double(n));
  // Wolff Eq. (42) (Madras-Sokal): delta(tau_int) = tau_int sqrt(2 (2W + 1) / n); the error goes as
  // sqrt(tau_int), so its relative error is half that.
  out.mean.stderr_uncertainty = std::sqrt((2.0 * double(W) + 1) / (2.0 * double(n)));
  out.tau_int = 0.5 * c / (G[0] + c0 / double(n));
  out.window = static_cast<int>(W);
  return out;
}

}  // namespace

CorrelatedMean correlated_mean(const std::vector<double>& x) {
  if (x.empty()) return {};
  return gamma_method(x, gsl_stats_mean(x.data(), 1, x.size()));
}

CorrelatedMean correlated_ratio(const std::vector<double>& num, const std::vector<double>& den) {
  const std::size_t n = std::min(num.size(), den.size());
  if (n == 0) return {};
  const double a = gsl_stats_mean(num.data(), 1, n), b = gsl_stats_mean(den.data(), 1, n);
  if (b == 0) return {};
  const double R = a / b;
  std::vector<double> resid(n);
  for (std::size_t i = 0; i < n; ++i) resid[i] = num[i] - R * den[i];
  CorrelatedMean out = gamma_method(resid, 0.0);
  out.mean.value = R;
  out.mean.stderr_ /= std::abs(b);
  return out;
}

}  // namespace vgas
