#pragma once
// A measured value with its standard error: what every observable, power and fitted number of a
// Result is (core/run/result.hpp), and what the statistics of core/stats/ return.
#include <cmath>
#include <limits>

namespace vgas {

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double stderr_ = std::numeric_limits<double>::quiet_NaN();  // one standard error
  // The relative standard error of stderr_ itself where the Gamma method estimated it
  // (core/stats/correlated_error.hpp), else 0; the stopping rule reads it (core/run/stopping_rule.hpp).
  double stderr_uncertainty = 0;
  bool known() const { return std::isfinite(value); }
  double relative_error() const { return stderr_ / std::abs(value); }
};

}  // namespace vgas
