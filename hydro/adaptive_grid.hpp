#pragma once
// Solution-adaptive mass grid (Cantera's "regrid" rung): nodes equidistribute the arc length of
// the solution curve (s, z/H, w ln T) plus a uniform floor, so that a floating dense cluster, or the
// nearly empty, tall top above it (little mass, much height), gets the nodes it needs.
#include <vector>

#include "hydro/mass_grid.hpp"

namespace vgas::hydro {

// s, z_scaled = (z - z_b)/H and ln T at the present nodes; returns `cells` cells.
MassGrid adapted_grid(const std::vector<double>& s, const std::vector<double>& z_scaled,
                      const std::vector<double>& log_T, int cells);

// Linear interpolation of node values from one s grid to another.
std::vector<double> interpolate_on(const std::vector<double>& s_from, const std::vector<double>& values,
                                   const std::vector<double>& s_to);

}  // namespace vgas::hydro
