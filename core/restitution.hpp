#pragma once
// Normal restitution laws (PHYSICS.md §2). Small value types so that the engines can be
// instantiated once per law (a constant law never evaluates a power).
#include <cmath>
#include <variant>

namespace vgas {

struct ConstantRestitution {
  double r = 0.95;
  double operator()(double /*impact_speed*/) const { return r; }
};

// McNamara & Falcon Eq. (1): viscoelastic below v0, plastic above; continuous at v0.
struct VelocityDependentRestitution {
  double r0 = 0.95;
  double v0 = 0.3;  // m/s
  double operator()(double v) const {
    if (v <= v0) return 1.0 - (1.0 - r0) * std::pow(v / v0, 0.2);
    return r0 * std::pow(v / v0, -0.25);
  }
};

using RestitutionLaw = std::variant<ConstantRestitution, VelocityDependentRestitution>;

inline double restitution(const RestitutionLaw& law, double impact_speed) {
  return std::visit([impact_speed](const auto& l) { return l(impact_speed); }, law);
}
inline bool is_constant(const RestitutionLaw& law) {
  return std::holds_alternative<ConstantRestitution>(law);
}

}  // namespace vgas
