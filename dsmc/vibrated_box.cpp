#include "dsmc/vibrated_box.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/model/kinetic.hpp"
#include "core/model/piston.hpp"
#include "core/run/profile_grid.hpp"
#include "core/run/stopping_rule.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/cell_columns.hpp"

namespace vgas::dsmc {

namespace {

// At most this many times steps_per_period steps per cycle: a gas collapsing to T -> 0 onto a wall
// (point disks have no hard core, docs/physics.md §6) drives the Enskog collision frequency up without
// bound; beyond the cap the run goes on with a message instead of stalling [choice].
constexpr int max_steps_factor = 100;
constexpr int rebuild_every_cycle_until = 10;  // cycles; then every `rebuild_interval` cycles
constexpr int rebuild_interval = 10;

int simulated_count(const Scene& s) {
  const double n = std::round(settings(s).sim_per_real * s.disk_count());
  if (n > 5e7)
    throw InputError(s.source_file, "dsmc.sim_per_real",
                     fmt::format("gives {:.3g} simulated disks; allowed: sim_per_real * N <= 5e7", n));
  return simulated_disks(settings(s), s.disk_count());
}

int fine_bins(double height, double d) {
  return static_cast<int>(std::clamp(std::ceil(height / (d / 16.0)), 64.0, 20000.0));
}

}  // namespace

VibratedBox::VibratedBox(const Scene& scene, const RunControl& control, Progress& progress)
    : scene_(scene),
      settings_(settings(scene)),
      control_(control),
      progress_(progress),
      real_disks_(scene.disk_count()),
      weight_(static_cast<double>(scene.disk_count()) / simulated_count(scene)),
      diameter_(scene.grains.diameter),
      radius_(0.5 * scene.grains.diameter),
      mass_(scene.grains.mass),
      width_(scene.box.width),
      z_lid_(scene.lid_height()),
      period_(scene.period()),
      g_(scene.gravity_g()),
      columns_(cell_columns(scene).count),
      streamer_(scene_),
      rng_(scene.run.seed),
      histogram_(-0.5 * scene.piston.stroke + 0.5 * scene.grains.diameter, scene.lid_height() - 0.5 * scene.grains.diameter,
                 fine_bins(scene.lid_height() + 0.5 * scene.piston.stroke - scene.grains.diameter, scene.grains.diameter)),
      measurements_(scene_, weight_) {
  knobs_.cell_per_mfp = settings_.cell_per_mfp;
  knobs_.min_per_cell = settings_.min_per_cell;
  knobs_.columns = columns_;
  knobs_.diameter = diameter_;
  knobs_.mass = mass_;
  knobs_.weight = weight_;
  knobs_.width = width_;
  knobs_.gravity = g_;
  p_.resize(simulated_count(scene), scene.rotation.has_value());
  // T_bed's phases (core/run/profile_grid.hpp: dsmc_bed_grid): the centres of its phase bins, as times
  // after a cycle's start, so that each (z, phase) bin's mean velocity is the mean flow at one phase.
  const int phases = dsmc_bed_grid.phase_bins;
  bed_phases_ = phases;
  const double lowest = piston_lowest_time(scene.piston_motion());
  for (int k = 0; k < phases; ++k) {
    double offset = std::fmod(lowest + (k + 0.5) * period_ / phases, period_);
    if (offset < 0) offset += period_;
    stops_.push_back({offset, true, -1});
  }
  // The closure windows' boundaries (phase k / phase_windows): steps end on them too, so that each
  // window holds the collisions of whole steps. One that falls on a T_bed phase (within round-off)
  // shares its stop; one on the cycle's start is taken at the end of the cycle before.
  if (scene.measure.closure) {
    closure_times_.emplace(scene, period_);
    closure_ = measurements_.closure();
    const double same = 1e-9 * period_;
    for (int k = 0; k < closure_times_->windows(); ++k) {
      const double offset = closure_times_->boundary_offset(k);
      if (offset < same || offset > period_ - same) {
        end_window_ = k;
        continue;
      }
      auto shared = std::find_if(stops_.begin(), stops_.end(), [&](const Stop& s) { return std::abs(s.offset - offset) < same; });
      if (shared != stops_.end()) shared->window = k;
      else stops_.push_back({offset, false, k});
    }
  }
  std::sort(stops_.begin(), stops_.end(), [](const Stop& a, const Stop& b) { return a.offset < b.offset; });
  if (scene.tc)
    result_.messages["tc"] = "[tc] ignored: the TC model is an event-driven remedy for inelastic collapse, which "
                             "the DSMC collision step cannot produce";
}

void VibratedBox::place_initial_disks() {
  const double zp = piston_position(scene_.piston_motion(), 0.0) + radius_;
  const double top = z_lid_ - radius_;
  double hi = top;
  if (scene_.initial.region == InitialSpec::Region::bed)
    hi = std::min(top, zp + 2.0 * std::max(scene_.bed_height(), diameter_));
  const double V = scene_.piston_speed();
  const double speed = scene_.initial.speed ? *scene_.initial.speed : (V > 0 ? 0.5 * V : 0.1);
  for (std::size_t i = 0; i < p_.size(); ++i) {
    p_.x[i] = rng_.uniform() * width_;
    p_.z[i] = zp + rng_.uniform() * (hi - zp);
    p_.vx[i] = speed * rng_.normal();
    p_.vz[i] = speed * rng_.normal();
  }
  // Zero total x-momentum, as at the particle level: pair collisions and smooth walls conserve it
  // in the periodic box, so a drift drawn at the start would ride along for the whole run.
  double mean_vx = 0;
  for (double v : p_.vx) mean_vx += v / static_cast<double>(p_.size());
  for (double& v : p_.vx) v -= mean_vx;
  if (p_.has_spin()) {
    const double q = scene_.rotation->inertia;
    const double spin_scale = speed / (std::sqrt(q) * radius_);  // equipartition with translation
    for (double& w : p_.spin) w = spin_scale * rng_.normal();
  }
}

void VibratedBox::sample_histogram() {
  for (std::size_t i = 0; i < p_.size(); ++i) histogram_.add(p_.z[i], p_.vx[i] * p_.vx[i] + p_.vz[i] * p_.vz[i]);
  histogram_.close_sample(streamer_.lowest_centre(t_));
}

void VibratedBox::plan_grid() {
  grid_.emplace(plan_row_edges(histogram_, knobs_), columns_, width_, diameter_, false);
  cell_density_.assign(grid_->cells(), 0.0);
  const double tau = shortest_collision_time(histogram_, grid_->edges(), knobs_);
  histogram_rate_ = std::isfinite(tau) && tau > 0 ? 1.0 / tau : 0.0;
  histogram_.clear();
  ++rebuilds_;
}

VibratedBox::TimeStep VibratedBox::next_time_step(double remaining) {
  // Time step (docs/dsmc.md, "Time step"): at most dt_per_collision over the collision rate per disk
  // the fastest cell expects from the last step's state (before the first step, the profile's
  // Enskog estimate), at most period / steps_per_period, and at least 1 / max_steps_factor of that;
  // `remaining` (the time to the next stop: T_bed's next fixed phase or the cycle's end) is tiled
  // with equal steps no longer than this, so that steps end on the stops.
  const double longest = period_ / settings_.steps_per_period;
  double dt = longest;
  const double rate = expected_rate_ > 0 ? expected_rate_ : histogram_rate_;
  if (rate > 0) dt = std::min(dt, settings_.dt_per_collision / rate);
  if (dt < longest / max_steps_factor) {
    dt = longest / max_steps_factor;
    if (measuring_) ++steps_cap_hits_;
  }
  const double left = std::ceil(remaining / dt - 1e-9);
  if (measuring_) rule_collisions_ += rate * remaining / std::max(left, 1.0), ++rule_steps_;
  if (left <= 1) return {remaining, true};
  return {remaining / left, false};
}

void VibratedBox::update_cell_density() {
  // Real density per cell: weight x simulated count / open area, the open height of the rows the
  // piston sweeps being what lies above the lowest possible centre (at least a tenth of the row,
  // so that a sliver does not fake a huge density) [choice].
  const double low = streamer_.lowest_centre(t_);
  const int cols = grid_->columns(), rows = grid_->rows();
  const double cw = grid_->column_width();
  int first = 0;  // the row the piston is in
  while (first + 1 < rows && grid_->row_hi(first) <= low) ++first;
  for (int k = first; k < rows; ++k) {
    const double lo = grid_->row_lo(k), hi = grid_->row_hi(k);
    const double a = (hi - std::max(lo, low)) * cw;
    for (int c = k * cols; c < (k + 1) * cols; ++c) cell_density_[c] = weight_ * occ_.count[c] / a;
  }
  for (int k = 0; k < first; ++k)
    for (int c = k * cols; c < (k + 1) * cols; ++c) cell_density_[c] = 0.0;  // under the piston
  // A row the piston leaves less than half open is pooled with the row above for its density, so
  // that a sliver does not fake a huge density (and a huge majorant for its neighbours) [choice].
  const double open = grid_->row_hi(first) - std::max(grid_->row_lo(first), low);
  if (first + 1 < rows && open < 0.5 * (grid_->row_hi(first) - grid_->row_lo(first))) {
    const double h = grid_->row_hi(first + 1) - grid_->row_lo(first + 1) + open;
    for (int q = 0; q < cols; ++q) {
      const int a = first * cols + q, b = (first + 1) * cols + q;
      const double n = weight_ * (occ_.count[a] + occ_.count[b]) / (h * cw);
      cell_density_[a] = cell_density_[b] = n;
    }
  }
}

double VibratedBox::stored_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * mass_ * (p_.vx[i] * p_.vx[i] + p_.vz[i] * p_.vz[i]) + mass_ * g_ * p_.z[i];
  if (p_.has_spin()) {
    const double I = scene_.rotation->inertia * mass_ * radius_ * radius_;
    for (double w : p_.spin) e += 0.5 * I * w * w;
  }
  return e;
}

