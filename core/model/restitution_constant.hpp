#pragma once
// Constant normal restitution r (docs/physics.md §2): the classical inelastic hard disk. Its Maxwellian
// averages are exact (eps = 1 - r^2, 1 + e_p = 1 + r), so no level tabulates anything for it.
#include <array>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/model/restitution_law.hpp"

namespace vgas {

struct ConstantRestitution {
  static constexpr const char* key = "constant";
  static constexpr bool constant = true;
  static constexpr auto parameters() {
    return std::array{LawParameter<ConstantRestitution>{"r", &ConstantRestitution::r, 0.95, {0, 1, true, false, "0 < r <= 1"}}};
  }

  double r = 0.95;

  double operator()(double /*impact_speed*/) const { return r; }
  std::vector<double> kinks() const { return {}; }
  double rayleigh_inelasticity(double /*speed*/) const { return 1.0 - r * r; }
  double rayleigh_pressure_factor(double /*speed*/) const { return 1.0 + r; }
  std::string describe() const { return fmt::format("constant r = {:g}", r); }
};

}  // namespace vgas
