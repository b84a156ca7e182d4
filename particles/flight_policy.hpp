#pragma once
// How a disk moves between events (docs/physics.md §1): a straight line, or an exact parabola under
// gravity. The engine is instantiated once per policy, so a scene without [gravity] never
// evaluates a gravity term (docs/architecture.md, "Scenes: simulate only what is asked for").
//
// Relative motion of two disks is a straight line in both cases (the same g acts on both), so
// pair contacts never depend on the policy; only heights, vertical speeds and row crossings do.
#include <algorithm>
#include <cmath>

#include "core/model/flight.hpp"

namespace vgas::particles {

struct StraightFlight {
  static constexpr bool has_gravity = false;
  double g = 0.0;  // unused; kept so that both policies construct the same way
  double height(double z, double vz, double tau) const { return z + vz * tau; }
  double vertical_speed(double vz, double /*tau*/) const { return vz; }
  // Time from now until the height z (moving at vz) leaves the row [lo, hi] (an infinite edge is
  // never crossed), with direction +1 up, -1 down; +inf and 0 if never.
  [[gnu::always_inline]] double row_exit(double z, double vz, double lo, double hi, int& direction) const {
    if (vz > 0 && std::isfinite(hi)) return direction = +1, std::max((hi - z) / vz, 0.0);
    if (vz < 0 && std::isfinite(lo)) return direction = -1, std::max((lo - z) / vz, 0.0);
    direction = 0;
    return no_contact;
  }
};

struct GravityFlight {
  static constexpr bool has_gravity = true;
  double g = 9.8;
  double half_g = 0.5 * g;  // exact (a power of two), so heights are bit for bit those of 0.5 * g
  double height(double z, double vz, double tau) const { return z + vz * tau - half_g * tau * tau; }
  double vertical_speed(double vz, double tau) const { return vz - g * tau; }
  // As StraightFlight::row_exit on the parabola z + vz tau - g tau^2 / 2: up through hi if the apex
  // gets there, else down through lo. Roots in the cancellation-free forms; a disk on an edge it has
  // just crossed is handled by the signs, so there is no zero-time loop.
  [[gnu::always_inline]] double row_exit(double z, double vz, double lo, double hi, int& direction) const {
    const double rise = hi - z;  // +inf in the top row
    const double disc_up = vz * vz - 2.0 * g * rise;
    if (vz > 0 && std::isfinite(hi) && disc_up >= 0)
      return direction = +1, std::max(rise, 0.0) * 2.0 / (vz + std::sqrt(disc_up));
    if (std::isfinite(lo)) {
      const double disc_down = vz * vz + 2.0 * g * (z - lo);
      return direction = -1, (vz + std::sqrt(std::max(disc_down, 0.0))) / g;
    }
    direction = 0;
    return no_contact;
  }
};

}  // namespace vgas::particles
