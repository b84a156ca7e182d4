#pragma once
// The streamer's exact path near the walls (dsmc/wall_streaming.hpp), for any tuple of wall types:
// compiled for the level's walls in dsmc/wall_streaming.cpp, included by a test that streams a
// test-only wall (tests/unit/dsmc_walls.cpp).
#include <cmath>
#include <limits>

#include "dsmc/wall_bounce.hpp"
#include "dsmc/wall_streaming.hpp"

namespace vgas::dsmc {

namespace wall_streaming_detail {
// Bounces allowed within one step before a Zeno cascade (a disk coming to rest on an inelastic
// wall that pushes it) is ended by letting the disk ride the wall.
inline constexpr int max_bounces_per_step = 16;
inline constexpr std::size_t no_wall = std::numeric_limits<std::size_t>::max();
}  // namespace wall_streaming_detail

template <class Walls>
void BasicWallStreamer<Walls>::stream_near_walls(double t, double dt, Disk d, CycleTotals& totals,
                                                 StreamChecks& checks, ClosureSampler* closure) const {
  const double t_end = t + dt;
  double tc = t;
  Flight f{t, d.z, d.vz, g_};
  for (int bounce_count = 0;; ++bounce_count) {
    // The earliest contact of all the walls; of two at the same instant, the first registered.
    double th = no_contact;
    std::size_t hit = wall_streaming_detail::no_wall;
    walls::for_each_wall(walls_, [&](std::size_t k, const auto& wall) {
      const double tk = wall.contact(f, radius_, t_end);
      if (tk < th) th = tk, hit = k;
    });
    if (hit == wall_streaming_detail::no_wall) break;
    d.x += d.vx * (th - tc);
    d.z = f.position(th);
    d.vz = f.velocity(th);
    tc = th;
    if (bounce_count >= wall_streaming_detail::max_bounces_per_step) {
      walls::with_wall(walls_, hit, [&](const auto& wall) { ride(wall, tc, t_end, d, totals, closure); });
      ++checks.rides;
      return;
    }
    walls::with_wall(walls_, hit, [&](const auto& wall) { bounce(wall, th, d, totals, closure); });
    f = Flight{th, d.z, d.vz, g_};
  }
  d.x = wrap(d.x + d.vx * (t_end - tc));
  d.z = f.position(t_end);
  d.vz = f.velocity(t_end);
  // Round-off can leave a centre a hair beyond a wall; put it back and remember how far it was.
  const walls::Band band = centre_band(t_end);
  if (d.z < band.lo) checks.outside = std::max(checks.outside, band.lo - d.z), d.z = band.lo;
  if (d.z > band.hi) checks.outside = std::max(checks.outside, d.z - band.hi), d.z = band.hi;
}

// A contact at t, the disk at the wall.
template <class Walls>
template <class Wall>
void BasicWallStreamer<Walls>::bounce(const Wall& wall, double t, Disk d, CycleTotals& totals,
                                      ClosureSampler* closure) const {
  const double u = wall.velocity(t);
  const double impact = std::abs(d.vz - u);  // the normal impact speed relative to the wall
  const WallBounceResult b = bounce_off_wall(wall, law_, rotation_, diameter_, mass_, u, d.vx, d.vz, d.spin);
  if (closure) [[unlikely]] walls::sample(wall, *closure, d.z, impact, b.impulse_z, b.gain, u);
  wall.record(totals, b.impulse_z, b.gain, u);
}

// The disk, at the wall at t, rides it until the end of the step: the wall supplies the impulse that
// cancels gravity and follows its motion. The loss is what makes the energy bookkeeping close.
template <class Walls>
template <class Wall>
void BasicWallStreamer<Walls>::ride(const Wall& wall, double t, double t_end, Disk d, CycleTotals& totals,
                                    ClosureSampler* closure) const {
  const double u_end = wall.velocity(t_end);
  const double z_end = wall.touching_centre(t_end, radius_);
  const double J = mass_ * (u_end - d.vz) + mass_ * g_ * (t_end - t);
  const double u_mid = wall.velocity(0.5 * (t + t_end));
  const double de = 0.5 * mass_ * (u_end * u_end - d.vz * d.vz) + mass_ * g_ * (z_end - d.z);
  wall.record_ride(totals, J, de, u_mid);
  // For the closure fields, one contact at the height the ride starts: the wall's whole impulse
  // and work (de: the gravity over the ride is what the kinetic samples see).
  if (closure) [[unlikely]] walls::sample(wall, *closure, d.z, std::abs(d.vz - wall.velocity(t)), J, de, u_mid);
  d.x = wrap(d.x + d.vx * (t_end - t));
  d.z = z_end, d.vz = u_end;
}

}  // namespace vgas::dsmc
