#pragma once
// Local Knudsen number (docs/physics.md §4): Kn = l / min(T/|T'|, n/|n'|, T/(m g)), l = 1/(sqrt(8) n d chi).
// Hydrodynamics is not valid where Kn > 0.1; the solver reports where that happens.
#include <string>
#include <vector>

#include "hydro/constitutive.hpp"

namespace vgas::hydro {

inline constexpr double knudsen_validity_limit = 0.1;

std::vector<double> local_knudsen(const GranularGas& gas, const std::vector<double>& z, const std::vector<double>& n,
                                  const std::vector<double>& T, double g);
// "Kn <= 0.1 everywhere" or the z ranges (m) where Kn > 0.1, with the maximum.
std::string knudsen_validity(const std::vector<double>& z, const std::vector<double>& Kn);

}  // namespace vgas::hydro
