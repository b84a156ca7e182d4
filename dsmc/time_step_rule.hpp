#pragma once
// The DSMC time step (docs/dsmc.md, "Time step"): at most dt_per_collision over the collision rate
// per disk the fastest cell expects from the last step's state (before the first step, the
// profile's Enskog estimate), at most period / steps_per_period, and at least 1 / max_steps_factor
// of that; the time to the next stop is tiled with equal steps no longer than this, so that steps
// end on the stops. Keeps the rule's own diagnostics.
#include <map>
#include <string>

#include "dsmc/settings.hpp"

namespace vgas::dsmc {

class TimeStepRule {
 public:
  // At most this many times steps_per_period steps per cycle: a gas collapsing to T -> 0 onto a
  // wall (point disks have no hard core, docs/physics.md §6) drives the Enskog collision frequency
  // up without bound; beyond the cap the run goes on with a message instead of stalling [choice].
  static constexpr int max_steps_factor = 100;

  TimeStepRule(const Settings& settings, double period);

  // The next step with `remaining` seconds to the next stop, and whether it ends there; a measured
  // step counts in the diagnostics.
  struct TimeStep {
    double dt;
    bool last;
  };
  TimeStep next(double remaining, bool measuring);

  // The collision rate per disk the grid planner expects from the time-averaged profile (1/s), and
  // the fastest cell's of the last step (1/s, 0: none yet).
  void set_profile_rate(double rate) { profile_rate_ = rate; }
  void set_step_rate(double rate) { step_rate_ = rate; }

  // peak_collision_rate, dt_over_collision_time, steps_cap_hits; the `time_step` message at the cap.
  void write(std::map<std::string, double>& diagnostics, std::map<std::string, std::string>& messages) const;

 private:
  double rate() const { return step_rate_ > 0 ? step_rate_ : profile_rate_; }

  double longest_, dt_per_collision_;
  double profile_rate_ = 0, step_rate_ = 0;
  long long cap_hits_ = 0;      // measured steps at the shortest allowed
  double rule_collisions_ = 0;  // the rule's rate times the step, summed over the measured steps
  long long rule_steps_ = 0;
};

}  // namespace vgas::dsmc