double VibratedBox::momentum_z() const {
  double s = 0;
  for (double v : p_.vz) s += mass_ * v;
  return s;
}

void VibratedBox::record_time_series() {
  double kx = 0, kz = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) kx += mass_ * p_.vx[i] * p_.vx[i], kz += mass_ * p_.vz[i] * p_.vz[i];
  const double n = static_cast<double>(p_.size());
  auto& ts = result_.time_series;
  ts.t.push_back(t_);
  ts.value["T_total"].push_back(0.5 * (kx + kz) / n);
  ts.value["T_x"].push_back(kx / n);
  ts.value["T_z"].push_back(kz / n);
  ts.value["E"].push_back(weight_ * stored_energy());
}

Snapshot VibratedBox::snapshot_now() const {
  Snapshot s;
  s.time = t_;
  s.phase = scene_.piston_phase(t_);
  s.piston_z = piston_position(scene_.piston_motion(), t_);
  s.x = p_.x;
  s.z = p_.z;
  return s;
}

template <bool Gravity, bool Spin>
void VibratedBox::stream_with_closure_samples(CycleCounts& cycle) {
  const double end = t_ + dt_;
  double t = t_;
  // A sample at a step's start reads the state after that step's collisions; one at its end, the next
  // step's start.
  for (; closure_times_->next_sample() < end; closure_times_->advance()) {
    const double ts = closure_times_->next_sample();
    if (ts > t) {
      streamer_.stream<Gravity, Spin>(p_, t, ts - t, cycle.totals, cycle.checks, closure_);
      t = ts;
    }
    if (measuring_)
      measurements_.closure_sample(p_, closure_times_->sample_weight(), piston_position(scene_.piston_motion(), ts),
                                   piston_velocity(scene_.piston_motion(), ts));
  }
  if (end > t) streamer_.stream<Gravity, Spin>(p_, t, end - t, cycle.totals, cycle.checks, closure_);
}

