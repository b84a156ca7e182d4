#pragma once
// The streaming step of the vibrated box (docs/physics.md §6.2): every disk flies exactly
// (ballistic under gravity, straight without it) for one time step and bounces off the piston and
// the lid, possibly several times, at the exact contact times given by core's intersection code
// (next_piston_contact, next_lid_contact). Disks far from both walls over the whole step take a
// fast path that provably has no contact, so the exact solvers run only near the walls.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/closure_sampler.hpp"
#include "core/flight.hpp"
#include "core/piston.hpp"
#include "core/restitution.hpp"
#include "core/scene.hpp"
#include "dsmc/particle_arrays.hpp"
#include "dsmc/wall_bounce.hpp"

namespace vgas::dsmc {

// Wall totals in simulated-disk units (multiply by the weight for real disks).
struct WallTally {
  double lid_hits = 0, lid_impulse = 0, lid_loss = 0;  // lid impulse counted positive (upward push on the lid)
  double piston_hits = 0, piston_impulse = 0, piston_work = 0, piston_loss = 0;
  long long sticks = 0;  // Zeno cascades ended by letting the disk ride the wall for the rest of a step
  double outside = 0;    // largest round-off excursion beyond a wall, put back (m)
};

class WallStreamer {
 public:
  WallStreamer(const Scene& scene)
      : piston_(scene.piston_motion()),
        law_(BuiltinLaws::to_variant(scene.wall_law())),
        rotation_(scene.rotation),
        g_(scene.gravity_g()),
        radius_(0.5 * scene.grains.diameter),
        diameter_(scene.grains.diameter),
        mass_(scene.grains.mass),
        z_lid_(scene.lid_height()),
        width_(scene.box.width),
        a_max_(std::visit([](const auto& p) { return p.max_acceleration(); }, piston_)),
        moving_(scene.piston.stroke > 0) {}

  // `closure`: where each wall contact is booked for the closure test's fields (nullptr: nowhere,
  // at no cost but a branch per contact).
  template <bool Gravity, bool Spin>
  void stream(ParticleArrays& p, double t, double dt, WallTally& tally, ClosureSampler* closure = nullptr) const;

  double lowest_centre(double t) const { return piston_position(piston_, t) + radius_; }
  double highest_centre() const { return z_lid_ - radius_; }

 private:
  // The exact path for one disk that may touch a wall during [t, t + dt].
  void stream_near_walls(double t, double dt, double& x, double& z, double& vx, double& vz, double* spin,
                         WallTally& tally, ClosureSampler* closure) const;
  double wrap(double x) const {
    if (x < 0 || x >= width_) x -= width_ * std::floor(x / width_);
    return x >= width_ ? 0.0 : x;
  }

  PistonMotion piston_;
  BuiltinLaws::variant law_;  // the concrete law: one visit per bounce, r(v) inlined
  std::optional<RotationSpec> rotation_;
  double g_, radius_, diameter_, mass_, z_lid_, width_, a_max_;
  bool moving_;
};

template <bool Gravity, bool Spin>
void WallStreamer::stream(ParticleArrays& p, double t, double dt, WallTally& tally, ClosureSampler* closure) const {
  const double g = Gravity ? g_ : 0.0;
  // Highest piston surface during the step: above the chord by at most a_max dt^2 / 8.
  const double zp_hi = std::max(piston_position(piston_, t), piston_position(piston_, t + dt)) +
                       (moving_ ? 0.125 * a_max_ * dt * dt : 0.0);
  const double margin = 4.0 * contact_tolerance(diameter_);
  const double piston_clear = zp_hi + radius_ + margin;
  const double lid_clear = z_lid_ - radius_ - margin;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    const double z0 = p.z[i], v0 = p.vz[i];
    const double z1 = z0 + v0 * dt - 0.5 * g * dt * dt;
    double hi = std::max(z0, z1);
    if constexpr (Gravity) {
      if (v0 > 0 && v0 < g * dt) hi = z0 + 0.5 * v0 * v0 / g;  // apex inside the step
    }
    const double lo = std::min(z0, z1);  // the path is concave (or straight): lowest at an end
    if (lo > piston_clear && hi < lid_clear) [[likely]] {
      p.z[i] = z1;
      p.vz[i] = v0 - g * dt;
      p.x[i] = wrap(p.x[i] + p.vx[i] * dt);
      continue;
    }
    double* spin = nullptr;
    if constexpr (Spin) spin = &p.spin[i];
    stream_near_walls(t, dt, p.x[i], p.z[i], p.vx[i], p.vz[i], spin, tally, closure);
  }
}

}  // namespace vgas::dsmc
