#pragma once
// A wall that only the tests know (docs/architecture.md, "How to add a wall"): a ceiling rising at
// constant speed (a box that opens), whose contact and bounce have closed forms. Its surface, bands
// and contacts are its own; its record (a moving wall's impulse, work and loss, into the lid's
// totals) and everything else are the lid's. DSMC's streamer drives it in tests/unit/dsmc_walls.cpp,
// the particle engine in tests/unit/particles_machinery.cpp.
#include <cmath>

#include "core/model/flight.hpp"
#include "core/model/wall_band.hpp"
#include "core/run/wall_lid.hpp"
#include "core/scene/scene.hpp"

namespace vgas_test {

struct RisingCeiling : vgas::walls::Lid {
  double speed;  // m/s; `height` is its surface at t = 0

  static RisingCeiling for_scene(const vgas::Scene& s) { return {vgas::walls::Lid::for_scene(s), 0.25}; }
  double position(double t) const { return height + speed * t; }
  double velocity(double) const { return speed; }
  double touching_centre(double t, double radius) const { return position(t) - radius; }
  vgas::walls::Band centre_band(double t, double radius) const {
    return {vgas::walls::Band{}.lo, touching_centre(t, radius)};
  }
  // It rises: its lowest surface over a step is at the step's start.
  vgas::walls::Band free_band(double t, double, double radius, double margin) const {
    return {vgas::walls::Band{}.lo, touching_centre(t, radius) - margin};
  }
  double overlap(double z, double t, double radius) const { return z - touching_centre(t, radius); }
  double contact(const vgas::Flight& f, double radius, double t_max) const {
    // The gap position(t) - radius - z(t) as c0 + c1 tau + c2 tau^2 after f.t.
    const double tau = vgas::first_closing_root(touching_centre(f.t, radius) - f.z, speed - f.v, 0.5 * f.g,
                                                t_max - f.t, vgas::contact_tolerance(2.0 * radius));
    return std::isfinite(tau) ? f.t + tau : vgas::no_contact;
  }
};

}  // namespace vgas_test
