#pragma once
// Small kinetic-theory pieces shared by the levels (PHYSICS.md §4).
#include <numbers>

namespace vgas {

inline constexpr double freezing_fraction = 0.69;       // nu_f
inline constexpr double random_close_packing = 0.82;    // nu_c

// Henderson's chi for disks, continued above nu_f by a form that diverges at nu_c [choice].
inline double pair_correlation(double nu) {
  auto henderson = [](double x) { return (1.0 - 7.0 * x / 16.0) / ((1.0 - x) * (1.0 - x)); };
  if (nu < freezing_fraction) return henderson(nu);
  return henderson(freezing_fraction) * (random_close_packing - freezing_fraction) / (random_close_packing - nu);
}

inline double area_fraction_of(double number_density, double diameter) {
  return std::numbers::pi * number_density * diameter * diameter / 4.0;
}

}  // namespace vgas
