#pragma once
// The lid at rest as a wall of the counting levels (particles, dsmc): when a disk in free flight meets
// it (core/model/flight.hpp) and what the cycle's totals record of a contact, the lid observables of
// docs/physics.md §3 (core/run/cycle_ledger.hpp); its map is every wall's. The concept every wall
// follows is described in core/run/walls.hpp.
#include "core/model/flight.hpp"
#include "core/model/wall_band.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/scene/scene.hpp"

namespace vgas::walls {

struct Lid {
  double height;  // the lid's surface (m)

  static Lid for_scene(const Scene& scene) { return {scene.lid_height()}; }

  static constexpr double normal = -1.0;  // the wall's normal, into the gas
  static constexpr bool is_lid = true;
  double position(double) const { return height; }
  double velocity(double) const { return 0.0; }

  // ---- where a centre can be ----
  double touching_centre(double, double radius) const { return height - radius; }
  Band centre_band(double t, double radius) const { return {Band{}.lo, touching_centre(t, radius)}; }
  // Heights from which a centre cannot reach the lid, `margin` kept (the lid does not move).
  Band free_band(double, double, double radius, double margin) const { return {Band{}.lo, height - radius - margin}; }
  double overlap(double z, double, double radius) const { return z - (height - radius); }

  // ---- prediction ----
  double contact(const Flight& f, double radius, double t_max) const {
    return next_lid_contact(f, radius, height, t_max);
  }

  // ---- the contact's record ----
  // A contact: the disk's impulse and energy gain, the wall at u. The lid takes the opposite impulse
  // (counted positive upwards) and loses what the disk's impulse times u (its work on the disk, 0 at
  // rest) did not give the disk.
  void record(CycleTotals& c, double impulse, double gain, double u) const {
    record_ride(c, impulse, gain, u);
    c.lid_hits += 1;
  }
  // A disk riding the lid (dsmc/wall_streaming_paths.hpp): its impulse and loss, no hit counted.
  void record_ride(CycleTotals& c, double impulse, double gain, double u) const {
    c.lid_impulse += -impulse;
    c.loss_lid += impulse * u - gain;
  }
};

}  // namespace vgas::walls
