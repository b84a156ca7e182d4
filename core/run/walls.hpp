#pragma once
// The walls of the vibrated box as the counting levels drive them (particles, dsmc): one type per
// wall (core/run/wall_<name>.hpp), listed here once. DSMC's streamer (dsmc/wall_streaming.hpp) takes
// every wall of `BoxWalls` through the operations below; the particle engine holds a tuple of the
// same types, with its own contact policy on top (particles/engine_wall.hpp).
//
// A wall type W carries (docs/architecture.md, "How to add a wall"):
//   static W for_scene(const Scene&);
//   static constexpr double normal;   // its normal into the gas: +1 below the gas, -1 above
//   static constexpr bool is_lid;     // which of the closure test's wall fields it feeds
//   double position(t), velocity(t);  // its surface
//   double touching_centre(t, radius);                  // the centre of a disk touching it at t
//   walls::Band centre_band(t, radius);                 // the heights a centre may take at t
//   walls::Band free_band(t, dt, radius, margin);       // heights that cannot reach it in [t, t + dt]
//   double overlap(z, t, radius);                       // > 0: a centre at z is inside it
//   double contact(const Flight&, radius, t_max);       // first contact (core/model/flight.hpp), or no_contact
//   void record(CycleTotals&, impulse, gain, u);        // a contact, in the cycle ledger's totals
//   void record_ride(CycleTotals&, impulse, gain, u);   // a disk carried along it, not a contact
// `impulse` and `gain` are the disk's momentum change (N s) and energy change (J), u the wall's velocity.
// Every wall is flat and horizontal: its map and its closure hook are the two functions below,
// from `normal` and `is_lid`.
#include <cstddef>
#include <tuple>
#include <utility>

#include "core/model/collision_maps.hpp"
#include "core/model/wall_band.hpp"
#include "core/run/closure_sampler.hpp"
#include "core/run/wall_lid.hpp"
#include "core/run/wall_piston.hpp"
#include "core/scene/scene.hpp"

namespace vgas::walls {

// A wall's map, v_n' = u - r (v_n - u) along its normal (rough disks: the wall version of the rough
// map, core/model/collision_maps.hpp).
template <bool Rough, class W>
void collide(const W&, Motion& m, double u, double r, const RoughParams& rough, bool tangential) {
  collide_wall<Rough>(m, W::normal, u, r, rough, tangential);
}

// A contact into the closure test's wall fields (core/run/closure_sampler.hpp).
template <class W>
void sample(const W&, ClosureSampler& s, double z, double impact, double impulse, double gain, double u) {
  s.wall(W::is_lid, z, impact, impulse, gain, u);
}

// The registration. The order decides a tie: of two contacts at the same instant, the first wall's
// is taken (the lid's, as DSMC always did).
using BoxWalls = std::tuple<Lid, Piston>;

// The operations below take any tuple of wall types (a test drives a test-only wall through them,
// tests/unit/dsmc_walls.cpp); the levels use BoxWalls.
template <class Walls = BoxWalls>
Walls make_walls(const Scene& scene) {
  return [&]<class... W>(std::tuple<W...>*) { return Walls{W::for_scene(scene)...}; }(static_cast<Walls*>(nullptr));
}
inline BoxWalls box_walls(const Scene& scene) { return make_walls<BoxWalls>(scene); }

// f(index, wall) for every wall, in the registration's order.
template <class... W, class F>
void for_each_wall(const std::tuple<W...>& walls, F&& f) {
  [&]<std::size_t... k>(std::index_sequence<k...>) {
    (f(k, std::get<k>(walls)), ...);
  }(std::index_sequence_for<W...>{});
}

// f(wall) for the wall at `index` (one of the registration's).
template <class... W, class F>
void with_wall(const std::tuple<W...>& walls, std::size_t index, F&& f) {
  [&]<std::size_t... k>(std::index_sequence<k...>) {
    ((index == k ? void(f(std::get<k>(walls))) : void()), ...);
  }(std::index_sequence_for<W...>{});
}

// The heights a centre may take at t, between all the walls.
template <class... W>
Band centre_band(const std::tuple<W...>& walls, double t, double radius) {
  Band b;
  for_each_wall(walls, [&](std::size_t, const auto& w) { b = b.intersect(w.centre_band(t, radius)); });
  return b;
}

// The heights from which no wall can be reached during [t, t + dt], `margin` kept.
template <class... W>
Band free_band(const std::tuple<W...>& walls, double t, double dt, double radius, double margin) {
  Band b;
  for_each_wall(walls, [&](std::size_t, const auto& w) { b = b.intersect(w.free_band(t, dt, radius, margin)); });
  return b;
}

}  // namespace vgas::walls
