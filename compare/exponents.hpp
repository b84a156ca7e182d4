#pragma once
// Exponents theta(n) from a frequency scan at fixed n (docs/physics.md §3): ln X = theta ln V + c over
// the frequencies, for X in {T_total, T_bed, N_c, dI, P}; "no power law" by the 0.25 rule.
#include <map>
#include <string>
#include <vector>

#include "core/run/result.hpp"
#include "core/stats/power_law_fit.hpp"

namespace vgas::compare {

struct ExponentFit {
  std::string level;
  double layers = 0;
  std::string observable;
  PowerLawFit fit;
};

inline const std::vector<std::string>& exponent_observables() {
  static const std::vector<std::string> names{"T_total", "T_bed", "N_c", "dI", "P"};
  return names;
}

// Groups the results by (level, n) and fits each observable against V over the frequencies.
// Points that are incomplete or lack the observable are left out; fewer than 3 points: no fit.
std::vector<ExponentFit> fit_exponents(const std::vector<Result>& results, double max_log_residual = 0.25);

}  // namespace vgas::compare
