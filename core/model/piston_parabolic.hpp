#pragma once
// The paper's piston (docs/physics.md §1): two parabolas joined, so the velocity is a triangle wave and
// the acceleration is piecewise constant; its switches are what make the particle engine exact.
#include <cmath>

namespace vgas {

// Two parabolas joined: the piston velocity is a triangle wave, |a_p| = 16 A f^2, max|v_p| = 4 A f.
struct ParabolicPiston {
  static constexpr const char* key = "parabolic";
  // Phase convention (docs/physics.md §1): phase 0 = piston lowest, here at t = 0 (mod the period).
  static constexpr double lowest_phase = 0.0;

  double stroke = 0.025;    // A, peak to peak (m)
  double frequency = 30.0;  // f (Hz)

  double period() const { return 1.0 / frequency; }
  double t0() const { return 0.25 / frequency; }
  double max_speed() const { return 4.0 * stroke * frequency; }
  double max_acceleration() const { return 16.0 * stroke * frequency * frequency; }

  // Phase time in [-t0, 3 t0). The remainder of t + t0 by the period, computed as x - k tau with one
  // fused multiply-add: the remainder is representable, so this is exact (bit for bit what fmod
  // gives for x >= 0) at a tenth of fmod's cost; the corrections catch a rounded quotient.
  double reduced(double t) const {
    const double tau = period(), s = t0();
    const double x = t + s;
    double u = std::fma(-std::floor(x / tau), tau, x);
    if (u < 0) u += tau;
    else if (u >= tau) u -= tau;
    return u - s;
  }
  double position(double t) const {
    const double u = reduced(t), s = t0();
    if (u <= s) return 0.5 * stroke * (u * u / (s * s) - 1.0);
    const double w = u - 2.0 * s;
    return 0.5 * stroke * (1.0 - w * w / (s * s));
  }
  double velocity(double t) const {
    const double u = reduced(t), s = t0();
    if (u <= s) return stroke * u / (s * s);
    return -stroke * (u - 2.0 * s) / (s * s);
  }
  double acceleration(double t) const {
    const double u = reduced(t), s = t0();
    return (u < s ? 1.0 : -1.0) * stroke / (s * s);
  }
  // The first time strictly after t at which the acceleration changes sign (u = t0 or u = 3t0).
  // Switches sit at odd multiples of t0; an integer index keeps this strictly after t even when t is
  // itself a (rounded) switch time, where the fmod in reduced() can land on either side.
  double next_switch(double t) const {
    const double s = t0();
    double k = std::floor((t + s) / (2.0 * s));  // segment [(2k-1) t0, (2k+1) t0] holds t
    while ((2.0 * k + 1.0) * s <= t) k += 1.0;
    while ((2.0 * k - 1.0) * s > t) k -= 1.0;
    return (2.0 * k + 1.0) * s;
  }
};

}  // namespace vgas
