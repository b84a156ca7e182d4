#pragma once
// Least-squares power law ln X = theta ln V + c (docs/physics.md §3.7), with theta's standard
// error and the paper's rule: no power law when |ln X_obs - ln X_fit| >= max_log_residual anywhere.
#include <vector>

namespace vgas {

struct PowerLawFit {
  double theta = 0, theta_stderr = 0;
  double intercept = 0;
  double max_log_residual = 0;  // max |ln X_obs - ln X_fit|
  bool is_power_law = false;    // max_log_residual < threshold
  int points = 0;
};

// Unweighted fit of ln x against ln v (GSL). Points with x <= 0 are rejected (std::invalid_argument).
PowerLawFit fit_power_law(const std::vector<double>& v, const std::vector<double>& x,
                          double max_log_residual = 0.25);

}  // namespace vgas
