#pragma once
// The lid at rest as the particle engine sees it: when a disk in free flight meets it, what a
// contact does to the disk, and what the cycle's totals record (the lid observables, docs/physics.md §3).
// Held by value in the engine and called through its type: no virtual call in the hot loop.
#include <limits>

#include "core/collision_maps.hpp"
#include "core/cycle_ledger.hpp"
#include "core/flight.hpp"
#include "particles/event_counters.hpp"

namespace vgas::particles {

struct LidWall {
  double z;  // the lid's height

  static constexpr double normal = -1.0;  // the wall's normal, into the gas
  double velocity(double) const { return 0.0; }

  // The contact of a disk in flight f, or infinity.
  double predict(const ::vgas::Flight& f, double radius) const {
    return next_lid_contact(f, radius, z, std::numeric_limits<double>::infinity());
  }

  double impact_speed(double vz, double) const { return vz; }
  bool receding(double vz, double) const { return vz <= 0; }
  double overlap(double z_disk, double, double radius) const { return z_disk - (z - radius); }

  template <bool Rough>
  void collide(Motion& m, double u, double r, double, const RoughParams& rough, bool dissipative,
               EventCounters&) const {
    collide_wall<Rough>(m, normal, u, r, rough, dissipative);
  }

  void count(EventCounters& counts) const { ++counts.lid; }
  // The disk's impulse and energy gain at a contact: the lid takes the opposite impulse (counted
  // positive upwards) and the energy the disk loses.
  void record(CycleTotals& c, double impulse, double gain, double) const {
    c.lid_impulse += -impulse;
    c.lid_hits += 1;
    c.loss_lid += -gain;
  }
};

}  // namespace vgas::particles
