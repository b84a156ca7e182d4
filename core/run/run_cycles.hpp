#pragma once
// The run skeleton both counting levels walk (docs/architecture.md, "The run schedule"): the transient,
// the cycles completed, the measured cycles, the stopping rule's checks (core/run/stopping_rule.hpp)
// with the progress bar, and the "stopped" message of an interrupted run. A level calls
// interruption() now and then (a clock read) and end_cycle() at each cycle's end.
#include <optional>
#include <string>

#include "core/run/progress.hpp"
#include "core/run/stopping_rule.hpp"

namespace vgas {

class RunCycles {
 public:
  // `start` is when the run's wall clock started.
  RunCycles(const Scene& scene, const RunControl& control, StoppingRule::Clock::time_point start, Progress& progress);

  int completed() const { return completed_; }
  // Past the transient: the cycle under way is measured.
  bool measuring() const { return completed_ >= transient_; }
  // The measured cycle under way, from 0 (negative in the transient).
  int measured() const { return completed_ - transient_; }

  // Why to stop now, with where the run was ("wall time limit of 60 s reached at t = 1.2 s (cycle
  // 40)"), or nothing: the level ends the run flagged incomplete with this as messages["stopped"].
  std::optional<std::string> interruption(double t) const;
  // A cycle ended: counted, shown, and tested by the stopping rule; true when the run is complete.
  bool end_cycle(const StoppingRule::Observable& observable, Result& out);
  // At the end, after the level filled `out`: the cycle counts and the targeted errors' statement.
  void finish(Result& out) const;

 private:
  StoppingRule rule_;
  Progress& progress_;
  int transient_;
  int completed_ = 0;
};

}  // namespace vgas
