#pragma once
// The engine's timed operations (HOOMD-style triggers created from the scene): the end of each
// cycle, profile and T_bed samples at regular times within a cycle, time-series samples, and one
// sample per cycle at the snapshot phase (snapshots and clustering), and the movie frames of one
// cycle after the transient. Only what the scene asks for is scheduled; the engine compares one
// cached time with its event queue per event.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/scene/scene.hpp"

namespace vgas::particles {

enum class Trigger { cycle_end, profile_sample, series_sample, phase_sample, movie_frame, closure_boundary, closure_sample };

class RunSchedule {
 public:
  // Samples per cycle of the profiles (or of the internal T_bed grid when profiles are not asked).
  static constexpr int profile_samples_per_cycle = 64;
  static constexpr int bed_samples_per_cycle = 16;

  explicit RunSchedule(const Scene& s) : jitter_rng_(s.run.seed ^ 0x636c6f73757265ULL) {
    const double tau = s.period();
    // Phase 0 = piston lowest, where the waveform says (core/model/piston.hpp).
    double phase0 = piston_lowest_phase(s.piston_motion());
    phase0 -= std::floor(phase0);
    if (s.measure.closure) {
      // First, so that a window boundary at a cycle's end is taken before the cycle closes (the
      // last window of a run is then complete).
      const int windows = s.measure.closure->phase_bins, samples = s.measure.closure->samples;
      add(Trigger::closure_boundary, phase0 * tau, tau / windows);
      // The window's samples at a random offset, drawn anew each cycle: unbiased time integrals.
      add(Trigger::closure_sample, phase0 * tau, tau / (windows * samples));
      items_.back().per_cycle = static_cast<long long>(windows) * samples;
      redraw(items_.back());
    }
    add(Trigger::cycle_end, tau, tau);
    const int k = s.measure.profiles ? profile_samples_per_cycle : bed_samples_per_cycle;
    add(Trigger::profile_sample, 0.5 * tau / k, tau / k);
    if (s.measure.time_series) add(Trigger::series_sample, 0.0, s.measure.time_series->interval);
    if (s.measure.snapshots || s.measure.clustering) {
      const double phase = s.measure.snapshots ? s.measure.snapshots->phase : 0.0;
      double offset = phase + piston_lowest_phase(s.piston_motion());
      offset -= std::floor(offset);
      add(Trigger::phase_sample, offset * tau, tau);
    }
    if (const int frames = s.measure.movie_frames; frames > 0)
      add(Trigger::movie_frame, s.movie_frame_time(0), tau / frames, frames);
    pick();
  }
  double next_time() const { return next_time_; }
  Trigger next_kind() const { return items_[next_].kind; }
  // The seconds a closure sample stands for (its spacing).
  double closure_sample_weight() const {
    for (const Item& it : items_)
      if (it.kind == Trigger::closure_sample) return it.step;
    return 0.0;
  }
  // Moves the trigger that is due to its next time. Times are k * step + first (no accumulation).
  void advance() {
    Item& it = items_[next_];
    ++it.count;
    if (it.per_cycle > 0 && it.count % it.per_cycle == 0) redraw(it);
    it.time = it.count < it.limit ? it.first + (static_cast<double>(it.count) + it.jitter) * it.step
                                  : std::numeric_limits<double>::infinity();
    pick();
  }

 private:
  struct Item {
    Trigger kind;
    double first, step, time;
    long long count, limit;  // a trigger fires `limit` times, then never again
    long long per_cycle = 0;  // > 0: the times are offset by jitter x step, drawn every per_cycle
    double jitter = 0;
  };
  void add(Trigger kind, double first, double step, long long limit = std::numeric_limits<long long>::max()) {
    items_.push_back(Item{kind, first, step, first, 0, limit});
  }
  void redraw(Item& it) {
    it.jitter = std::uniform_real_distribution<double>(0.0, 1.0)(jitter_rng_);
    it.time = it.first + (static_cast<double>(it.count) + it.jitter) * it.step;
  }
  void pick() {
    next_ = 0;
    for (std::size_t k = 1; k < items_.size(); ++k)
      if (items_[k].time < items_[next_].time) next_ = k;
    next_time_ = items_[next_].time;
  }
  std::vector<Item> items_;
  std::mt19937_64 jitter_rng_;  // the closure samples' offsets only: nothing else draws from it
  std::size_t next_ = 0;
  double next_time_ = std::numeric_limits<double>::infinity();
};

}  // namespace vgas::particles
