#include "core/run/run_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/piston.hpp"
#include "core/run/profile_grid.hpp"

namespace vgas {

namespace {
constexpr long long unlimited = std::numeric_limits<long long>::max();
}

// One T_bed sample per phase bin of either level's T_bed grid.
static_assert(particle_bed_grid.phase_bins == RunSchedule::bed_samples_per_cycle);
static_assert(dsmc_bed_grid.phase_bins == RunSchedule::bed_samples_per_cycle);

namespace {
// The centres of `per_cycle` phase bins from the piston's lowest phase, the first after t = 0.
PhaseCentres phase_centres(const Scene& s, int per_cycle) {
  const double spacing = s.period() / per_cycle;
  double offset = piston_lowest_phase(s.piston_motion()) * per_cycle + 0.5;
  offset -= std::floor(offset);
  return PhaseCentres{per_cycle, offset * spacing, spacing};
}
}  // namespace

PhaseCentres RunSchedule::bed_samples(const Scene& s) { return phase_centres(s, bed_samples_per_cycle); }
PhaseCentres RunSchedule::profile_samples(const Scene& s) { return phase_centres(s, profile_samples_per_cycle); }

RunSchedule::RunSchedule(const Scene& s, TriggerSet kinds, double tie)
    : kinds_(kinds), tie_(tie), jitter_rng_(s.run.seed ^ 0x636c6f73757265ULL) {
  const double tau = s.period();
  // Phase 0 = piston lowest, where the waveform says (core/model/piston.hpp).
  double phase0 = piston_lowest_phase(s.piston_motion());
  phase0 -= std::floor(phase0);
  if (s.measure.closure) {
    // First, so that a window boundary at a cycle's end is taken before the cycle closes (the
    // last window of a run is then complete).
    const int windows = s.measure.closure->phase_bins, samples = s.measure.closure->samples;
    add({Trigger::closure_boundary, phase0 * tau, tau / windows, 0, 0, unlimited});
    // The window's samples at a random offset, drawn anew each cycle: unbiased time integrals.
    Item sample{Trigger::closure_sample, phase0 * tau, tau / (windows * samples), 0, 0, unlimited};
    sample.per_cycle = static_cast<long long>(windows) * samples;
    if (kinds_.has(Trigger::closure_sample)) closure_spacing_ = sample.step;
    add(sample);
  }
  add({Trigger::cycle_end, tau, tau, 0, 0, unlimited});
  const PhaseCentres bed = bed_samples(s);
  add({Trigger::bed_sample, bed.first, bed.spacing, 0, 0, unlimited});
  if (s.measure.profiles) {
    const PhaseCentres profile = profile_samples(s);
    add({Trigger::profile_sample, profile.first, profile.spacing, 0, 0, unlimited});
  }
  if (s.measure.time_series) add({Trigger::series_sample, 0.0, s.measure.time_series->interval, 0, 0, unlimited});
  if (s.measure.snapshots || s.measure.clustering) {
    const double phase = s.measure.snapshots ? s.measure.snapshots->phase : 0.0;
    double offset = phase + piston_lowest_phase(s.piston_motion());
    offset -= std::floor(offset);
    add({Trigger::phase_sample, offset * tau, tau, 0, 0, unlimited});
  }
  if (const int frames = s.measure.movie_frames; frames > 0)
    add({Trigger::movie_frame, s.movie_frame_time(0), tau / frames, 0, 0, frames});
  pick();
}

void RunSchedule::add(Item it) {
  if (!kinds_.has(it.kind)) return;
  if (it.per_cycle > 0) it.jitter = std::uniform_real_distribution<double>(0.0, 1.0)(jitter_rng_);
  place(it);
  items_.push_back(it);
}

void RunSchedule::place(Item& it) {
  it.time = it.count < it.limit ? it.first + (static_cast<double>(it.count) + it.jitter) * it.step
                                : std::numeric_limits<double>::infinity();
}

void RunSchedule::advance() {
  Item& it = items_[next_];
  ++it.count;
  if (it.per_cycle > 0 && it.count % it.per_cycle == 0)
    it.jitter = std::uniform_real_distribution<double>(0.0, 1.0)(jitter_rng_);
  place(it);
  pick();
}

double RunSchedule::next_time_of(Trigger kind) const {
  double t = std::numeric_limits<double>::infinity();
  for (const Item& it : items_)
    if (it.kind == kind) t = std::min(t, it.time);
  return t;
}

void RunSchedule::pick() {
  next_ = 0;
  for (std::size_t k = 1; k < items_.size(); ++k)
    if (items_[k].time < items_[next_].time - tie_) next_ = k;
  next_time_ = items_.empty() ? std::numeric_limits<double>::infinity() : items_[next_].time;
}

}  // namespace vgas
