#pragma once
// The run's timed operations, written once for both counting levels (docs/architecture.md, "Run
// schedule"): triggers built from the scene (HOOMD-style: only what the scene asks for is
// scheduled), each at times first + k x step (no accumulation of round-off). The schedule says
// WHEN; each level says HOW it meets a time: the particle engine exactly, between two events; DSMC
// by ending a step on it or by reading its streamed state there (docs/dsmc.md, "Run schedule").
//  - cycle_end: t = k period.
//  - bed_sample: T_bed's internal grid (core/run/profile_grid.hpp), `bed_samples_per_cycle` times
//    per cycle at the centres of its phase bins, (k + 1/2) period / 16 from the piston's lowest
//    phase, the same with and without profiles: T_bed is one estimator whatever else is asked
//    (docs/validation/2026-12-24-tbed-phases.md). Always scheduled.
//  - profile_sample: the asked-for profiles only, `profile_samples_per_cycle` times per cycle at the
//    centres of as many phase bins; never on a bed sample (half a profile spacing apart).
//  - series_sample: t = k measure.time_series.interval.
//  - phase_sample: once per cycle at the snapshot phase (phase 0 without snapshots): the snapshots,
//    by SnapshotCadence, and the clustering measure.
//  - movie_frame: the frames of the one cycle after the transient (Scene::movie_frame_time).
//  - closure_boundary: phase k / windows (window k % windows starts); closure_sample: `samples` per
//    window and cycle, offset by a fraction of their spacing drawn anew each cycle from a stream of
//    their own, so that their time integrals over a window are unbiased.
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <random>
#include <vector>

#include "core/scene/scene.hpp"

namespace vgas {

enum class Trigger : std::uint8_t {
  cycle_end,
  bed_sample,
  profile_sample,
  series_sample,
  phase_sample,
  movie_frame,
  closure_boundary,
  closure_sample
};

// A set of trigger kinds: the ones a schedule holds.
class TriggerSet {
 public:
  TriggerSet(std::initializer_list<Trigger> kinds) {
    for (Trigger k : kinds) bits_ |= bit(k);
  }
  static TriggerSet all() { return TriggerSet(~0u); }
  bool has(Trigger k) const { return (bits_ & bit(k)) != 0; }

 private:
  explicit TriggerSet(unsigned bits) : bits_(bits) {}
  static unsigned bit(Trigger k) { return 1u << static_cast<unsigned>(k); }
  unsigned bits_ = 0;
};

// Samples at the centres of `per_cycle` equal bins of the piston's phase, first + k x spacing; each
// stands for `spacing` seconds.
struct PhaseCentres {
  int per_cycle;
  double first, spacing;
};

class RunSchedule {
 public:
  static constexpr int profile_samples_per_cycle = 64;
  static constexpr int bed_samples_per_cycle = 16;
  static PhaseCentres bed_samples(const Scene& s);
  static PhaseCentres profile_samples(const Scene& s);  // scheduled only with [measure] profiles

  // The triggers of `kinds` that the scene asks for. Due times less than `tie` apart count as one:
  // the trigger added first is due first, in this order: closure boundary (so that a window that
  // ends on a cycle's end is complete before the cycle closes), closure sample, cycle end, T_bed
  // sample, profile sample, time series, phase sample, movie frame. The particle engine meets exact
  // times (tie 0); DSMC takes 1e-9 period, the round-off of its summed steps.
  explicit RunSchedule(const Scene& s, TriggerSet kinds = TriggerSet::all(), double tie = 0.0);

  struct Due {
    Trigger kind;
    long long index;  // the how-many-th of its trigger (from 0): a closure window is index % windows
    double time;
  };
  double next_time() const { return next_time_; }
  Due next() const {
    const Item& it = items_[next_];
    return Due{it.kind, it.count, it.time};
  }
  // The next time of one kind (infinity when it is not scheduled or is over).
  double next_time_of(Trigger kind) const;
  // The seconds a closure sample stands for (its spacing; 0 without closure samples).
  double closure_sample_weight() const { return closure_spacing_; }
  // Moves the trigger that is due to its next time.
  void advance();

 private:
  struct Item {
    Trigger kind;
    double first, step, time;
    long long count, limit;   // fires `limit` times, then never again
    long long per_cycle = 0;  // > 0: the times are offset by jitter x step, drawn every per_cycle
    double jitter = 0;
  };
  void add(Item it);
  void place(Item& it);   // the time of it.count, or infinity past the limit
  void redraw(Item& it);
  void pick();

  TriggerSet kinds_;
  double tie_;
  std::vector<Item> items_;
  std::mt19937_64 jitter_rng_;  // the closure samples' offsets only: nothing else draws from it
  double closure_spacing_ = 0;
  std::size_t next_ = 0;
  double next_time_ = std::numeric_limits<double>::infinity();
};

// Where the snapshots go: `count` spread evenly over the run's `cycles` measured cycles, snapshot j
// in measured cycle floor((j + 1/2) cycles / count) (the middle of its share; with count dividing
// cycles, cycle j spacing + spacing / 2).
class SnapshotCadence {
 public:
  SnapshotCadence(int count, int cycles) : count_(count), cycles_(cycles) {}
  int count() const { return count_; }
  int cycle_of(int j) const { return static_cast<int>((2LL * j + 1) * cycles_ / (2LL * count_)); }
  // At a phase sample in measured cycle `measured` (from 0) with `taken` snapshots so far. A
  // threshold, not an equality: where the phase sample and a cycle's end fall on one time their
  // order can flip from one cycle to the next (1 ulp), so `measured` may step by 2 between samples.
  bool due(int measured, int taken) const { return taken < count_ && measured >= cycle_of(taken); }

 private:
  int count_, cycles_;
};

}  // namespace vgas
