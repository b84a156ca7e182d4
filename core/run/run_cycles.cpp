#include "core/run/run_cycles.hpp"

#include <fmt/core.h>

#include <algorithm>

namespace vgas {

RunCycles::RunCycles(const Scene& scene, const RunControl& control, StoppingRule::Clock::time_point start, Progress& progress)
    : rule_(scene, control, start), progress_(progress), transient_(scene.run.transient) {
  progress_.set_total(transient_ + rule_.target_cycles(), "cycles");
}

std::optional<std::string> RunCycles::interruption(double t) const {
  if (const auto why = rule_.interruption()) return fmt::format("{} at t = {:.6g} s (cycle {})", *why, t, completed_);
  return std::nullopt;
}

bool RunCycles::end_cycle(const StoppingRule::Observable& observable, Result& out) {
  ++completed_;
  progress_.advance_to(completed_);
  return rule_.cycles_done(completed_ - transient_, observable, out);
}

void RunCycles::finish(Result& out) const {
  out.diagnostics["cycles_completed"] = completed_;
  out.diagnostics["measured_cycles"] = std::max(0, completed_ - transient_);
  rule_.state_targeted_errors(out);
}

}  // namespace vgas
