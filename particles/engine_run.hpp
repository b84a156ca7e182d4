#pragma once
// The engine's run loop, measurements and end-of-run checks (included by engine.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include <ctime>

#include "core/stopping_rule.hpp"

namespace vgas::particles {

// CPU time of the calling thread (s).
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

template <class E>
Result Engine<E>::run() {
  wall_start_ = std::chrono::steady_clock::now();
  cpu_start_ = thread_cpu_seconds();
  result_.level = "particles";
  result_.scene = scene_;

  // ---- the start ----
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
  sums_t_ = 0;
  resync_sums();
  cycle_start_energy_ = stored_energy();
  cycle_start_momentum_ = total_z_momentum();

  // ---- measurement operations from [measure] ----
  const double z_lo = -0.5 * scene_.piston.stroke;
  if (scene_.measure.profiles) {
    user_profiles_ = true;
    profiles_.emplace(z_lo, z_lid_, scene_.measure.profiles->bins, L_, mass_, scene_.measure.profiles->phase_bins);
  } else {
    // T_bed needs a z grid even when no profiles are asked: a coarse internal one [choice].
    profiles_.emplace(z_lo, z_lid_, 30, L_, mass_, 0);
  }

  const int transient = scene_.run.transient;
  const StoppingRule rule(scene_, control_, wall_start_);
  progress_.set_total(transient + rule.target_cycles(), "cycles");
  const int snapshot_count = scene_.measure.snapshots ? scene_.measure.snapshots->count : 0;

  int cycle = 0;  // cycles completed
  while (!stopped_) {
    // ---- the inner loop: disk events until the next timed operation ----
    const double t_op = schedule_.next_time();
    while (tree_.top_time() < t_op && !stopped_) {
      process_next();
      if ((events_ & 0xFFFF) == 0) [[unlikely]] {
        if (const auto why = rule.interruption()) stop(fmt::format("{} at t = {:.6g} s (cycle {})", *why, now_, cycle));
        // All events (bookkeeping included) are bounded too, so no loop of any kind can hang a run.
        if (static_cast<double>(events_ - cycle_start_events_) > 20.0 * scene_.run.max_events_per_disk_cycle * N_ + 1e7)
          stop(fmt::format("Zeno guard: {} events (collisions and bookkeeping) in cycle {} at t = {:.6g} s, over 20 x "
                           "run.max_events_per_disk_cycle x N; no single disk broke the collision bound",
                           events_ - cycle_start_events_, cycle, now_));
      }
    }
    if (stopped_) break;
    now_ = t_op;
    const Trigger kind = schedule_.next_kind();
    schedule_.advance();
    const bool measuring = cycle >= transient;
    switch (kind) {
      case Trigger::cycle_end: {
        advance_sums(now_);
        const double e = stored_energy(), p = total_z_momentum();
        cycle_.energy_change = e - cycle_start_energy_;
        cycle_.momentum_change = p - cycle_start_momentum_;
        cycle_.duration = period_;
        cycle_start_energy_ = e, cycle_start_momentum_ = p;
        resync_sums();  // remove the round-off drift of the running sums once per cycle
        if (measuring) {
          ledger_.add(cycle_);
          for (std::size_t k = 0; k < cluster_contrast_cycle_.size(); ++k) {
            cluster_contrast_.add(cluster_contrast_cycle_[k]);
            cluster_quarter_.add(cluster_quarter_cycle_[k]);
          }
          profiles_->next_batch();
        }
        cluster_contrast_cycle_.clear();
        cluster_quarter_cycle_.clear();
        cycle_ = CycleTotals{};
        guard_.new_cycle();
        cycle_start_events_ = events_;
        ++cycle;
        progress_.advance_to(cycle);
        // A normal end: complete stays true.
        const auto target = [&] {
          return ledger_.observable(scene_.run.rel_error_of, LedgerBox{L_, N_, mass_, flight_.g});
        };
        if (rule.cycles_done(cycle - transient, target, result_)) stopped_ = true;
        break;
      }
      case Trigger::profile_sample:
        if (measuring) sample_profiles(now_);
        break;
      case Trigger::series_sample: sample_series(now_); break;
      case Trigger::phase_sample:
        if (measuring) {
          const int measured = cycle - transient;
          if (snapshot_count > 0) {
            // Snapshots spread evenly over the measured cycles. A threshold, not an equality: when the
            // phase sample and the cycle end fall on the same time, their order can flip from one cycle
            // to the next (1 ulp), so `measured` may step by 2 between phase samples.
            const int spacing = std::max(1, scene_.run.cycles / snapshot_count);
            const int taken = static_cast<int>(result_.snapshots.size());
            // The schedule puts snapshots at the asked phase; report it as asked (piston_phase(t) of an
            // exact multiple of the period can round to 1 - 1e-16).
            if (taken < snapshot_count && measured >= spacing / 2 + taken * spacing)
              take_snapshot(now_, scene_.measure.snapshots->phase, result_.snapshots);
          }
          if (scene_.measure.clustering) sample_clustering(now_);
        }
        break;
      case Trigger::movie_frame:  // frame k at phase k / frames, as scheduled (exact times)
        take_snapshot(now_, static_cast<double>(result_.movie.size()) / scene_.measure.movie_frames, result_.movie);
        break;
    }
  }
  result_.diagnostics["cycles_completed"] = cycle;
  result_.diagnostics["measured_cycles"] = std::max(0, cycle - transient);
  return finish();
}

template <class E>
void Engine<E>::sample_profiles(double t) {
  const double weight = period_ / (user_profiles_ ? RunSchedule::profile_samples_per_cycle
                                                  : RunSchedule::bed_samples_per_cycle);
  const double phase = scene_.piston_phase(t);
  for (const Disk& a : disk_) profiles_->add(z_at(a, t), a.vx, vz_at(a, t), weight, phase);
  profiles_->add_time(weight, phase);
}

template <class E>
void Engine<E>::sample_series(double t) {
  double kx = 0, kz = 0, energy = 0, rot = 0;
  for (int i = 0; i < N_; ++i) {
    const Disk& a = disk_[i];
    const double vz = vz_at(a, t);
    kx += mass_ * a.vx * a.vx;
    kz += mass_ * vz * vz;
    if constexpr (Flight::has_gravity) energy += mass_ * flight_.g * z_at(a, t);
    if constexpr (kRough) rot += 0.5 * mass_ * rough_.q * radius_ * radius_ * spin_[i] * spin_[i];
  }
  energy += 0.5 * (kx + kz) + rot;
  auto& ts = result_.time_series;
  ts.t.push_back(t);
  ts.value["T_total"].push_back(0.5 * (kx + kz) / N_);
  ts.value["T_x"].push_back(kx / N_);
  ts.value["T_z"].push_back(kz / N_);
  ts.value["E"].push_back(energy);
  if constexpr (kRough) ts.value["T_rot"].push_back(rot / N_);
}

template <class E>
void Engine<E>::take_snapshot(double t, double phase, std::vector<Snapshot>& into) {
  Snapshot s;
  s.time = t;
  s.phase = phase;
  s.piston_z = piston_z(t);
  for (const Disk& a : disk_) {
    double x = std::fmod(x_at(a, t), L_);
    if (x < 0) x += L_;
    s.x.push_back(x);
    s.z.push_back(z_at(a, t));
  }
  into.push_back(std::move(s));
}

template <class E>
void Engine<E>::sample_clustering(double t) {
  std::vector<double> x(N_);
  for (int i = 0; i < N_; ++i) x[i] = x_at(disk_[i], t);
  // Columns about five diameters wide [choice, docs/particles.md].
  const int columns = std::max(4, static_cast<int>(L_ / (5.0 * d_)));
  const Clustering c = clustering_measure(x, L_, columns);
  cluster_contrast_cycle_.push_back(c.contrast);
  cluster_quarter_cycle_.push_back(c.densest_quarter_fraction);
}

template <class E>
void Engine<E>::check_invariants(Result& out) {
  // Everybody inside the box and no overlap, with all disks brought to the same time.
  double worst_overlap = 0, worst_outside = 0;
  const double zp = piston_z(now_);
  const int nc = grid_.columns();
  for (int i = 0; i < N_; ++i) {
    const Disk& a = disk_[i];
    const double x = x_at(a, now_), z = z_at(a, now_);
    worst_outside = std::max({worst_outside, (zp + radius_ - z) / d_, (z - (z_lid_ - radius_)) / d_});
    // Each disk inside its own cell (cells) or its own shell (lists), on which the pair search relies.
    if constexpr (kLists) {
      const double s = lists_.shell();
      worst_outside = std::max({worst_outside, (std::abs(x - anchor_[i].x) - s) / d_ - 1e-9,
                                (std::abs(z - anchor_[i].z) - s) / d_ - 1e-9});
    } else {
      worst_outside = std::max({worst_outside, (grid_.column_left(a.column) - x) / d_ - 1e-9,
                                (x - grid_.column_left(a.column + 1)) / d_ - 1e-9});
    }
    for (int r = std::max(0, a.row - 1); r <= std::min(grid_.rows() - 1, a.row + 1); ++r)
      for (int c = a.column - 1; c <= a.column + 1; ++c) {
        const int cc = (c + nc) % nc;
        for (int j = grid_.first(grid_.cell(cc, r)); j >= 0; j = grid_.next(j)) {
          if (j <= i) continue;
          double rx = x - x_at(disk_[j], now_);
          rx -= L_ * std::round(rx / L_);
          const double rz = z - z_at(disk_[j], now_);
          const double dist = std::sqrt(rx * rx + rz * rz);
          worst_overlap = std::max(worst_overlap, (d_ - dist) / d_);
        }
      }
  }
  max_overlap_ = std::max(max_overlap_, worst_overlap);
  out.diagnostics["max_overlap_over_d"] = max_overlap_;
  out.diagnostics["max_outside_over_d"] = std::max(worst_outside, 0.0);
  if (max_overlap_ > 1e-9 || worst_outside > 1e-9)
    throw RuntimeFailure(fmt::format(
        "particles: invariant broken at t = {:.9g} s: largest overlap {:.3g} d (ever seen), largest excursion "
        "outside the box {:.3g} d (allowed: 1e-9 d)",
        now_, max_overlap_, worst_outside));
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
  Result& out = result_;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const double cpu = thread_cpu_seconds() - cpu_start_;
  check_invariants(out);
  ledger_.fill(out, LedgerBox{L_, N_, mass_, flight_.g}, scene_.run.batches);
  if (ledger_.cycles() > 0) {
    profiles_->next_batch();  // a run that stopped within a block of cycles keeps its last samples
    out.observables[obs::T_bed] = profiles_->bed_temperature();
    if (user_profiles_) out.profiles = profiles_->result();
  }
  if (cluster_contrast_.size() > 0) {
    out.observables["clustering_contrast"] = cluster_contrast_.mean();
    out.observables["densest_quarter_fraction"] = cluster_quarter_.mean();
  }
  const long long collisions = pair_events_ + piston_events_ + lid_events_;
  auto& dg = out.diagnostics;
  dg["events"] = static_cast<double>(events_);
  dg["events_pair"] = static_cast<double>(pair_events_);
  dg["events_piston"] = static_cast<double>(piston_events_);
  dg["events_lid"] = static_cast<double>(lid_events_);
  // With lists the "crossings" are shell exits (list rebuilds).
  dg["events_cell_crossing"] = kLists ? 0.0 : static_cast<double>(crossing_events_);
  if constexpr (kLists) {
    dg["events_list_rebuild"] = static_cast<double>(crossing_events_);
    dg["list_shell_over_d"] = lists_.shell() / d_;
  }
  dg["neighbour_lists"] = kLists ? 1.0 : 0.0;
  dg["events_recheck"] = static_cast<double>(recheck_events_);
  dg["events_stale"] = static_cast<double>(stale_events_);
  dg["collisions"] = static_cast<double>(collisions);
  dg["tc_activations"] = static_cast<double>(tc_activations_);
  dg["piston_floor_rebounds"] = static_cast<double>(floor_activations_);
  dg["piston_floor_speed"] = wall_floor_speed_;
  dg["events_per_wall_s"] = wall > 0 ? events_ / wall : 0.0;
  dg["collisions_per_wall_s"] = wall > 0 ? collisions / wall : 0.0;
  // On a shared machine the thread's CPU time is the fair measure of the engine's speed.
  dg["cpu_s"] = cpu;
  dg["events_per_cpu_s"] = cpu > 0 ? events_ / cpu : 0.0;
  dg["collisions_per_cpu_s"] = cpu > 0 ? collisions / cpu : 0.0;
  dg["bytes_per_disk"] = static_cast<double>(bytes_per_disk());
  dg["disks"] = N_;
  dg["simulated_time"] = now_;
  dg["grid_columns"] = grid_.columns();
  dg["grid_rows"] = grid_.rows();
  dg["piston_rows"] = piston_rows_;
  out.cost.wall_s = wall;
  out.cost.events = events_;
  out.cost.steps = 0;
  progress_.finish();
  return out;
}

}  // namespace vgas::particles
