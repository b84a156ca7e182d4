#include "core/stats/power_law_fit.hpp"

#include <gsl/gsl_fit.h>

#include <cmath>
#include <stdexcept>

namespace vgas {

PowerLawFit fit_power_law(const std::vector<double>& v, const std::vector<double>& x,
                          double threshold) {
  if (v.size() != x.size() || v.size() < 3)
    throw std::invalid_argument("fit_power_law: need at least 3 paired points");
  std::vector<double> lv(v.size()), lx(x.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v[i] > 0) || !(x[i] > 0)) throw std::invalid_argument("fit_power_law: values must be > 0");
    lv[i] = std::log(v[i]);
    lx[i] = std::log(x[i]);
  }
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(lv.data(), 1, lx.data(), 1, lv.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  PowerLawFit fit;
  fit.theta = c1;
  fit.theta_stderr = std::sqrt(cov11);  // GSL scales the covariance by the residual variance
  fit.intercept = c0;
  fit.points = static_cast<int>(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    fit.max_log_residual = std::max(fit.max_log_residual, std::abs(lx[i] - (c0 + c1 * lv[i])));
  fit.is_power_law = fit.max_log_residual < threshold;
  return fit;
}

}  // namespace vgas
