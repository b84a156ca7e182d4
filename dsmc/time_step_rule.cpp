#include "dsmc/time_step_rule.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace vgas::dsmc {

TimeStepRule::TimeStepRule(const Settings& settings, double period)
    : longest_(period / settings.steps_per_period), dt_per_collision_(settings.dt_per_collision) {}

TimeStepRule::TimeStep TimeStepRule::next(double remaining, bool measuring) {
  double dt = longest_;
  const double r = rate();
  if (r > 0) dt = std::min(dt, dt_per_collision_ / r);
  if (dt < longest_ / max_steps_factor) {
    dt = longest_ / max_steps_factor;
    if (measuring) ++cap_hits_;
  }
  const double left = std::ceil(remaining / dt - 1e-9);
  if (measuring) rule_collisions_ += r * remaining / std::max(left, 1.0), ++rule_steps_;
  if (left <= 1) return {remaining, true};
  return {remaining / left, false};
}

void TimeStepRule::write(std::map<std::string, double>& dg, std::map<std::string, std::string>& messages) const {
  // The expected collision rate per disk of the fastest cell the rule follows (1/s) at the end, and
  // that rate times the step over the measured steps.
  dg["peak_collision_rate"] = rate();
  dg["dt_over_collision_time"] = rule_steps_ > 0 ? rule_collisions_ / static_cast<double>(rule_steps_) : 0.0;
  dg["steps_cap_hits"] = static_cast<double>(cap_hits_);
  if (cap_hits_ > 0)
    messages["time_step"] = fmt::format("{} measured steps at the shortest allowed, period / ({} x steps_per_period): "
                                        "dsmc.dt_per_collision over the fastest cell's expected collision rate was shorter (a "
                                        "collapsing, overpacked layer?)", cap_hits_, max_steps_factor);
}

}  // namespace vgas::dsmc
