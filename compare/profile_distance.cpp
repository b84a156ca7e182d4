#include "compare/profile_distance.hpp"

#include <gsl/gsl_interp.h>

#include <cmath>
#include <limits>

namespace vgas::compare {
namespace {

// b interpolated at z (NaN outside b's grid or where b has no value).
struct Interpolant {
  std::vector<double> z, v;
  gsl_interp* interp = nullptr;
  gsl_interp_accel* acc = nullptr;
  Interpolant(const std::vector<double>& zs, const std::vector<double>& vs) {
    for (std::size_t i = 0; i < zs.size() && i < vs.size(); ++i)
      if (std::isfinite(vs[i]) && (z.empty() || zs[i] > z.back())) z.push_back(zs[i]), v.push_back(vs[i]);
    if (z.size() >= 2) {
      interp = gsl_interp_alloc(gsl_interp_linear, z.size());
      gsl_interp_init(interp, z.data(), v.data(), z.size());
      acc = gsl_interp_accel_alloc();
    }
  }
  ~Interpolant() {
    if (interp) gsl_interp_free(interp);
    if (acc) gsl_interp_accel_free(acc);
  }
  double at(double x) const {
    if (!interp || x < z.front() || x > z.back()) return std::numeric_limits<double>::quiet_NaN();
    return gsl_interp_eval(interp, z.data(), v.data(), x, acc);
  }
};

}  // namespace

double profile_distance(const std::vector<double>& z_a, const std::vector<double>& a, const std::vector<double>& z_b,
                        const std::vector<double>& b) {
  const Interpolant ib(z_b, b);
  double diff = 0, na = 0, nb = 0;
  int used = 0;
  for (std::size_t i = 0; i < z_a.size() && i < a.size(); ++i) {
    const double bi = ib.at(z_a[i]);
    if (!std::isfinite(a[i]) || !std::isfinite(bi)) continue;
    diff += (a[i] - bi) * (a[i] - bi);
    na += a[i] * a[i];
    nb += bi * bi;
    ++used;
  }
  if (used == 0) return std::numeric_limits<double>::quiet_NaN();
  const double scale = 0.5 * (std::sqrt(na) + std::sqrt(nb));
  return scale > 0 ? std::sqrt(diff) / scale : 0.0;
}

}  // namespace vgas::compare
