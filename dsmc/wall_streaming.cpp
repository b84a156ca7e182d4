#include "dsmc/wall_streaming.hpp"

#include <cmath>

namespace vgas::dsmc {

namespace {
// Bounces allowed within one step before a Zeno cascade (a disk coming to rest on an inelastic
// wall that pushes it) is ended by letting the disk ride the wall.
constexpr int max_bounces_per_step = 16;
}  // namespace

void WallStreamer::stream_near_walls(double t, double dt, double& x, double& z, double& vx, double& vz, double* spin,
                                     WallTally& tally, ClosureSampler* closure) const {
  const double t_end = t + dt;
  double tc = t;
  Flight f{t, z, vz, g_};
  for (int bounce = 0;; ++bounce) {
    const double tl = next_lid_contact(f, radius_, z_lid_, t_end);
    const double tp = next_piston_contact(f, radius_, piston_, t_end);
    const double th = std::min(tl, tp);
    if (th == no_contact) break;
    x += vx * (th - tc);
    z = f.position(th);
    vz = f.velocity(th);
    tc = th;
    const bool lid = tl <= tp;
    if (bounce >= max_bounces_per_step) {
      // Ride the wall until the end of the step: the wall supplies the impulse that cancels gravity
      // and follows its motion. The loss is what makes the energy bookkeeping close.
      const double u_end = lid ? 0.0 : piston_velocity(piston_, t_end);
      const double z_end = lid ? z_lid_ - radius_ : piston_position(piston_, t_end) + radius_;
      const double J = mass_ * (u_end - vz) + mass_ * g_ * (t_end - tc);
      const double u_mid = lid ? 0.0 : piston_velocity(piston_, 0.5 * (tc + t_end));
      const double de = 0.5 * mass_ * (u_end * u_end - vz * vz) + mass_ * g_ * (z_end - z);
      const double work = J * u_mid;
      if (lid) tally.lid_impulse -= J, tally.lid_loss += work - de;
      else tally.piston_impulse += J, tally.piston_work += work, tally.piston_loss += work - de;
      // For the closure fields, one contact at the height the ride starts: the wall's whole impulse
      // and work (de: the gravity over the ride is what the kinetic samples see).
      if (closure) [[unlikely]]
        closure->wall(lid, z, std::abs(vz - (lid ? 0.0 : piston_velocity(piston_, tc))), J, de, u_mid);
      x = wrap(x + vx * (t_end - tc));
      z = z_end, vz = u_end;
      ++tally.sticks;
      return;
    }
    const double u = lid ? 0.0 : piston_velocity(piston_, th);
    const double impact = std::abs(vz - u);  // the normal impact speed relative to the wall
    const WallBounceResult b = bounce_off_wall(law_, rotation_, diameter_, mass_, lid ? -1.0 : 1.0, u, vx, vz, spin);
    if (closure) [[unlikely]] closure->wall(lid, z, impact, b.impulse_z, b.work - b.loss, u);
    if (lid) {
      tally.lid_hits += 1, tally.lid_impulse -= b.impulse_z, tally.lid_loss += b.loss;
    } else {
      tally.piston_hits += 1, tally.piston_impulse += b.impulse_z, tally.piston_work += b.work;
      tally.piston_loss += b.loss;
    }
    f = Flight{th, z, vz, g_};
  }
  x = wrap(x + vx * (t_end - tc));
  z = f.position(t_end);
  vz = f.velocity(t_end);
  // Round-off can leave a centre a hair beyond a wall; put it back and remember how far it was.
  const double lo = piston_position(piston_, t_end) + radius_, hi = z_lid_ - radius_;
  if (z < lo) tally.outside = std::max(tally.outside, lo - z), z = lo;
  if (z > hi) tally.outside = std::max(tally.outside, z - hi), z = hi;
}

}  // namespace vgas::dsmc
