#include "hydro/mass_grid.hpp"

#include <cmath>

namespace vgas::hydro {

MassGrid MassGrid::graded(int cells, double grading) {
  MassGrid g;
  g.s.resize(cells + 1);
  // ds/du ~ sech^2(beta (u - 1/2)): centre-to-end cell ratio cosh^2(beta/2) = grading.
  const double beta = grading > 1.0 ? 2.0 * std::acosh(std::sqrt(grading)) : 0.0;
  for (int i = 0; i <= cells; ++i) {
    const double u = double(i) / cells;
    g.s[i] = beta > 0 ? 0.5 + std::tanh(beta * (u - 0.5)) / (2.0 * std::tanh(0.5 * beta)) : u;
  }
  g.s.front() = 0.0;
  g.s.back() = 1.0;
  return g;
}

}  // namespace vgas::hydro
