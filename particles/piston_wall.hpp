#pragma once
// The piston as the particle engine sees it (docs/physics.md §1-2): where and how fast it moves, when a
// disk in free flight meets it, what a contact does to the disk, and what the cycle's totals record.
// Held by value in the engine and called through its type: no virtual call in the hot loop.
#include <algorithm>
#include <limits>

#include "core/collision_maps.hpp"
#include "core/cycle_ledger.hpp"
#include "core/flight.hpp"
#include "core/piston.hpp"
#include "core/scene.hpp"
#include "particles/event_counters.hpp"
#include "particles/initial_state.hpp"

namespace vgas::particles {

struct PistonWall {
  PistonMotion motion;
  bool moves;           // stroke > 0
  double floor_speed;   // smallest rebound speed off the piston (m/s)
  double max_speed;     // V, the largest piston speed
  double half_stroke;   // A/2, the piston's highest surface

  static PistonWall for_scene(const Scene& scene) {
    const bool moves = scene.piston.stroke > 0;
    // The floor: 1e-4 of the velocity scale of the run (V, or the initial speed for a piston at rest).
    return {scene.piston_motion(), moves, 1e-4 * (moves ? scene.piston_speed() : initial_speed(scene)),
            scene.piston_speed(), 0.5 * scene.piston.stroke};
  }

  static constexpr double normal = +1.0;  // the wall's normal, into the gas
  double position(double t) const { return piston_position(motion, t); }
  double velocity(double t) const { return piston_velocity(motion, t); }

  // The contact of a disk in flight f (its state at f's start, `now`) before horizon, or infinity.
  // Only if the piston can come up to the disk first: it rises at most V (horizon - now) and never
  // above A/2; z_low is the disk's lowest centre over the window (at one of its ends).
  // Out of line, as the compiler had kept it: inlined into the engine's prediction it pushed the
  // piston's position (a visit over the waveforms) out of line instead (+0.2% instructions).
  [[gnu::noinline]] double predict(const ::vgas::Flight& f, double z_low, double now, double horizon, double radius,
                                   double tolerance) const {
    const double high = std::min(half_stroke, position(now) + max_speed * (horizon - now));
    if (!(z_low - radius <= high + tolerance)) return std::numeric_limits<double>::infinity();
    return next_piston_contact(f, radius, motion, horizon);
  }

  // Speed of approach of a disk with vertical velocity vz to the wall moving at u.
  double impact_speed(double vz, double u) const { return std::max(-(vz - u), 0.0); }
  // Moving away from the piston (round-off): the contact is stale.
  bool receding(double vz, double u) const { return vz - u > floor_speed; }
  // How far the disk's centre at z is inside the wall at t (> 0: overlap).
  double overlap(double z, double t, double radius) const { return position(t) + radius - z; }

  // The contact's map. A disk carried by the accelerating piston meets it at ever smaller relative
  // speeds (a Zeno cascade ending at relative rest, where no free flight can leave it). The rebound
  // speed is therefore never below floor_speed [choice, docs/particles.md]: the disk rides the
  // piston on bounces of that size and leaves it when the piston decelerates.
  template <bool Rough>
  void collide(Motion& m, double u, double r, double impact, const RoughParams& rough, bool dissipative,
               EventCounters& counts) const {
    if (r * impact < floor_speed) {
      ++counts.floor_activations;
      m.vz = u + floor_speed;  // normal rebound at the floor speed; no tangential impulse
    } else {
      collide_wall<Rough>(m, normal, u, r, rough, dissipative);
    }
  }

  void count(EventCounters& counts) const { ++counts.piston; }
  // The disk's impulse (its momentum change, N s) and energy gain (J) at a contact with the wall at u.
  void record(CycleTotals& c, double impulse, double gain, double u) const {
    c.piston_impulse += impulse;
    c.piston_work += impulse * u;  // the wall's force times its velocity
    c.loss_piston += impulse * u - gain;
  }
};

}  // namespace vgas::particles
