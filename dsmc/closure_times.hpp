#pragma once
// When the DSMC level measures the closure test's fields (docs/closure.md, core/run/closure_sampler.hpp):
// the windows' boundaries at phase k / phase_windows (phase 0 = piston lowest), which the step
// schedule makes steps end on, and the kinetic samples, `samples` per window and cycle, offset by a
// random fraction of their spacing drawn anew at each phase 0 (as at the particle level,
// particles/run_schedule.hpp), so that the sampled integrals over a window are unbiased. The samples
// fall inside steps: the run evaluates the streamed state at their exact times.
#include <cmath>
#include <limits>
#include <random>

#include "core/model/piston.hpp"
#include "core/scene/scene.hpp"

namespace vgas::dsmc {

class ClosureTimes {
 public:
  ClosureTimes(const Scene& s, double period)
      : period_(period),
        windows_(s.measure.closure->phase_bins),
        per_cycle_(static_cast<long long>(s.measure.closure->phase_bins) * s.measure.closure->samples),
        spacing_(period / static_cast<double>(per_cycle_)),
        rng_(s.run.seed ^ 0x636c6f73757265ULL) {  // the closure samples' offsets only
    first_ = piston_lowest_phase(s.piston_motion());
    first_ = (first_ - std::floor(first_)) * period;
    redraw();
  }
  int windows() const { return windows_; }
  // Window k's start (phase k / windows) as a time after a cycle's start (t = cycle x period), in [0, period).
  double boundary_offset(int k) const {
    double o = std::fmod(first_ + k * period_ / windows_, period_);
    return o < 0 ? o + period_ : o;
  }
  // The seconds a sample stands for.
  double sample_weight() const { return spacing_; }
  // The next sample's time, and on to the one after it.
  double next_sample() const { return next_; }
  void advance() {
    if (++count_ % per_cycle_ == 0) redraw();
    next_ = first_ + (static_cast<double>(count_) + jitter_) * spacing_;
  }

 private:
  void redraw() {
    jitter_ = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
    next_ = first_ + (static_cast<double>(count_) + jitter_) * spacing_;
  }
  double period_;
  int windows_;
  long long per_cycle_;
  double spacing_, first_ = 0, jitter_ = 0, next_ = 0;
  long long count_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace vgas::dsmc
