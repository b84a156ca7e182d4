#pragma once
// The stopping rule every level applies, written once (docs/architecture.md, "Written once"):
// - interrupted (the run ends flagged incomplete): the wall-time limit, RunControl::wall_time
//   overriding the scene's run.wall_time, or a cancel through RunControl::cancelled;
// - complete: after run.cycles measured cycles, or with run.rel_error once stderr(X) <= rel_error |X|
//   for every X of run.rel_error_of (P unless the scene names other observables of the cycle
//   ledger; tested from 2 x run.batches measured cycles on, every cycle up to 200 and every
//   measured/100 cycles beyond, since the correlated error costs O(cycles x window)), at most
//   run.max_cycles measured cycles, when a "cap" message and the rel_error_cap_hit diagnostic say
//   the target was not reached. Past its first test a run is stopped on, and states, the upper
//   bound stderr (1 + delta) of a targeted error, delta that error's own relative error (Wolff Eq.
//   42, Estimate::stderr_uncertainty): stopping at the first test that a noisy error estimate
//   passes selects the runs where it is low (the clustering contrast at 2%: spread / stated error
//   1.18 over 96 seeds; docs/accuracy.md, "A stopping rule on a noisy error"). At the first test
//   every run is tested alike and states its error as estimated.
// A level polls interruption() now and then (it costs a clock read) and asks cycles_done() at each
// cycle end; a level without cycles (the steady continuum) uses interruption() alone.
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/run/result.hpp"
#include "core/run/solver.hpp"
#include "core/scene/scene.hpp"

namespace vgas {

// What a counting level can be asked to make precise (run.rel_error_of): the cycle ledger's
// observables (CycleLedger::target_observables), T_bed, which each level's profile sampler keeps
// in blocks of cycles with its correlated error, and the clustering contrast (measure.clustering;
// the DSMC level refuses it, dsmc/precision_target.hpp).
const std::vector<std::string>& precision_target_observables();

class StoppingRule {
 public:
  using Clock = std::chrono::steady_clock;
  // `start` is when the run's wall clock started.
  StoppingRule(const Scene& scene, const RunControl& control, Clock::time_point start = Clock::now());

  // Why to stop now ("wall time limit of 60 s reached", "cancelled"), or nothing. The level adds
  // where it was (e.g. " at t = 1.2 s (cycle 40)").
  std::optional<std::string> interruption() const;

  bool until_precise() const { return rel_error_.has_value(); }
  // The most measured cycles the run may take: run.cycles, or run.max_cycles with a precision target.
  int target_cycles() const { return target_; }
  // An observable of the cycle ledger so far, by name (the level's ledger).
  using Observable = std::function<Estimate(const std::string& name)>;
  // At a cycle end with `measured` cycles measured: is the run complete? `observable` is called
  // (for each targeted name, until one is not yet precise) only when the precision target is
  // tested. Writes the cap message into `out`.
  bool cycles_done(int measured, const Observable& observable, Result& out) const;
  // After the level has filled `out` (its measured_cycles diagnostic included): a complete run that
  // reached its target past the first test states the upper bound for each targeted observable,
  // with the factor as the diagnostic X_stderr_upper_factor.
  void state_targeted_errors(Result& out) const;

 private:
  // The error the target is tested on after `measured` cycles: the estimate at the first test, its
  // upper bound later.
  double stated_error(const Estimate& X, int measured) const;
  // stated_error(X) <= rel_error |X| for a known X with a finite error.
  bool within_target(const Estimate& X, int measured) const;

  std::function<bool()> cancelled_;  // a copy: callers pass temporary RunControls (issue 14)
  Clock::time_point start_;
  std::optional<double> wall_limit_;
  std::optional<double> rel_error_;
  std::vector<std::string> targets_;  // run.rel_error_of
  int target_, max_cycles_, min_cycles_for_error_;
};

}  // namespace vgas
