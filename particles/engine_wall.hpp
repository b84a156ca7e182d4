#pragma once
// A wall of core/run/walls.hpp as the particle engine drives it: the core type (where it is, its
// contact through core's flight, its map, its record into the cycle's totals, its closure hook) with
// the engine's contact policy on top. `EngineWall<W>` is the policy every wall gets by default; a
// wall that needs its own (the piston's reach filter and rebound-speed floor, particles/piston_wall.hpp;
// the lid's top-row filter, particles/lid_wall.hpp) specialises `engine_wall<W>` to a type derived
// from it. The engine holds one of each wall of its tuple (walls::BoxWalls by default) and calls
// them through their types: no virtual call in the hot loop (docs/architecture.md, "How to add a wall").
//
// An engine wall carries, besides the core type's operations:
//   static X for_scene(const Scene&);
//   static constexpr WallReach reach;   // which disks predict its contacts
//   static constexpr bool bounded;      // its prediction stops at the disk's next crossing
//   double predict(const WallWindow<L>&);          // the contact time of a disk in flight, or infinity
//   double impact_speed(vz, u); bool receding(vz, u);  // approach speed; a stale contact
//   void collide<Rough>(Motion&, u, r, impact, rough, dissipative, EventCounters&);  // the contact's map
//   void count(EventCounters&);
#include <algorithm>
#include <tuple>

#include "core/model/collision_maps.hpp"
#include "core/model/flight.hpp"
#include "core/run/walls.hpp"
#include "core/scene/scene.hpp"
#include "particles/event_counters.hpp"

namespace vgas::particles {

// Which disks predict a wall's contacts: those the piston can reach (the rows below A/2 + d/2, or with
// neighbour lists the anchors near it), those in the top row (near the lid), or every disk.
enum class WallReach { piston_rows, top_row, anywhere };

// A disk's wall prediction: its flight from now (`flight()`), the window up to its next crossing
// (`horizon`), and its lowest centre over the window (`lowest()`). Both are formed only by a wall that
// asks, in the branch of a disk that can meet it (formed for every disk, the flight measured 3% more
// instructions in the default scene).
template <class Lowest>
struct WallWindow {
  double now, z, vz, g;  // the disk's height and vertical speed now; gravity
  double horizon, radius, tolerance;
  Lowest lowest;
  ::vgas::Flight flight() const { return {now, z, vz, g}; }
};

template <class W>
struct EngineWall : W {
  static EngineWall for_scene(const Scene& scene) { return {W::for_scene(scene)}; }

  static constexpr WallReach reach = WallReach::anywhere;
  // The contact is asked over the disk's whole future (as the lid's closed form allows): valid until
  // the disk's trajectory changes, which re-predicts it, so it is kept across crossings.
  static constexpr bool bounded = false;
  template <class L>
  double predict(const WallWindow<L>& w) const {
    return W::contact(w.flight(), w.radius, no_contact);
  }

  // The speed of approach along the wall's normal into the gas, and a contact found stale when it
  // fires (round-off: the disk is not approaching).
  double impact_speed(double vz, double u) const { return std::max(-W::normal * (vz - u), 0.0); }
  bool receding(double vz, double u) const { return W::normal * (vz - u) >= 0; }

  template <bool Rough>
  void collide(Motion& m, double u, double r, double, const RoughParams& rough, bool dissipative,
               EventCounters&) const {
    walls::collide<Rough>(*this, m, u, r, rough, dissipative);
  }

  // Counted with the wall whose closure field it feeds.
  void count(EventCounters& counts) const {
    if constexpr (W::is_lid) ++counts.lid;
    else ++counts.piston;
  }
};

// The engine's type for core wall W: EngineWall<W> unless the wall specialises it.
template <class W>
struct engine_wall {
  using type = EngineWall<W>;
};
template <class W>
using engine_wall_t = typename engine_wall<W>::type;

// The engine's walls for a tuple of core walls, in the same order.
template <class Walls>
struct engine_walls;
template <class... W>
struct engine_walls<std::tuple<W...>> {
  using type = std::tuple<engine_wall_t<W>...>;
};
template <class Walls>
using engine_walls_t = typename engine_walls<Walls>::type;

}  // namespace vgas::particles