template <bool Gravity, class Law, bool Spin>
void VibratedBox::step(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, bool bed_sample) {
  if (closure_) [[unlikely]] stream_with_closure_samples<Gravity, Spin>(cycle);
  else streamer_.stream<Gravity, Spin>(p_, t_, dt_, cycle.totals, cycle.checks);
  t_ += dt_;
  const VelocitySums v = sorter_.sort<Spin>(p_, *grid_, occ_);
  cycle.totals.kinetic_integral += 0.5 * mass_ * (v.vx2 + v.vz2) * dt_;
  // T_bed from the same state as T_total's integral, so that T_total - T_bed is the mean flow's
  // energy: after the collisions the bed holds less energy by the step's loss (~2% of T_total at
  // the default scene; docs/physics.md §3.4).
  if (bed_sample) measurements_.sample_bed(p_, scene_.piston_phase(t_), period_ / double(bed_phases_));
  update_cell_density();
  if (closure_) [[unlikely]]
    collider.set_closure(closure_->open() ? closure_ : nullptr, piston_position(scene_.piston_motion(), t_),
                         piston_velocity(scene_.piston_motion(), t_));
  CollisionTally tally;
  collider.collide(p_, *grid_, occ_, cell_density_, dt_, rng_, tally);
  expected_rate_ = tally.expected_peak_rate;
  if (measuring_) shortest_step_ = std::min(shortest_step_, dt_), longest_step_ = std::max(longest_step_, dt_);
  cycle.totals.loss_disks += tally.dissipated;
  collisions_.candidates += tally.candidates, collisions_.collisions += tally.collisions;
  collisions_.violations += tally.violations;
  if (measuring_) {
    measured_collisions_.candidates += tally.candidates, measured_collisions_.collisions += tally.collisions;
    measured_collisions_.violations += tally.violations, measured_collisions_.band_cells += tally.band_cells;
    ++measured_steps_;
    int occupied = 0, densest = -1;
    for (int c = 0; c < static_cast<int>(occ_.count.size()); ++c) {
      occupied += occ_.count[c] > 0;
      const auto& weighted = collider.weighted_density();
      if (occ_.count[c] >= settings_.min_per_cell && (densest < 0 || weighted[c] > weighted[densest])) densest = c;
    }
    occupied_cells_sum_ += occupied;
    // The check on the time-step rule (docs/dsmc.md): what the disks of the densest cell (by the
    // weighted density chi sees, not the contact layer a wall collects) did this step.
    if (densest >= 0)
      densest_cell_collisions_ += collider.cell_collisions()[densest] / static_cast<double>(occ_.count[densest]),
          ++densest_cell_steps_;
    max_collisions_per_disk_step_ =
        std::max(max_collisions_per_disk_step_, 2.0 * tally.collisions / static_cast<double>(p_.size()));
  }
  ++steps_;
}

