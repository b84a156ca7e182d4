#include "dsmc/vibrated_box.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/model/kinetic.hpp"
#include "core/model/piston.hpp"
#include "core/run/profile_grid.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/cell_columns.hpp"

namespace vgas::dsmc {

namespace {

constexpr int rebuild_every_cycle_until = 10;  // cycles; then every `rebuild_interval` cycles
constexpr int rebuild_interval = 10;
// The cell planner's time-averaged profile: sampled after the step that completes each 1/30 of a
// period and at each cycle's end, at phases that drift from cycle to cycle [choice]. On T_bed's 16
// fixed phases it aliased the piston's stroke in the bins the piston sweeps (the 5 Hz bed: P -7%,
// T_bed -2.6%, 5 seeds; docs/validation/2026-12-24-run-schedule.md).
constexpr int planner_samples_per_cycle = 30;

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
      same_(1e-9 * period_),
      stops_(scene, {Trigger::cycle_end, Trigger::bed_sample, Trigger::closure_boundary}, same_),
      reads_(scene, {Trigger::profile_sample, Trigger::series_sample, Trigger::phase_sample, Trigger::movie_frame}, same_),
      closure_samples_(scene, {Trigger::closure_sample}, same_),
      bed_weight_(RunSchedule::bed_samples(scene).spacing),
      profile_weight_(RunSchedule::profile_samples(scene).spacing),
      columns_(cell_columns(scene).count),
      streamer_(scene_),
      rng_(scene.run.seed),
      histogram_(-0.5 * scene.piston.stroke + 0.5 * scene.grains.diameter, scene.lid_height() - 0.5 * scene.grains.diameter,
                 fine_bins(scene.lid_height() + 0.5 * scene.piston.stroke - scene.grains.diameter, scene.grains.diameter)),
      measurements_(scene_, weight_),
      samples_(scene_, weight_),
      time_step_(settings_, period_) {
  knobs_.cell_per_mfp = settings_.cell_per_mfp;
  knobs_.min_per_cell = settings_.min_per_cell;
  knobs_.columns = columns_;
  knobs_.diameter = diameter_;
  knobs_.mass = mass_;
  knobs_.weight = weight_;
  knobs_.width = width_;
  knobs_.gravity = g_;
  p_.resize(simulated_count(scene), scene.rotation.has_value());
  closure_ = measurements_.closure();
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

void VibratedBox::feed_planner(bool cycle_ends) {
  since_planner_sample_ += dt_;
  if (cycle_ends || since_planner_sample_ >= (1.0 - 1e-9) * period_ / planner_samples_per_cycle) {
    sample_histogram();
    since_planner_sample_ = 0;
  }
}

void VibratedBox::plan_grid() {
  grid_.emplace(plan_row_edges(histogram_, knobs_), columns_, width_, diameter_, false);
  cell_density_.assign(grid_->cells(), 0.0);
  const double tau = shortest_collision_time(histogram_, grid_->edges(), knobs_);
  time_step_.set_profile_rate(std::isfinite(tau) && tau > 0 ? 1.0 / tau : 0.0);
  histogram_.clear();
  ++counters_.rebuilds;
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
  const double spin_inertia = scene_.rotation ? scene_.rotation->inertia * mass_ * radius_ * radius_ : 0.0;
  return dsmc::stored_energy(p_, mass_, g_, spin_inertia);
}

double VibratedBox::momentum_z() const {
  double s = 0;
  for (double v : p_.vz) s += mass_ * v;
  return s;
}

template <bool Gravity, class Law, bool Spin>
Result VibratedBox::run_with(const Law& law) {
  const RoughParams rough{scene_.rotation ? scene_.rotation->tangential : -1.0,
                          scene_.rotation ? scene_.rotation->inertia : 0.5, radius_};
  EnskogCollider<Law, Spin> collider(diameter_, mass_, law, rough);
  collider.set_rate_min_count(settings_.min_per_cell);
  RunCycles cycles(scene_, control_, clock_.wall_start, progress_);
  CycleCounts cycle;
  begin_cycle(collider, cycle, cycles.measuring());
  // Step to the next stop; meet it (several within round-off together) after its step's collisions.
  for (bool complete = false; !complete;) {
    if (stops_.next_time() <= t_ + same_) {
      complete = meet_stop(collider, cycle, cycles);
      continue;
    }
    const double stop = stops_.next_time();
    const TimeStepRule::TimeStep next = time_step_.next(stop - t_, cycles.measuring());
    dt_ = next.dt;
    const bool bed = next.last && stops_.next_time_of(Trigger::bed_sample) <= stop + same_;
    step<Gravity, Law, Spin>(collider, cycle, cycles, next.last ? stop : t_ + dt_, bed);
    feed_planner(next.last && stops_.next_time_of(Trigger::cycle_end) <= stop + same_);
    if ((counters_.steps & 255) == 0)
      if (const auto why = cycles.interruption(t_)) {
        result_.messages["stopped"] = *why;
        result_.complete = false;
        break;
      }
  }
  finish(result_);
  cycles.finish(result_);
  return result_;
}

template <class Law, bool Spin>
void VibratedBox::begin_cycle(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, bool measuring) {
  cycle = CycleCounts{};
  cycle.start_energy = stored_energy(), cycle.start_momentum = momentum_z();
  collider.set_stress(measuring ? measurements_.collisional_stress() : nullptr);
}

template <class Law, bool Spin>
bool VibratedBox::meet_stop(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, RunCycles& cycles) {
  const RunSchedule::Due due = stops_.next();
  stops_.advance();
  switch (due.kind) {
    // T_bed was sampled in the step that ended here (after its streaming, before its collisions).
    case Trigger::bed_sample: break;
    // After the step's collisions: they belong to the window the boundary closes.
    case Trigger::closure_boundary:
      measurements_.closure_boundary(p_, static_cast<int>(due.index % scene_.measure.closure->phase_bins), cycles.measuring());
      break;
    case Trigger::cycle_end: return end_cycle(collider, cycle, cycles);
    default: break;
  }
  return false;
}

template <class Law, bool Spin>
bool VibratedBox::end_cycle(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, RunCycles& cycles) {
  cycle.totals.energy_change = stored_energy() - cycle.start_energy;
  cycle.totals.momentum_change = momentum_z() - cycle.start_momentum;
  cycle.totals.duration = period_;
  counters_.add_cycle(cycle.checks);
  if (cycles.measuring()) {
    ++counters_.measured_cycles;
    measurements_.add_cycle(cycle.totals);
    measurements_.next_profile_batch();  // a whole cycle ended (the accumulator groups them)
  }
  const auto observable = [&](const std::string& name) { return measurements_.observable(name); };
  const bool complete = cycles.end_cycle(observable, result_);
  const int done = cycles.completed();
  if (done <= rebuild_every_cycle_until || done % rebuild_interval == 0) plan_grid();
  begin_cycle(collider, cycle, cycles.measuring());
  return complete;
}

template <bool Gravity, class Law, bool Spin>
void VibratedBox::step(EnskogCollider<Law, Spin>& collider, CycleCounts& cycle, const RunCycles& cycles, double end,
                       bool bed_sample) {
  const bool measuring = cycles.measuring();
  read_until<Gravity, Spin>(end, cycles);
  stream<Gravity, Spin>(cycle, measuring);
  t_ = end;
  const VelocitySums v = sorter_.sort<Spin>(p_, *grid_, occ_);
  cycle.totals.kinetic_integral += 0.5 * mass_ * (v.vx2 + v.vz2) * dt_;
  // T_bed from the same state as T_total's integral, so that T_total - T_bed is the mean flow's
  // energy: after the collisions the bed holds less energy by the step's loss (~2% of T_total at
  // the default scene; docs/physics.md §3.4). The profiles' samples are all reads.
  if (bed_sample && measuring) measurements_.sample_bed(p_, scene_.piston_phase(t_), bed_weight_);
  update_cell_density();
  if (closure_) [[unlikely]]
    collider.set_closure(closure_->open() ? closure_ : nullptr, piston_position(scene_.piston_motion(), t_),
                         piston_velocity(scene_.piston_motion(), t_));
  CollisionTally tally;
  collider.collide(p_, *grid_, occ_, cell_density_, dt_, rng_, tally);
  time_step_.set_step_rate(tally.expected_peak_rate);
  cycle.totals.loss_disks += tally.dissipated;
  count_step(collider, tally, measuring);
}

template <class Law, bool Spin>
void VibratedBox::count_step(const EnskogCollider<Law, Spin>& collider, const CollisionTally& tally, bool measuring) {
  if (measuring) {
    int occupied = 0, densest = -1;
    const auto& weighted = collider.weighted_density();
    for (int c = 0; c < static_cast<int>(occ_.count.size()); ++c) {
      occupied += occ_.count[c] > 0;
      if (occ_.count[c] >= settings_.min_per_cell && (densest < 0 || weighted[c] > weighted[densest])) densest = c;
    }
    const double densest_per_disk =
        densest >= 0 ? collider.cell_collisions()[densest] / static_cast<double>(occ_.count[densest]) : -1.0;
    counters_.add_measured_step(tally, dt_, static_cast<double>(p_.size()), occupied, densest_per_disk);
  }
  counters_.add_step(tally);
}

template <bool Gravity, bool Spin>
void VibratedBox::stream(CycleCounts& cycle, bool measuring) {
  if (!closure_) [[likely]] {
    streamer_.stream<Gravity, Spin>(p_, t_, dt_, cycle.totals, cycle.checks);
    return;
  }
  const double end = t_ + dt_;
  double t = t_;
  // A sample at a step's start reads the state after that step's collisions; one at its end, the next
  // step's start.
  for (; closure_samples_.next_time() < end; closure_samples_.advance()) {
    const double ts = closure_samples_.next_time();
    if (ts > t) {
      streamer_.stream<Gravity, Spin>(p_, t, ts - t, cycle.totals, cycle.checks, closure_);
      t = ts;
    }
    if (measuring)
      measurements_.closure_sample(p_, closure_samples_.closure_sample_weight(), piston_position(scene_.piston_motion(), ts),
                                   piston_velocity(scene_.piston_motion(), ts));
  }
  if (end > t) streamer_.stream<Gravity, Spin>(p_, t, end - t, cycle.totals, cycle.checks, closure_);
}

template <bool Gravity, bool Spin>
void VibratedBox::read_until(double end, const RunCycles& cycles) {
  for (; reads_.next_time() < end; reads_.advance()) {
    const RunSchedule::Due due = reads_.next();
    // Profiles and the phase sample are kept only once measuring: no streamed copy in the transient.
    const bool measured_only = due.kind == Trigger::profile_sample || due.kind == Trigger::phase_sample;
    if (measured_only && !cycles.measuring()) continue;
    read(due, state_at<Gravity, Spin>(due.time), cycles);
  }
}

template <bool Gravity, bool Spin>
const ParticleArrays& VibratedBox::state_at(double t) {
  if (t <= t_) return p_;
  // From the step's start every time, so that no read depends on another (their round-off included).
  look_ = p_;  // the vectors keep their capacity: no allocation after the first
  CycleTotals uncounted;
  StreamChecks unchecked;
  streamer_.stream<Gravity, Spin>(look_, t_, t - t_, uncounted, unchecked);
  return look_;
}

void VibratedBox::read(const RunSchedule::Due& due, const ParticleArrays& at, const RunCycles& cycles) {
  switch (due.kind) {
    case Trigger::profile_sample:
      if (cycles.measuring()) measurements_.sample_profiles(at, scene_.piston_phase(due.time), profile_weight_);
      break;
    case Trigger::series_sample: samples_.series(at, due.time); break;
    case Trigger::phase_sample:
      if (cycles.measuring()) {
        samples_.phase(at, due.time, cycles.measured());
        if (scene_.measure.clustering) measurements_.sample_clustering(at);
      }
      break;
    case Trigger::movie_frame: samples_.movie_frame(at, due.time); break;
    default: break;
  }
}

Result VibratedBox::run() {
  clock_.start();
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
  samples_.finish(out);
  const double wall = clock_.wall_s();
  auto& dg = out.diagnostics;
  const double disks = static_cast<double>(p_.size());
  counters_.write(dg, dt_, disks, diameter_);
  time_step_.write(dg, out.messages);
  dg["cells"] = grid_->cells();
  dg["cell_rows"] = grid_->rows();
  dg["cell_columns"] = grid_->columns();
  dg["sim_disks"] = disks;
  dg["disks"] = real_disks_;
  dg["weight"] = weight_;
  // The bed's horizontal centre-of-mass velocity (m/s): zero from the start and kept by smooth
  // walls and pair collisions; rough walls change it.
  double sum_vx = 0;
  for (double v : p_.vx) sum_vx += v;
  dg["centre_of_mass_vx"] = p_.size() > 0 ? sum_vx / disks : 0.0;
  dg["simulated_time"] = t_;
  dg["particle_steps_per_wall_s"] = wall > 0 ? counters_.steps * disks / wall : 0.0;
  dg["collisions_per_wall_s"] = wall > 0 ? counters_.all.collisions / wall : 0.0;
  // Invariant (docs/architecture.md, "Errors"): nobody outside the box.
  const walls::Band band = streamer_.centre_band(t_);
  const double low = band.lo - 1e-9 * diameter_, high = band.hi + 1e-9 * diameter_;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.z[i] < low || p_.z[i] > high || p_.x[i] < 0 || p_.x[i] >= width_)
      throw RuntimeFailure(fmt::format("dsmc: disk {} outside the box at t = {:.9g} s: x = {:.9g}, z = {:.9g} "
                                       "(allowed z in [{:.9g}, {:.9g}])", i, t_, p_.x[i], p_.z[i], low, high));
  out.cost.wall_s = wall;
  out.cost.steps = counters_.steps;
  out.cost.events = counters_.all.collisions;
  progress_.finish();
}

}  // namespace vgas::dsmc
