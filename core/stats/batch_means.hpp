#pragma once
// Time averages over whole cycles (docs/physics.md §3). A solver records one total per cycle (e.g. lid
// impulse, time integral of E_kin); the error of a mean comes from the autocorrelation of the
// cycles (core/stats/correlated_error.hpp, issue 13); batch means remain for tests and summaries.
#include <vector>

#include "core/stats/estimate.hpp"

namespace vgas {

class CycleSeries {
 public:
  void add(double per_cycle_total) { values_.push_back(per_cycle_total); }
  std::size_t size() const { return values_.size(); }
  const std::vector<double>& values() const { return values_; }
  // Mean per cycle, with the standard error from the autocorrelation of the cycles
  // (core/stats/correlated_error.hpp).
  Estimate mean() const;
  // Batch sums of consecutive cycles (the last partial batch is folded into the previous ones).
  std::vector<double> batch_means(int batches) const;

 private:
  std::vector<double> values_;
};

// Mean and standard error of independent samples.
Estimate mean_and_stderr(const std::vector<double>& samples);
// Ratio of means sum(num)/sum(den) with the delta-method standard error over paired batches.
Estimate ratio_of_means(const std::vector<double>& num, const std::vector<double>& den);
// scale * estimate
Estimate scaled(Estimate e, double factor);

}  // namespace vgas