template <bool Gravity, class Law, bool Spin>
Result VibratedBox::run_with(const Law& law) {
  const RoughParams rough{scene_.rotation ? scene_.rotation->tangential : -1.0,
                          scene_.rotation ? scene_.rotation->inertia : 0.5, radius_};
  EnskogCollider<Law, Spin> collider(diameter_, mass_, law, rough);
  collider.set_rate_min_count(settings_.min_per_cell);

  const int transient = scene_.run.transient;
  const StoppingRule rule(scene_, control_, wall_start_);
  progress_.set_total(transient + rule.target_cycles(), "cycles");
  const int snapshot_count = scene_.measure.snapshots ? scene_.measure.snapshots->count : 0;
  const int snapshot_spacing = std::max(1, scene_.run.cycles / std::max(snapshot_count, 1));
  const int movie_frames = scene_.measure.movie_frames;
  next_series_ = 0;

  int cycle = 0;
  bool stopped = false;
  while (!stopped) {
    measuring_ = cycle >= transient;
    collider.set_stress(measuring_ ? measurements_.collisional_stress() : nullptr);
    const int measured = cycle - transient;
    const bool snapshot_cycle = measuring_ && snapshot_count > 0 && measured % snapshot_spacing == snapshot_spacing / 2 &&
                                static_cast<int>(result_.snapshots.size()) < snapshot_count;
    bool snapshot_taken = false;
    CycleCounts counts;
    const double e0 = stored_energy(), p0 = momentum_z();
    const double cycle_start = cycle * period_, cycle_end = (cycle + 1) * period_;
    const int samples = scene_.measure.profiles ? 100 : 30;
    const double sample_every = period_ / samples;
    double time_since_sample = 0;
    // Steps end on the stops (T_bed's fixed phases, the closure windows' boundaries) and on the cycle's end.
    std::size_t next_stop = 0;
    for (bool last = false; !last;) {
      // A phase the cycle starts on (a waveform whose lowest point puts one there) is sampled before
      // the first step, after the last one's collisions.
      while (next_stop < stops_.size() && cycle_start + stops_[next_stop].offset <= t_) {
        if (measuring_ && stops_[next_stop].bed) measurements_.sample_bed(p_, scene_.piston_phase(t_), period_ / double(bed_phases_));
        ++next_stop;
      }
      const bool inner = next_stop < stops_.size();
      const double stop = inner ? cycle_start + stops_[next_stop].offset : cycle_end;
      const TimeStep next = next_time_step(stop - t_);
      dt_ = next.dt;
      last = next.last && !inner;
      step<Gravity, Law, Spin>(collider, counts, measuring_ && next.last && inner && stops_[next_stop].bed);
      if (next.last) {
        t_ = stop;  // remove the round-off of the summed steps
        // A window's boundary, after the step's collisions: they belong to the window it closes.
        const int window = inner ? stops_[next_stop].window : end_window_;
        if (window >= 0) measurements_.closure_boundary(p_, window, measuring_);
        if (inner) ++next_stop;
      }
      time_since_sample += dt_;
      if (time_since_sample >= (1.0 - 1e-9) * sample_every || last) {
        sample_histogram();
        if (measuring_) measurements_.sample_profiles(p_, scene_.piston_phase(t_), time_since_sample);
        time_since_sample = 0;
      }
      if (scene_.measure.time_series && t_ >= next_series_) {
        record_time_series();
        while (next_series_ <= t_) next_series_ += scene_.measure.time_series->interval;
      }
      if (snapshot_cycle && !snapshot_taken) {
        double gap = std::abs(scene_.piston_phase(t_) - scene_.measure.snapshots->phase);
        gap = std::min(gap, 1.0 - gap);
        if (gap <= 0.5 * dt_ / period_ + 1e-12) result_.snapshots.push_back(snapshot_now()), snapshot_taken = true;
      }
      // Movie frames at the step nearest each frame's time (several per step if the steps are coarser).
      while (static_cast<int>(result_.movie.size()) < movie_frames &&
             t_ >= scene_.movie_frame_time(static_cast<int>(result_.movie.size())) - 0.5 * dt_)
        result_.movie.push_back(snapshot_now());
      if ((steps_ & 255) == 0) {
        if (const auto why = rule.interruption()) {
          result_.messages["stopped"] = fmt::format("{} at t = {:.6g} s (cycle {})", *why, t_, cycle);
          stopped = true;
          break;
        }
      }
    }
    if (stopped) {
      result_.complete = false;
      break;
    }
    counts.totals.energy_change = stored_energy() - e0;
    counts.totals.momentum_change = momentum_z() - p0;
    counts.totals.duration = period_;
    rides_ += counts.checks.rides;
    outside_ = std::max(outside_, counts.checks.outside);
    if (measuring_) {
      ++cycles_measured_;
      measurements_.add_cycle(counts.totals);
      if (scene_.measure.clustering) measurements_.sample_clustering(p_);
      measurements_.next_profile_batch();  // a whole cycle ended (the accumulator groups them)
    }
    ++cycle;
    progress_.advance_to(cycle);
    if (cycle <= rebuild_every_cycle_until || cycle % rebuild_interval == 0) plan_grid();
    const auto observable = [&](const std::string& name) { return measurements_.observable(name); };
    if (rule.cycles_done(cycle - transient, observable, result_)) stopped = true;
  }
  result_.diagnostics["cycles_completed"] = cycle;
  result_.diagnostics["measured_cycles"] = std::max(0, cycle - transient);
  finish(result_);
  rule.state_targeted_errors(result_);
  return result_;
}

