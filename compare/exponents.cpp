#include "compare/exponents.hpp"

#include <algorithm>
#include <tuple>

namespace vgas::compare {

std::vector<ExponentFit> fit_exponents(const std::vector<Result>& results, double threshold) {
  std::map<std::pair<std::string, double>, std::vector<const Result*>> groups;
  for (const Result& r : results)
    if (r.complete) groups[{r.level, r.scene.grains.layers}].push_back(&r);
  std::vector<ExponentFit> fits;
  for (auto& [key, points] : groups) {
    std::sort(points.begin(), points.end(),
              [](const Result* a, const Result* b) { return a->scene.piston_speed() < b->scene.piston_speed(); });
    for (const std::string& name : exponent_observables()) {
      std::vector<double> v, x;
      for (const Result* r : points) {
        const Estimate e = r->get(name);
        if (e.known() && e.value > 0) v.push_back(r->scene.piston_speed()), x.push_back(e.value);
      }
      if (v.size() < 3) continue;
      fits.push_back(ExponentFit{key.first, key.second, name, fit_power_law(v, x, threshold)});
    }
  }
  return fits;
}

}  // namespace vgas::compare
