#pragma once
// A smooth function of the temperature tabulated in ln T (docs/physics.md §4: "tabulate in ln T for
// speed"): cubic spline through values computed once by quadrature. Queries outside the table are
// clamped to its ends and counted, so a wild Newton iterate cannot produce NaN.
#include <cstddef>
#include <functional>
#include <vector>

namespace vgas::hydro {

class LogTable {
 public:
  LogTable() = default;
  // Tabulates f(x) at x = ln(T/T_unit) on [x_lo, x_hi] with `per_unit` nodes per unit of x.
  LogTable(const std::function<double(double)>& f, double x_lo, double x_hi, double nodes_per_unit);
  ~LogTable();
  LogTable(LogTable&&) noexcept;
  LogTable& operator=(LogTable&&) noexcept;
  LogTable(const LogTable&) = delete;
  LogTable& operator=(const LogTable&) = delete;

  double operator()(double x) const;
  double lo() const { return x_.empty() ? 0 : x_.front(); }
  double hi() const { return x_.empty() ? 0 : x_.back(); }
  std::size_t size() const { return x_.size(); }
  std::size_t clamped() const { return clamped_; }

 private:
  void release();
  std::vector<double> x_, y_;
  void* spline_ = nullptr;  // gsl_interp* (cubic spline)
  mutable std::size_t clamped_ = 0;
};

}  // namespace vgas::hydro
