#pragma once
// The lid as the particle engine drives it: core's wall (core/run/wall_lid.hpp: contact prediction
// through core's flight, the collision map, the cycle ledger's record, the closure hook) with the
// engine's default contact policy (particles/engine_wall.hpp), but predicted by the top row's disks
// only: the rows below cannot reach it before they cross into the top row.
#include "core/run/wall_lid.hpp"
#include "core/scene/scene.hpp"
#include "particles/engine_wall.hpp"

namespace vgas::particles {

struct LidWall : EngineWall<walls::Lid> {
  static LidWall for_scene(const Scene& scene) { return {{walls::Lid::for_scene(scene)}}; }
  static constexpr WallReach reach = WallReach::top_row;
};

template <>
struct engine_wall<walls::Lid> {
  using type = LidWall;
};

}  // namespace vgas::particles
