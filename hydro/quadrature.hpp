#pragma once
// Adaptive GSL quadrature behind one throwing helper (docs/architecture.md, "Examples to learn from": the "SUNDIALS examples" habit applied
// to GSL): the r(v) averages and wall fluxes of docs/physics.md §4 are all one-dimensional integrals of
// smooth pieces, split by the caller at the kinks (v0, the piston speed V).
#include <functional>
#include <vector>

namespace vgas::hydro {

class Quadrature {
 public:
  explicit Quadrature(double rel_tol = 1e-10, std::size_t limit = 200);
  ~Quadrature();
  Quadrature(const Quadrature&) = delete;
  Quadrature& operator=(const Quadrature&) = delete;

  // Integral of f over [a, b] (finite), split at the given interior points (those outside (a, b) are
  // ignored). Throws RuntimeFailure when GSL reports an error it cannot recover from.
  double finite(const std::function<double(double)>& f, double a, double b, std::vector<double> breaks = {});
  // Integral of f over [a, +inf).
  double to_infinity(const std::function<double(double)>& f, double a);

 private:
  double rel_tol_;
  std::size_t limit_;
  void* workspace_;  // gsl_integration_workspace*
};

}  // namespace vgas::hydro
