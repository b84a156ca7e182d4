#pragma once
// Small kinetic-theory pieces shared by the levels (docs/physics.md §4), written once: the pair
// correlation chi at contact, its cap for estimated densities, the Enskog equation of state and
// the mean free path. Levels call these; none re-derives them.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace vgas {

inline constexpr double freezing_fraction = 0.69;       // nu_f
inline constexpr double random_close_packing = 0.82;    // nu_c

// Henderson's chi for disks, (1 - 7 nu / 16) / (1 - nu)^2, valid below freezing.
inline double henderson_chi(double nu) { return (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu)); }
// d(henderson_chi)/d(nu), for Newton solves of the equation of state.
inline double henderson_chi_slope(double nu) {
  const double om = 1.0 - nu;
  return (-7.0 / 16.0 * om + 2.0 * (1.0 - 7.0 * nu / 16.0)) / (om * om * om);
}
// Above nu_f chi = C / (nu_c - nu), continuous at nu_f and divergent at nu_c [choice].
inline double dense_chi_coefficient() {
  return henderson_chi(freezing_fraction) * (random_close_packing - freezing_fraction);
}

// Henderson's chi for disks, continued above nu_f by a form that diverges at nu_c [choice].
inline double pair_correlation(double nu) {
  if (nu < freezing_fraction) return henderson_chi(nu);
  return dense_chi_coefficient() / (random_close_packing - nu);
}

// Where nu is estimated from counts (DSMC cells, histogram bins: point disks have no hard core, so a
// count can exceed close packing), chi is evaluated at most at this area fraction, just below nu_c
// where chi diverges [choice, docs/dsmc.md].
inline constexpr double chi_area_fraction_cap = 0.81;
inline double capped_pair_correlation(double nu) { return pair_correlation(std::min(nu, chi_area_fraction_cap)); }

inline double area_fraction_of(double number_density, double diameter) {
  return std::numbers::pi * number_density * diameter * diameter / 4.0;
}

// The Enskog equation of state for disks, p = n T Z with Z = 1 + (1 + e) nu chi(nu) (docs/physics.md §4).
// `pressure_factor` is 1 + e: 2 for elastic disks; the continuum level passes an effective 1 + e(T).
inline double enskog_compressibility(double nu, double pressure_factor) {
  return 1.0 + pressure_factor * nu * pair_correlation(nu);
}
inline double enskog_pressure(double n, double T, double nu, double pressure_factor) {
  return n * T * enskog_compressibility(nu, pressure_factor);
}

// The Enskog mean free path of disks, 1 / (sqrt(8) n d chi) (docs/physics.md §4).
inline double enskog_mean_free_path(double n, double diameter, double chi) {
  return 1.0 / (std::sqrt(8.0) * n * diameter * chi);
}

}  // namespace vgas
