#include "core/stats/correlated_error.hpp"

#include <algorithm>
#include <cmath>
#include <gsl/gsl_statistics_double.h>
#include <limits>
#include <stdexcept>

namespace vgas {

namespace {

// [choice] The fewest pairs an alternating series is paired into (below, its own error is kept).
constexpr std::size_t min_paired_samples = 16;

// Error of the mean of `x` about `mean` (Wolff 2004, Sec. 3.3, the UWerr algorithm).
CorrelatedMean gamma_method(const std::vector<double>& x, double mean, bool at_least_independent = false,
                            bool paired_before = false) {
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
  double c = C(c0 / double(n));  // each Gamma(t) is biased low by Var(mean) ~ C / n
  if (at_least_independent) c = std::max(c, G[0] * (1 + 1.0 / double(n)));
  out.mean.stderr_ = std::sqrt(std::abs(c) / double(n));
  // Wolff Eq. (42) (Madras-Sokal): delta(tau_int) = tau_int sqrt(2 (2W + 1) / n); the error goes as
  // sqrt(tau_int), so its relative error is half that.
  out.mean.stderr_uncertainty = std::sqrt((2.0 * double(W) + 1) / (2.0 * double(n)));
  out.tau_int = 0.5 * c / (G[0] + c0 / double(n));
  out.window = static_cast<int>(W);
  // A strongly anticorrelated series (tau_int < 1/4: a bed in a period-2 state, lag-1
  // autocorrelation ~ -1) leaves the window's sum near or below zero, and its magnitude then says
  // nothing about the mean's variance (a bed hitting the lid every other cycle stated 5x the error
  // its seeds scatter by). The mean is that of the pairs of consecutive samples, whose series has no
  // alternation left: its error is taken there. Once paired, pairs still anticorrelated (tau_int
  // more than one standard error of a lag-1 autocorrelation, 1/sqrt(n), below 1/2) are paired
  // again: the window stops at the first negative lag and leaves the further negative ones out (an
  // AR(1) with phi = -0.6 read 1.2x its variance paired once; tests/unit/core_correlated_error.cpp).
  const double pair_below = paired_before ? 0.5 - 1 / std::sqrt(double(n)) : 0.25;
  // Too short to pair (a precision target's first test can come at 20 cycles): an anticorrelated-
  // looking sum is as likely the noise of a few lags, and it shrank errors toward zero (2-5% of
  // independent series of 16-24 samples below a third of their error; tests/unit/core_correlated_error.cpp).
  // The error of independent samples: an upper bound where the anticorrelation is real.
  if (!at_least_independent && !paired_before && out.tau_int < pair_below && n < 2 * min_paired_samples)
    return gamma_method(x, mean, true);
  if (!at_least_independent && out.tau_int < pair_below && n >= 2 * min_paired_samples) {
    std::vector<double> pairs(n / 2);
    for (std::size_t j = 0; j < pairs.size(); ++j) pairs[j] = 0.5 * (x[2 * j] + x[2 * j + 1]);
    CorrelatedMean paired = gamma_method(pairs, mean, false, true);
    paired.mean.value = mean;
    paired.tau_int = 0.5 * double(n) * paired.mean.stderr_ * paired.mean.stderr_ / G[0];  // in samples of x
    paired.window = 2 * paired.window + 1;
    return paired;
  }
  return out;
}

}  // namespace

CorrelatedMean correlated_mean(const std::vector<double>& x, bool at_least_independent) {
  if (x.empty()) return {};
  return gamma_method(x, gsl_stats_mean(x.data(), 1, x.size()), at_least_independent);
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

std::vector<Estimate> correlated_function(const std::vector<std::vector<double>>& series, const MeansFunction& f) {
  const std::size_t inputs = series.size();
  const std::size_t n = inputs ? series[0].size() : 0;
  std::vector<double> mean(inputs, 0.0), step(inputs, 0.0);
  for (std::size_t a = 0; a < inputs; ++a) {
    if (series[a].size() != n) throw std::invalid_argument("correlated_function: series of unequal length");
    if (n == 0) continue;
    mean[a] = gsl_stats_mean(series[a].data(), 1, n);
    const double sd = n > 1 ? gsl_stats_sd_m(series[a].data(), 1, n, mean[a]) : 0.0;
    step[a] = 1e-3 * sd / std::sqrt(double(n));
  }
  const std::vector<double> value = f(mean);
  std::vector<Estimate> out(value.size());
  for (std::size_t k = 0; k < value.size(); ++k) out[k].value = value[k];
  if (n < 2) return out;
  // d f_k / d A_a for every a with a fluctuation (a constant series adds nothing to any error).
  std::vector<std::vector<double>> grad(inputs);
  std::vector<double> shifted = mean;
  for (std::size_t a = 0; a < inputs; ++a) {
    if (!(step[a] > 0)) continue;
    shifted[a] = mean[a] + step[a];
    const std::vector<double> up = f(shifted);
    shifted[a] = mean[a] - step[a];
    const std::vector<double> down = f(shifted);
    shifted[a] = mean[a];
    grad[a].resize(value.size());
    for (std::size_t k = 0; k < value.size(); ++k) grad[a][k] = (up[k] - down[k]) / (2 * step[a]);
  }
  std::vector<double> projected(n);
  for (std::size_t k = 0; k < value.size(); ++k) {
    if (!std::isfinite(value[k])) continue;
    std::fill(projected.begin(), projected.end(), 0.0);
    bool defined = true;
    for (std::size_t a = 0; a < inputs && defined; ++a) {
      if (grad[a].empty()) continue;
      const double d = grad[a][k];
      if (!std::isfinite(d)) defined = false;
      else if (d != 0)
        for (std::size_t i = 0; i < n; ++i) projected[i] += d * (series[a][i] - mean[a]);
    }
    if (!defined) continue;
    const CorrelatedMean c = gamma_method(projected, 0.0, true);
    out[k].stderr_ = c.mean.stderr_;
    out[k].stderr_uncertainty = c.mean.stderr_uncertainty;
  }
  return out;
}

}  // namespace vgas
