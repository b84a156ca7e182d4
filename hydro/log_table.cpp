#include "hydro/log_table.hpp"

#include <gsl/gsl_interp.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/scene/errors.hpp"

namespace vgas::hydro {

LogTable::LogTable(const std::function<double(double)>& f, double x_lo, double x_hi, double nodes_per_unit) {
  const std::size_t n = std::max<std::size_t>(4, static_cast<std::size_t>(std::ceil((x_hi - x_lo) * nodes_per_unit)) + 1);
  x_.resize(n);
  y_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] = x_lo + (x_hi - x_lo) * double(i) / double(n - 1);
    y_[i] = f(x_[i]);
    if (!std::isfinite(y_[i])) throw RuntimeFailure("hydro: a tabulated r(v) average is not finite");
  }
  auto* s = gsl_interp_alloc(gsl_interp_cspline, n);
  gsl_interp_init(s, x_.data(), y_.data(), n);
  spline_ = s;
}

void LogTable::release() {
  if (spline_) gsl_interp_free(static_cast<gsl_interp*>(spline_));
  spline_ = nullptr;
}
LogTable::~LogTable() { release(); }
LogTable::LogTable(LogTable&& o) noexcept
    : x_(std::move(o.x_)), y_(std::move(o.y_)), spline_(std::exchange(o.spline_, nullptr)), clamped_(o.clamped_) {}
LogTable& LogTable::operator=(LogTable&& o) noexcept {
  if (this != &o) {
    release();
    x_ = std::move(o.x_);
    y_ = std::move(o.y_);
    spline_ = std::exchange(o.spline_, nullptr);
    clamped_ = o.clamped_;
  }
  return *this;
}

double LogTable::operator()(double x) const {
  if (!(x >= x_.front())) {  // also catches NaN
    ++clamped_;
    return y_.front();
  }
  if (x > x_.back()) {
    ++clamped_;
    return y_.back();
  }
  // A null accelerator: binary search, thread-safe for a const table.
  return gsl_interp_eval(static_cast<gsl_interp*>(spline_), x_.data(), y_.data(), x, nullptr);
}

}  // namespace vgas::hydro
