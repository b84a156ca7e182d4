#pragma once
// The streaming step of the vibrated box (docs/physics.md §6.2): every disk flies exactly
// (ballistic under gravity, straight without it) for one time step and bounces off the walls of
// core/run/walls.hpp (the piston and the lid), possibly several times, at the exact contact times each
// wall gives (core/model/flight.hpp), recording each contact into the cycle's totals as the wall does.
// Disks far from every wall over the whole step take a fast path that provably has no contact, so
// the exact solvers run only near the walls. The streamer knows no wall by name: a new wall is its
// type in core/ and its line in `walls::BoxWalls`.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/model/flight.hpp"
#include "core/model/restitution.hpp"
#include "core/run/closure_sampler.hpp"
#include "core/run/cycle_ledger.hpp"
#include "core/run/walls.hpp"
#include "core/scene/scene.hpp"
#include "dsmc/particle_arrays.hpp"

namespace vgas::dsmc {

// What streaming checks besides the ledger's totals, per cycle.
struct StreamChecks {
  long long rides = 0;  // Zeno cascades ended by letting the disk ride a wall for the rest of a step
  double outside = 0;   // largest round-off excursion beyond a wall, put back (m)
};

// `Walls`: a tuple of wall types (core/run/walls.hpp); the level's is walls::BoxWalls (WallStreamer,
// compiled once in dsmc/wall_streaming.cpp), a test's may add its own (dsmc/wall_streaming_paths.hpp).
template <class Walls>
class BasicWallStreamer {
 public:
  BasicWallStreamer(const Scene& scene)
      : walls_(walls::make_walls<Walls>(scene)),
        law_(BuiltinLaws::to_variant(scene.wall_law())),
        rotation_(scene.rotation),
        g_(scene.gravity_g()),
        radius_(0.5 * scene.grains.diameter),
        diameter_(scene.grains.diameter),
        mass_(scene.grains.mass),
        width_(scene.box.width) {}

  // Streams every disk over [t, t + dt]; the wall contacts go to `totals` (simulated-disk units),
  // and to `closure` for the closure test's fields (nullptr: nowhere, at no cost but a branch per contact).
  template <bool Gravity, bool Spin>
  void stream(ParticleArrays& p, double t, double dt, CycleTotals& totals, StreamChecks& checks,
              ClosureSampler* closure = nullptr) const;

  // The heights a centre may take at t, between the walls.
  walls::Band centre_band(double t) const { return walls::centre_band(walls_, t, radius_); }
  double lowest_centre(double t) const { return centre_band(t).lo; }

 private:
  // What one disk near the walls carries through its contacts.
  struct Disk {
    double& x;
    double& z;
    double& vx;
    double& vz;
    double* spin;
  };
  // The exact path for one disk that may touch a wall during [t, t + dt].
  void stream_near_walls(double t, double dt, Disk d, CycleTotals& totals, StreamChecks& checks,
                         ClosureSampler* closure) const;
  template <class Wall>
  void bounce(const Wall& wall, double t, Disk d, CycleTotals& totals, ClosureSampler* closure) const;
  template <class Wall>
  void ride(const Wall& wall, double t, double t_end, Disk d, CycleTotals& totals, ClosureSampler* closure) const;
  double wrap(double x) const {
    if (x < 0 || x >= width_) x -= width_ * std::floor(x / width_);
    return x >= width_ ? 0.0 : x;
  }

  Walls walls_;
  BuiltinLaws::variant law_;  // the concrete law: one visit per bounce, r(v) inlined
  std::optional<RotationSpec> rotation_;
  double g_, radius_, diameter_, mass_, width_;
};

using WallStreamer = BasicWallStreamer<walls::BoxWalls>;
extern template class BasicWallStreamer<walls::BoxWalls>;  // dsmc/wall_streaming.cpp

template <class Walls>
template <bool Gravity, bool Spin>
void BasicWallStreamer<Walls>::stream(ParticleArrays& p, double t, double dt, CycleTotals& totals, StreamChecks& checks,
                          ClosureSampler* closure) const {
  const double g = Gravity ? g_ : 0.0;
  const walls::Band clear = walls::free_band(walls_, t, dt, radius_, 4.0 * contact_tolerance(diameter_));
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    const double z0 = p.z[i], v0 = p.vz[i];
    const double z1 = z0 + v0 * dt - 0.5 * g * dt * dt;
    double hi = std::max(z0, z1);
    if constexpr (Gravity) {
      if (v0 > 0 && v0 < g * dt) hi = z0 + 0.5 * v0 * v0 / g;  // apex inside the step
    }
    const double lo = std::min(z0, z1);  // the path is concave (or straight): lowest at an end
    if (lo > clear.lo && hi < clear.hi) [[likely]] {
      p.z[i] = z1;
      p.vz[i] = v0 - g * dt;
      p.x[i] = wrap(p.x[i] + p.vx[i] * dt);
      continue;
    }
    double* spin = nullptr;
    if constexpr (Spin) spin = &p.spin[i];
    stream_near_walls(t, dt, Disk{p.x[i], p.z[i], p.vx[i], p.vz[i], spin}, totals, checks, closure);
  }
}

}  // namespace vgas::dsmc
