#pragma once
// The piston as the particle engine drives it: core's wall (core/run/wall_piston.hpp: waveform, contact
// prediction through core's flight, the collision map, the cycle ledger's record, the closure hook)
// with the engine's own contact policy on top of the default one (particles/engine_wall.hpp): the
// rows that predict it, the prediction's reach filter and window, the stale-contact test and the
// rebound-speed floor.
#include <algorithm>
#include <limits>

#include "core/model/collision_maps.hpp"
#include "core/model/flight.hpp"
#include "core/run/wall_piston.hpp"
#include "core/run/walls.hpp"
#include "core/scene/scene.hpp"
#include "particles/engine_wall.hpp"
#include "particles/event_counters.hpp"
#include "particles/initial_state.hpp"

namespace vgas::particles {

struct PistonWall : EngineWall<walls::Piston> {
  double floor_speed;  // smallest rebound speed off the piston (m/s)

  static PistonWall for_scene(const Scene& scene) {
    const walls::Piston core = walls::Piston::for_scene(scene);
    // The floor: 1e-4 of the velocity scale of the run (V, or the initial speed for a piston at rest).
    return {{core}, 1e-4 * (core.moves ? scene.piston_speed() : initial_speed(scene))};
  }

  // Only disks in the rows it can reach predict it, up to their next crossing (which bounds the
  // search over its constant-acceleration segments); a disk that stays in such a row is re-examined
  // every period (Engine::predict_crossing).
  static constexpr WallReach reach = WallReach::piston_rows;
  static constexpr bool bounded = true;
  template <class L>
  [[gnu::always_inline]] double predict(const WallWindow<L>& w) const {
    return predict(w.flight(), w.lowest(), w.now, w.horizon, w.radius, w.tolerance);
  }
  // The contact of a disk in flight f (its state at f's start, `now`) before horizon, or infinity.
  // Only if the piston can come up to the disk first; z_low is the disk's lowest centre over the
  // window (at one of its ends).
  // Out of line, as the compiler had kept it: inlined into the engine's prediction it pushed the
  // piston's position (a visit over the waveforms) out of line instead (+0.2% instructions).
  [[gnu::noinline]] double predict(const ::vgas::Flight& f, double z_low, double now, double horizon, double radius,
                                   double tolerance) const {
    if (!may_reach(z_low, now, horizon, radius, tolerance)) return std::numeric_limits<double>::infinity();
    return contact(f, radius, horizon);
  }

  // Moving away from the piston (round-off): the contact is stale.
  bool receding(double vz, double u) const { return vz - u > floor_speed; }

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
      walls::collide<Rough>(*this, m, u, r, rough, dissipative);
    }
  }
};

template <>
struct engine_wall<walls::Piston> {
  using type = PistonWall;
};

}  // namespace vgas::particles
