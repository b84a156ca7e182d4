#include "hydro/adaptive_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vgas::hydro {

MassGrid adapted_grid(const std::vector<double>& s, const std::vector<double>& z, const std::vector<double>& log_T,
                      int cells) {
  const std::size_t n = s.size();
  // Arc length per cell; ln T weighted so that a factor e in T counts like a tenth of the box.
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double ds = s[i] - s[i - 1], dz = z[i] - z[i - 1], dl = 0.1 * (log_T[i] - log_T[i - 1]);
    arc[i] = std::sqrt(ds * ds + dz * dz + dl * dl);
  }
  double total = 0;
  for (double a : arc) total += a;
  // Uniform floor: at least a third of the nodes spread evenly in mass.
  const double floor = 0.5 * total;
  std::vector<double> W(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) W[i] = W[i - 1] + arc[i] + floor * (s[i] - s[i - 1]);
  MassGrid g;
  g.s.resize(cells + 1);
  for (int k = 0; k <= cells; ++k) {
    const double target = W.back() * double(k) / cells;
    const std::size_t j = std::clamp<std::size_t>(std::lower_bound(W.begin(), W.end(), target) - W.begin(), 1, n - 1);
    const double w = (target - W[j - 1]) / (W[j] - W[j - 1]);
    g.s[k] = s[j - 1] + std::clamp(w, 0.0, 1.0) * (s[j] - s[j - 1]);
  }
  g.s.front() = 0.0;
  g.s.back() = 1.0;
  return g;
}

std::vector<double> interpolate_on(const std::vector<double>& s_from, const std::vector<double>& values,
                                   const std::vector<double>& s_to) {
  std::vector<double> out(s_to.size());
  for (std::size_t i = 0; i < s_to.size(); ++i) {
    const std::size_t j = std::clamp<std::size_t>(std::lower_bound(s_from.begin(), s_from.end(), s_to[i]) - s_from.begin(),
                                                  1, s_from.size() - 1);
    const double w = std::clamp((s_to[i] - s_from[j - 1]) / (s_from[j] - s_from[j - 1]), 0.0, 1.0);
    out[i] = values[j - 1] + w * (values[j] - values[j - 1]);
  }
  return out;
}

}  // namespace vgas::hydro
