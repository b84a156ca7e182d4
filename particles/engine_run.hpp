#pragma once
// The engine's run loop and its end (included by engine.hpp): the start, the inner loop of disk
// events, the scheduled operations (core/run/run_schedule.hpp) handed to the samplers and the bookkeeping, and
// the end-of-run check and Result assembly (both compiled once: invariants.cpp, result_assembly.cpp).
#include <algorithm>
#include <string>

#include "core/run/run_cycles.hpp"
#include "particles/invariants.hpp"
#include "particles/result_assembly.hpp"

namespace vgas::particles {

template <class E>
Result Engine<E>::run() {
  clock_.start();
  result_.level = "particles";
  result_.scene = scene_;
  place_start();
  // The measurement operations from [measure] were created with the engine (samplers_).
  closure_ = samplers_.closure();
  RunCycles cycles(scene_, control_, clock_.wall_start, progress_);
  while (!stopped_) {
    // ---- the inner loop: disk events until the next timed operation ----
    const double t_op = schedule_.next_time();
    while (tree_.top_time() < t_op && !stopped_) {
      process_next();
      if ((counts_.events & 0xFFFF) == 0) [[unlikely]] poll(cycles);
    }
    if (stopped_) break;
    now_ = t_op;
    const RunSchedule::Due due = schedule_.next();
    schedule_.advance();
    meet(due, cycles);
  }
  Result r = finish();
  cycles.finish(r);
  return r;
}

template <class E>
void Engine<E>::place_start() {
  std::mt19937_64 rng(scene_.run.seed);
  const InitialDisks start = initial_disks(scene_, rng);
  disk_.resize(N_);
  plan_.assign(N_, Plan{});
  if constexpr (kRough) spin_ = start.spin;
  if constexpr (kTc) last_collision_.assign(N_, -inf);
  for (int i = 0; i < N_; ++i) {
    Disk& a = disk_[i];
    a = Disk{0.0, start.x[i], start.z[i], start.vx[i], start.vz[i], grid_.column_of(start.x[i]),
             grid_.row_of(start.z[i]), 0u};
    if constexpr (kLists) place_anchor(i, Here{a.x, a.z, a.vz});
    else grid_.insert(i, grid_.cell(a.column, a.row));
  }
  if constexpr (kLists)
    for (int i = 0; i < N_; ++i) gather(i, false);
  now_ = 0;
  for (int i = 0; i < N_; ++i) predict_full(i);
  book_.sums_t = 0;
  resync_sums();
  book_.start_energy = stored_energy();
  book_.start_momentum = total_z_momentum();
}

template <class E>
void Engine<E>::poll(const RunCycles& cycles) {
  if (const auto why = cycles.interruption(now_)) stop(*why);
  // All events (bookkeeping included) are bounded too, so no loop of any kind can hang a run.
  if (static_cast<double>(counts_.events - counts_.cycle_start_events) > 20.0 * scene_.run.max_events_per_disk_cycle * N_ + 1e7)
    stop(fmt::format("Zeno guard: {} events (collisions and bookkeeping) in cycle {} at t = {:.6g} s, over 20 x "
                     "run.max_events_per_disk_cycle x N; no single disk broke the collision bound",
                     counts_.events - counts_.cycle_start_events, cycles.completed(), now_));
}

template <class E>
void Engine<E>::meet(const RunSchedule::Due& due, RunCycles& cycles) {
  const bool measuring = cycles.measuring();
  switch (due.kind) {
    case Trigger::cycle_end: end_cycle(cycles); break;
    case Trigger::bed_sample:
    case Trigger::profile_sample:
      if (measuring) sample_profiles(now_, due.kind == Trigger::bed_sample);
      break;
    case Trigger::series_sample: samplers_.sample_series(disks_at(now_), spin_); break;
    case Trigger::phase_sample:
      if (measuring) samplers_.sample_phase(disks_at(now_), piston_z(now_), cycles.measured());
      break;
    case Trigger::movie_frame: samplers_.take_movie_frame(disks_at(now_), piston_z(now_)); break;
    case Trigger::closure_boundary:
      sample_closure_boundary(now_, static_cast<int>(due.index % scene_.measure.closure->phase_bins), measuring);
      break;
    case Trigger::closure_sample:
      if (measuring) sample_closure(now_);
      break;
  }
}

template <class E>
void Engine<E>::end_cycle(RunCycles& cycles) {
  const bool measuring = cycles.measuring();
  advance_sums(now_);
  book_.close_cycle(stored_energy(), total_z_momentum(), period_, measuring);
  resync_sums();  // remove the round-off drift of the running sums once per cycle
  samplers_.end_cycle(measuring);
  guard_.new_cycle();
  counts_.cycle_start_events = counts_.events;
  // A normal end: complete stays true.
  // Asked only for the targeted observables: T_bed's block sums cost nothing unless targeted.
  const auto observable = [&](const std::string& name) {
    if (name == obs::T_bed) return samplers_.bed_temperature();
    if (name == obs::clustering_contrast) return samplers_.clustering_contrast();
    return book_.ledger.observable(name, LedgerBox{L_, N_, mass_, flight_.g});
  };
  if (cycles.end_cycle(observable, result_)) stopped_ = true;
}

template <class E>
void Engine<E>::sample_profiles(double t, bool bed) {
  auto sample = bed ? samplers_.bed_sample(t) : samplers_.profile_sample(t);
  for (const Disk& a : disk_) sample.add(z_at(a, t), a.vx, vz_at(a, t));
  sample.close();
}

template <class E>
void Engine<E>::sample_closure_boundary(double t, int window, bool measuring) {
  closure_->begin_boundary(window, measuring);
  if (closure_->boundary_wanted())
    for (const Disk& a : disk_) closure_->boundary_disk(z_at(a, t), a.vx, vz_at(a, t));
  closure_->end_boundary();
}

template <class E>
void Engine<E>::sample_closure(double t) {
  if (!closure_->open()) return;
  closure_->begin_sample(schedule_.closure_sample_weight(), piston_z(t), piston().velocity(t));
  for (const Disk& a : disk_) closure_->sample_disk(z_at(a, t), a.vx, vz_at(a, t));
}

template <class E>
std::size_t Engine<E>::bytes_per_disk() const {
  std::size_t b = disk_.capacity() * sizeof(Disk) + plan_.capacity() * sizeof(Plan) + tree_.bytes() + grid_.bytes() +
                  guard_.bytes() + spin_.capacity() * sizeof(double) + last_collision_.capacity() * sizeof(double) +
                  lists_.bytes() + anchor_.capacity() * sizeof(Anchor) + mark_.capacity() * sizeof(std::uint64_t);
  return b / static_cast<std::size_t>(N_);
}

template <class E>
Result Engine<E>::finish() {
  const double wall = clock_.wall_s(), cpu = clock_.cpu_s();
  const EngineConstants c = constants();
  check_invariants(InvariantInput{.at = disks_at(now_),
                                  .disks = disk_,
                                  .grid = grid_,
                                  .anchors = anchor_,
                                  .shell = kLists ? lists_.shell() : 0.0,
                                  .lists = kLists,
                                  .piston_z = piston_z(now_),
                                  .c = c},
                   counts_.max_overlap, result_);
  const EngineFacts facts{.wall_s = wall,
                          .cpu_s = cpu,
                          .lists = kLists,
                          .shell = kLists ? lists_.shell() : 0.0,
                          .piston_floor_speed = piston().floor_speed,
                          .bytes_per_disk = bytes_per_disk(),
                          .simulated_time = now_,
                          .grid_columns = grid_.columns(),
                          .grid_rows = grid_.rows(),
                          .piston_rows = piston_rows_,
                          .batches = scene_.run.batches};
  assemble_result(result_, facts, c, counts_, book_.ledger, samplers_);
  progress_.finish();
  return std::move(result_);
}

}  // namespace vgas::particles