Result VibratedBox::run() {
  wall_start_ = std::chrono::steady_clock::now();
  result_.level = "dsmc";
  result_.scene = scene_;
  place_initial_disks();
  sample_histogram();
  plan_grid();
  const bool spin = scene_.rotation.has_value();
  const bool gravity = g_ > 0;
  auto go = [&](const auto& law) -> Result {
    using Law = std::decay_t<decltype(law)>;
    if (gravity) return spin ? run_with<true, Law, true>(law) : run_with<true, Law, false>(law);
    return spin ? run_with<false, Law, true>(law) : run_with<false, Law, false>(law);
  };
  return std::visit(go, BuiltinLaws::to_variant(scene_.restitution));
}

void VibratedBox::finish(Result& out) {
  measurements_.fill(out);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  auto& dg = out.diagnostics;
  const double ms = static_cast<double>(std::max<long long>(measured_steps_, 1));
  dg["steps"] = static_cast<double>(steps_);
  const double measured_cycles = std::max(1, cycles_measured_);
  dg["steps_per_cycle"] = measured_steps_ / measured_cycles;  // mean over the measured cycles
  dg["time_step"] = dt_;
  dg["time_step_min"] = measured_steps_ > 0 ? shortest_step_ : dt_;
  dg["time_step_max"] = measured_steps_ > 0 ? longest_step_ : dt_;
  // The time-step rule (docs/dsmc.md): the expected collision rate per disk of the fastest cell it
  // follows (1/s) at the end, that rate times the step over the measured steps, and, counted apart
  // from the rule, the collisions per disk per step in each step's densest cell (with at least
  // min_per_cell disks).
  dg["peak_collision_rate"] = expected_rate_ > 0 ? expected_rate_ : histogram_rate_;
  dg["dt_over_collision_time"] = rule_steps_ > 0 ? rule_collisions_ / static_cast<double>(rule_steps_) : 0.0;
  dg["densest_cell_collisions_per_disk_per_step"] =
      densest_cell_steps_ > 0 ? densest_cell_collisions_ / static_cast<double>(densest_cell_steps_) : 0.0;
  dg["steps_cap_hits"] = steps_cap_hits_;
  dg["collisions"] = static_cast<double>(collisions_.collisions);
  dg["candidates"] = static_cast<double>(collisions_.candidates);
  dg["collisions_per_step"] = measured_collisions_.collisions / ms;
  dg["candidates_per_step"] = measured_collisions_.candidates / ms;
  dg["collisions_per_disk_per_step"] = 2.0 * measured_collisions_.collisions / ms / static_cast<double>(p_.size());
  dg["max_collisions_per_disk_per_step"] = max_collisions_per_disk_step_;
  dg["acceptance"] = measured_collisions_.candidates > 0
                         ? static_cast<double>(measured_collisions_.collisions) / measured_collisions_.candidates
                         : 0.0;
  dg["majorant_refreshes"] = static_cast<double>(steps_);  // (chi n)_max and w_max: every step, every cell
  dg["majorant_violations"] = static_cast<double>(collisions_.violations);
  // The share of the cell steps whose candidates were drawn by partner bands (dsmc/enskog_collider.hpp).
  dg["band_cell_share"] = occupied_cells_sum_ > 0 ? measured_collisions_.band_cells / occupied_cells_sum_ : 0.0;
  dg["mean_cells"] = occupied_cells_sum_ / ms;  // occupied cells per step
  dg["cells"] = grid_->cells();
  dg["cell_rows"] = grid_->rows();
  dg["cell_columns"] = grid_->columns();
  dg["grid_rebuilds"] = static_cast<double>(rebuilds_);
  dg["sim_disks"] = static_cast<double>(p_.size());
  dg["disks"] = real_disks_;
  dg["weight"] = weight_;
  // The bed's horizontal centre-of-mass velocity (m/s): zero from the start and kept by smooth
  // walls and pair collisions; rough walls change it.
  double sum_vx = 0;
  for (double v : p_.vx) sum_vx += v;
  dg["centre_of_mass_vx"] = p_.size() > 0 ? sum_vx / static_cast<double>(p_.size()) : 0.0;
  dg["wall_rides"] = static_cast<double>(rides_);
  dg["max_outside_over_d"] = outside_ / diameter_;
  dg["simulated_time"] = t_;
  dg["particle_steps_per_wall_s"] = wall > 0 ? steps_ * static_cast<double>(p_.size()) / wall : 0.0;
  dg["collisions_per_wall_s"] = wall > 0 ? collisions_.collisions / wall : 0.0;
  if (steps_cap_hits_ > 0)
    out.messages["time_step"] = fmt::format("{} measured steps at the shortest allowed, period / ({} x steps_per_period): "
                                            "dsmc.dt_per_collision over the fastest cell's expected collision rate was shorter (a "
                                            "collapsing, overpacked layer?)", steps_cap_hits_, max_steps_factor);
  // Invariant (docs/architecture.md, "Errors"): nobody outside the box.
  const walls::Band band = streamer_.centre_band(t_);
  const double low = band.lo - 1e-9 * diameter_, high = band.hi + 1e-9 * diameter_;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.z[i] < low || p_.z[i] > high || p_.x[i] < 0 || p_.x[i] >= width_)
      throw RuntimeFailure(fmt::format("dsmc: disk {} outside the box at t = {:.9g} s: x = {:.9g}, z = {:.9g} "
                                       "(allowed z in [{:.9g}, {:.9g}])", i, t_, p_.x[i], p_.z[i], low, high));
  out.cost.wall_s = wall;
  out.cost.steps = steps_;
  out.cost.events = collisions_.collisions;
  progress_.finish();
}

}  // namespace vgas::dsmc
