#pragma once
// The lid as the particle engine drives it: core's wall (core/run/wall_lid.hpp: contact prediction
// through core's flight, the collision map, the cycle ledger's record, the closure hook) with the
// engine's stale-contact test and event counter. Held by value in the engine and called through its
// type: no virtual call in the hot loop.
#include <limits>

#include "core/model/collision_maps.hpp"
#include "core/model/flight.hpp"
#include "core/run/wall_lid.hpp"
#include "core/run/walls.hpp"
#include "particles/event_counters.hpp"

namespace vgas::particles {

struct LidWall : walls::Lid {
  // The contact of a disk in flight f, or infinity.
  double predict(const ::vgas::Flight& f, double radius) const {
    return contact(f, radius, std::numeric_limits<double>::infinity());
  }

  double impact_speed(double vz, double) const { return vz; }
  bool receding(double vz, double) const { return vz <= 0; }

  template <bool Rough>
  void collide(Motion& m, double u, double r, double, const RoughParams& rough, bool dissipative,
               EventCounters&) const {
    walls::collide<Rough>(*this, m, u, r, rough, dissipative);
  }

  void count(EventCounters& counts) const { ++counts.lid; }
};

}  // namespace vgas::particles
