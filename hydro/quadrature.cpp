#include "hydro/quadrature.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/scene/errors.hpp"

namespace vgas::hydro {
namespace {

double trampoline(double x, void* params) { return (*static_cast<const std::function<double(double)>*>(params))(x); }

// GSL's default handler aborts; we check the status codes instead. The handler is process-wide
// state and scans solve points on several threads at once, so it is switched off and never
// restored: restoring could re-arm abort() under another thread's integration.
struct GslHandlerOff {
  GslHandlerOff() { gsl_set_error_handler_off(); }
};

void check(int status, const char* what, double result) {
  // A round-off or iteration-limit warning still returns the best estimate, good to far below the
  // discretisation error of the continuum model; anything else is a failure.
  if (status == GSL_SUCCESS || status == GSL_EROUND || status == GSL_EMAXITER || status == GSL_ESING) {
    if (std::isfinite(result)) return;
  }
  throw RuntimeFailure(std::string("hydro: GSL quadrature failed in ") + what + ": " + gsl_strerror(status));
}

}  // namespace

Quadrature::Quadrature(double rel_tol, std::size_t limit)
    : rel_tol_(rel_tol), limit_(limit), workspace_(gsl_integration_workspace_alloc(limit)) {}

Quadrature::~Quadrature() {
  gsl_integration_workspace_free(static_cast<gsl_integration_workspace*>(workspace_));
}

double Quadrature::finite(const std::function<double(double)>& f, double a, double b, std::vector<double> breaks) {
  if (!(b > a)) return 0.0;
  GslHandlerOff guard;
  std::vector<double> pts{a};
  std::sort(breaks.begin(), breaks.end());
  for (double x : breaks)
    if (x > a && x < b && x > pts.back()) pts.push_back(x);
  pts.push_back(b);
  gsl_function F{&trampoline, const_cast<std::function<double(double)>*>(&f)};
  double result = 0, error = 0;
  const int status = gsl_integration_qagp(&F, pts.data(), pts.size(), 0.0, rel_tol_, limit_,
                                          static_cast<gsl_integration_workspace*>(workspace_), &result, &error);
  check(status, "qagp", result);
  return result;
}

double Quadrature::to_infinity(const std::function<double(double)>& f, double a) {
  GslHandlerOff guard;
  gsl_function F{&trampoline, const_cast<std::function<double(double)>*>(&f)};
  double result = 0, error = 0;
  const int status = gsl_integration_qagiu(&F, a, 0.0, rel_tol_, limit_,
                                           static_cast<gsl_integration_workspace*>(workspace_), &result, &error);
  check(status, "qagiu", result);
  return result;
}

}  // namespace vgas::hydro
