#include "particles/zeno_guard.hpp"

#include <fmt/core.h>

namespace vgas::particles {

std::string ZenoGuard::diagnose_disk(int i, double x, double z, double piston_gap, double lid_gap, double d, double t,
                                     double period, bool at_wall) const {
  const bool near_piston = piston_gap < 1e-3 * d, near_lid = lid_gap < 1e-3 * d;
  std::string cause;
  if (at_wall && near_piston) cause = "a disk pinned to the piston (a Zeno cascade of ever smaller bounces)";
  else if (at_wall && near_lid) cause = "a disk pinned to the lid (a Zeno cascade of ever smaller bounces)";
  else if (near_piston) cause = "inelastic collapse against the piston (an unbounded cascade of disk-disk collisions)";
  else if (near_lid) cause = "inelastic collapse against the lid (an unbounded cascade of disk-disk collisions)";
  else cause = "inelastic collapse (an unbounded cascade of disk-disk collisions)";
  return fmt::format(
      "Zeno guard: {} at x = {:.5g} m, z = {:.5g} m (disk {}), t = {:.6g} s (cycle {}); disk {} had {} collisions "
      "and the box {} in this cycle, over the bound run.max_events_per_disk_cycle = {:g} (per disk; times N for the box). "
      "Remedies: the TC model ([tc] time = ...), a softer restitution law, or a larger bound.",
      cause, x, z, i, t, static_cast<long long>(t / period), i, count_[i], total_, static_cast<double>(bound_));
}

}  // namespace vgas::particles
