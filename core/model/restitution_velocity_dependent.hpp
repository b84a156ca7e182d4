#pragma once
// The law of the paper, McNamara & Falcon Eq. (1) (docs/physics.md §2): viscoelastic below v0, plastic
// above, continuous at v0 (its one kink). Its Maxwellian averages have no closed form: hydro
// integrates them (split at v0) and keeps the viscoelastic limit below as a check.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/model/restitution_law.hpp"

namespace vgas {

struct VelocityDependentRestitution {
  static constexpr const char* key = "velocity-dependent";
  static constexpr auto parameters() {
    using P = LawParameter<VelocityDependentRestitution>;
    return std::array{P{"r0", &VelocityDependentRestitution::r0, 0.95, {0, 1, true, false, "0 < r0 <= 1"}},
                      P{"v0", &VelocityDependentRestitution::v0, 0.3, {0, 1e6, true, false, "v0 > 0 (m/s)"}}};
  }

  double r0 = 0.95;
  double v0 = 0.3;  // m/s

  double operator()(double v) const {
    if (v <= v0) return 1.0 - (1.0 - r0) * std::pow(v / v0, 0.2);
    return r0 * std::pow(v / v0, -0.25);
  }
  std::vector<double> kinks() const { return {v0}; }
  std::string describe() const { return fmt::format("r(v), r0 = {:g}, v0 = {:g} m/s", r0, v0); }

  // The viscoelastic limit of eps (s << v0), docs/physics.md §4: 1 - r^2 ~ 2 (1 - r0)(v/v0)^(1/5) and
  // (1/2) int x^{3.2} e^{-x^2/2} dx * 2 = 2^{1.1} Gamma(2.1) = 2.2432.
  double viscoelastic_inelasticity(double s) const {
    return std::pow(2.0, 1.1) * std::tgamma(2.1) * (1.0 - r0) * std::pow(s / v0, 0.2);
  }
};

}  // namespace vgas
