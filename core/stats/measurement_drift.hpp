#pragma once
// Is the measurement a steady state? A rate (a per-cycle total over the cycle durations, e.g. the
// lid impulse -> P) measured over the first and over the second half of the measured cycles, each
// with its own batch-means error: a difference of many standard errors means the state was still
// changing (a transient too short for a cluster to form or a bed to heat), an error the stated
// statistical error does not contain (issue 13: the r = 0.7 cluster after 20 transient cycles).
#include <optional>
#include <vector>

namespace vgas {

struct Drift {
  double relative = 0;         // (second half - first half) / whole-run value
  double relative_stderr = 0;  // its standard error
  double sigma() const { return relative_stderr > 0 ? relative / relative_stderr : 0.0; }
};

// Each half's error from its correlated cycles (core/stats/correlated_error.hpp). Nothing when there are
// too few cycles (each half needs 2 x `batches` / 2 cycles, as if in 2 batches) or the rate is 0.
std::optional<Drift> drift_between_halves(const std::vector<double>& totals, const std::vector<double>& durations,
                                          int batches);

// [choice] A drift beyond this many standard errors is reported (a false alarm once in ~10^4 runs
// per observable for Gaussian batch means; more if batches are correlated).
inline constexpr double drift_alarm_sigma = 4.0;

}  // namespace vgas
