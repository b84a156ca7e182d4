#include "hydro/knudsen.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace vgas::hydro {

std::vector<double> local_knudsen(const GranularGas& gas, const std::vector<double>& z, const std::vector<double>& n,
                                  const std::vector<double>& T, double g) {
  const std::size_t K = z.size();
  std::vector<double> Kn(K, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < K; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < K ? i + 1 : K - 1;
    const double dz = z[b] - z[a];
    double length = inf;
    if (dz > 0) {
      const double dT = std::abs(T[b] - T[a]) / dz, dn = std::abs(n[b] - n[a]) / dz;
      if (dT > 0) length = std::min(length, T[i] / dT);
      if (dn > 0) length = std::min(length, n[i] / dn);
    }
    if (g > 0) length = std::min(length, T[i] / (gas.mass() * g));
    Kn[i] = std::isfinite(length) ? gas.mean_free_path(n[i]) / length : 0.0;
  }
  return Kn;
}

std::string knudsen_validity(const std::vector<double>& z, const std::vector<double>& Kn) {
  std::string ranges;
  double worst = 0;
  for (std::size_t i = 0; i < Kn.size();) {
    worst = std::max(worst, Kn[i]);
    if (Kn[i] <= knudsen_validity_limit) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < Kn.size() && Kn[j + 1] > knudsen_validity_limit) worst = std::max(worst, Kn[++j]);
    ranges += fmt::format("{}[{:.4g}, {:.4g}]", ranges.empty() ? "" : ", ", z[i], z[j]);
    i = j + 1;
  }
  if (ranges.empty()) return fmt::format("Kn <= {} everywhere (max {:.3g}): hydrodynamics applies", knudsen_validity_limit, worst);
  return fmt::format("Kn > {} for z in {} m (max {:.3g}): hydrodynamics is not valid there", knudsen_validity_limit,
                     ranges, worst);
}

}  // namespace vgas::hydro
