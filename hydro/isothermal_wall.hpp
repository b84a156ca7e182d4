#pragma once
// A thermal wall at temperature T_w (used by tests: the Enskog barometric profile of an elastic gas).
#include <cmath>
#include <numbers>
#include <optional>

#include "hydro/boundary.hpp"

namespace vgas::hydro {

struct IsothermalWall {
  double temperature;

  // It owns the edge's energy row (T = T_w), so it adds no boundary term of its own, and the heat
  // it exchanges is the face flux that closes the edge cell's balance, not a work or a loss.
  double power_into_gas(double, double) const { return 0.0; }
  WallPower power_split(double, double) const { return {}; }
  std::optional<double> fixed_temperature() const { return temperature; }
  // Gas reflected specularly at T: the elastic Delta I = 2 m sigma sqrt(pi/2).
  double mean_impulse(double T, double m) const { return 2.0 * std::sqrt(m * T) * std::sqrt(std::numbers::pi / 2.0); }
};

}  // namespace vgas::hydro
