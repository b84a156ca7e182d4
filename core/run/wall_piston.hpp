#pragma once
// The piston as a wall of the counting levels (particles, dsmc; docs/physics.md §1-3): where it is and
// how fast it moves, when a disk in free flight meets it (core/model/flight.hpp) and what the cycle's
// totals record of a contact (core/run/cycle_ledger.hpp); its map is every wall's (core/run/walls.hpp).
// The concept every wall of core/run/walls.hpp follows is described there. Held by value and called
// through its type: no virtual call in a hot loop.
#include <algorithm>

#include "core/model/flight.hpp"
#include "core/model/piston.hpp"
#include "core/model/wall_band.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/scene/scene.hpp"

namespace vgas::walls {

struct Piston {
  PistonMotion motion;
  bool moves;          // stroke > 0
  double max_speed;    // V, the largest piston speed
  double half_stroke;  // A/2, the piston's highest surface

  static Piston for_scene(const Scene& scene) {
    return {scene.piston_motion(), scene.piston.stroke > 0, scene.piston_speed(), 0.5 * scene.piston.stroke};
  }

  static constexpr double normal = +1.0;  // the wall's normal, into the gas
  static constexpr bool is_lid = false;
  double position(double t) const { return piston_position(motion, t); }
  double velocity(double t) const { return piston_velocity(motion, t); }

  // ---- where a centre can be ----
  // The height of a touching disk's centre at t, and the heights a centre may take then.
  double touching_centre(double t, double radius) const { return position(t) + radius; }
  Band centre_band(double t, double radius) const { return {touching_centre(t, radius), Band{}.hi}; }
  // Heights from which a centre cannot reach the piston during [t, t + dt], `margin` kept: the
  // highest surface of the step is above the chord by at most a_max dt^2 / 8.
  Band free_band(double t, double dt, double radius, double margin) const {
    const double high = std::max(position(t), position(t + dt)) +
                        (moves ? 0.125 * piston_max_acceleration(motion) * dt * dt : 0.0);
    return {high + radius + margin, Band{}.hi};
  }
  // How far the centre at z is inside the wall at t (> 0: overlap).
  double overlap(double z, double t, double radius) const { return position(t) + radius - z; }

  // ---- prediction ----
  // Whether the piston can come up to a disk whose lowest centre over [now, horizon] is z_low: it
  // rises at most V (horizon - now) and never above A/2.
  bool may_reach(double z_low, double now, double horizon, double radius, double tolerance) const {
    const double high = std::min(half_stroke, position(now) + max_speed * (horizon - now));
    return z_low - radius <= high + tolerance;
  }
  // The first contact of a disk in flight f in [f.t, t_max], or no_contact.
  double contact(const Flight& f, double radius, double t_max) const {
    return next_piston_contact(f, radius, motion, t_max);
  }

  // ---- the contact's record ----
  // A contact: the disk's impulse (its momentum change, N s) and energy gain (J), the wall at u.
  void record(CycleTotals& c, double impulse, double gain, double u) const {
    c.piston_impulse += impulse;
    c.piston_work += impulse * u;  // the wall's force times its velocity
    c.loss_piston += impulse * u - gain;
  }
  // A disk riding the wall (a Zeno cascade ended, dsmc/wall_streaming.cpp): the wall's impulse and
  // work over the ride, `u` its mean velocity then. Not a contact of its own.
  void record_ride(CycleTotals& c, double impulse, double gain, double u) const { record(c, impulse, gain, u); }
};

}  // namespace vgas::walls
