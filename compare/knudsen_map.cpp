#include "compare/knudsen_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/kinetic.hpp"

namespace vgas::compare {

std::vector<double> knudsen_profile(const ProfileSet& p, const Scene& scene) {
  const std::size_t m = p.z.size();
  std::vector<double> kn(m, std::numeric_limits<double>::quiet_NaN());
  auto fn = p.field.find("n"), fT = p.field.find("T");
  if (fn == p.field.end() || fT == p.field.end() || m < 3) return kn;
  const auto& n = fn->second;
  const auto& T = fT->second;
  const double d = scene.grains.diameter, g = scene.gravity_g(), mass = scene.grains.mass;
  for (std::size_t i = 0; i < m; ++i) {
    if (!(n[i] > 0) || !(T[i] > 0)) continue;
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == m ? m - 1 : i + 1;
    const double dz = p.z[b] - p.z[a];
    const double dn = (n[b] - n[a]) / dz, dT = (T[b] - T[a]) / dz;
    double scale = std::numeric_limits<double>::infinity();
    if (std::isfinite(dT) && dT != 0) scale = std::min(scale, T[i] / std::abs(dT));
    if (std::isfinite(dn) && dn != 0) scale = std::min(scale, n[i] / std::abs(dn));
    if (g > 0) scale = std::min(scale, T[i] / (mass * g));
    // A measured profile's density can pass close packing: chi at core's cap, as DSMC's cells.
    const double mfp = enskog_mean_free_path(n[i], d, capped_pair_correlation(area_fraction_of(n[i], d)));
    kn[i] = mfp / scale;
  }
  return kn;
}

}  // namespace vgas::compare
