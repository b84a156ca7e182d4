#pragma once
// The standard error of a time average over correlated cycles (issue 13: batch means of 20 batches
// of a short run understated the seed-to-seed spread 1.3-1.8x, the clustering contrast ~4x, because
// consecutive batches were correlated). Wolff's Gamma method (U. Wolff, "Monte Carlo errors with
// less errors", Comput. Phys. Commun. 156, 143 (2004)): the autocovariance Gamma(t) of the
// per-cycle (or per-block) values is summed over a window W chosen automatically where the
// truncation error exp(-W/tau) and the statistical error sqrt(W/n) of the sum balance (S = 1.5),
// and the bias of Gamma from the subtracted mean is corrected (factor 1 + (2W + 1)/n).
// The error's own relative error, sqrt((2W + 1) / (2n)) (Wolff Eq. 42), goes with it
// (Estimate::stderr_uncertainty).
// A ratio of means (a rate: impulse / time; a bin temperature: moment / weight) is first
// linearised (delta method): the series num_i - R den_i carries the ratio's fluctuations.
#include <functional>
#include <vector>

#include "core/stats/estimate.hpp"

namespace vgas {

struct CorrelatedMean {
  Estimate mean;
  double tau_int = 0.5;  // integrated autocorrelation time in samples (0.5: uncorrelated)
  int window = 0;        // W, the number of lags summed
};

// [choice] Wolff's S: the window is where exp(-W/tau) falls below tau/sqrt(W n), tau from S.
inline constexpr double gamma_method_S = 1.5;

// Mean of equally spaced samples with its error. n < 2: the error is unknown (NaN). A series too
// short to pair (< 32 samples) whose windowed sum reads anticorrelated gets the error of
// independent samples, as with `at_least_independent` (docs/accuracy.md, "Honest error bars").
// `at_least_independent`: the integrated autocorrelation time is at least 1/2, so the error is never
// below that of independent samples. For short series of long blocks (the closure fields' ~30
// blocks): there a noisy negative Gamma(1) otherwise shrinks an error toward zero (measured: the
// balance residuals at 9.6 "errors" on 25 blocks, 3.9 with the floor, 3.9 with naive errors).
CorrelatedMean correlated_mean(const std::vector<double>& samples, bool at_least_independent = false);
// sum(num) / sum(den) with the error of the linearised series num - R den. den summing to 0: unknown.
CorrelatedMean correlated_ratio(const std::vector<double>& num, const std::vector<double>& den);

// Functions of the means of several series of equal length (the delta method, Wolff 2004 Sec. 3.2):
// f maps the vector of means to its values; the error of each value is that of the projected series
// sum_a (df/dA_a)(a_k - A_a), with df/dA_a by central differences on a step of 1e-3 of the error
// of A_a, and at least the error of independent samples (see correlated_mean). A value f does not
// define (NaN) has an unknown error.
using MeansFunction = std::function<std::vector<double>(const std::vector<double>& means)>;
std::vector<Estimate> correlated_function(const std::vector<std::vector<double>>& series, const MeansFunction& f);

}  // namespace vgas
