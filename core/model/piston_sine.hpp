#pragma once
// A sine piston, z_p = (A/2) sin(2 pi f t) (docs/physics.md §1), for comparing with other codes.
#include <cmath>
#include <limits>
#include <numbers>

namespace vgas {

// z_p = (A/2) sin(2 pi f t); max|v_p| = pi A f.
struct SinePiston {
  static constexpr const char* key = "sine";
  // Phase convention: phase 0 = piston lowest, at t = 3 tau / 4 for z_p = (A/2) sin(2 pi f t).
  static constexpr double lowest_phase = 0.75;

  double stroke = 0.025;
  double frequency = 30.0;

  double period() const { return 1.0 / frequency; }
  double omega() const { return 2.0 * std::numbers::pi * frequency; }
  double max_speed() const { return std::numbers::pi * stroke * frequency; }
  double max_acceleration() const { return 0.5 * stroke * omega() * omega(); }
  double position(double t) const { return 0.5 * stroke * std::sin(omega() * t); }
  double velocity(double t) const { return 0.5 * stroke * omega() * std::cos(omega() * t); }
  double acceleration(double t) const { return -0.5 * stroke * omega() * omega() * std::sin(omega() * t); }
  // The acceleration is smooth: no switch ever.
  double next_switch(double /*t*/) const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace vgas
