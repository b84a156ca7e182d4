#include "hydro/cycle_solve.hpp"

#include "hydro/level.hpp"
#include "hydro/model_error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/run/balance.hpp"
#include "core/run/stopping_rule.hpp"
#include "core/scene/errors.hpp"
#include "hydro/cycle_integrator.hpp"
#include "hydro/cycle_profiles.hpp"
#include "hydro/knudsen.hpp"
#include "hydro/periodic_state.hpp"
#include "hydro/settings.hpp"

namespace vgas::hydro {

double phase_zero_time(const Scene& scene) {
  return piston_lowest_time(scene.piston_motion());  // the waveform's phase convention
}

namespace {

// [choice] After the stopping rule said stop, the measured cycle may still run for max(0.5 s, 5% of
// the run up to the stop): its averages are the Result's (a small grid measures its cycle in
// milliseconds), while one cycle of a large grid can take longer than the whole wall-time limit
// (20000 cells: ~13 s). Past the grace the integrator throws IntegrationInterrupted and solve()
// keeps the steady fields, flagged; a run then ends within ~max(1 s, 10%) of its limit.
double grace_after(std::chrono::steady_clock::time_point first_stop, std::chrono::steady_clock::time_point run_start) {
  return std::max(0.5, 0.05 * std::chrono::duration<double>(first_stop - run_start).count());
}

// The averages of one cycle (per box: power in W; forces per width).
struct CycleAverages {
  double P, piston_force, lid_rate, lid_impulse, T_bed, T_total;
  double injected, lost_piston, lost_lid, lost_bulk;
  double losses() const { return lost_piston + lost_lid + lost_bulk; }
};

CycleAverages cycle_averages(const CycleTotals& c, double L, double tau, double M_total) {
  const auto& I = c.integral;
  CycleAverages a;
  a.P = (I[rate::lid_force] + c.lid_impulse) / tau;
  a.piston_force = (I[rate::piston_force] + c.piston_impulse) / tau;
  a.lid_rate = L * I[rate::lid_collisions] / tau;
  // N_c from the kinetic rate at the wall, Delta I from P = N_c Delta I / L.
  a.lid_impulse = a.lid_rate > 0 ? a.P * L / a.lid_rate : 0.0;
  a.T_bed = I[rate::thermal_energy] / tau / M_total;
  a.T_total = a.T_bed + I[rate::flow_energy] / tau / M_total;
  a.injected = L * (I[rate::piston_work] + c.piston_impulse_work) / tau;
  a.lost_piston = L * I[rate::piston_loss] / tau;
  a.lost_lid = L * I[rate::lid_loss] / tau;
  a.lost_bulk = L * I[rate::bulk_loss] / tau;
  return a;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t j = std::upper_bound(x.begin(), x.end(), at) - x.begin();
  return y[j - 1] + (at - x[j - 1]) / (x[j] - x[j - 1]) * (y[j] - y[j - 1]);
}

// The starting state on the model's grid (the steady solver may have regridded), at rest; or the
// periodic state of the neighbouring scene, its velocities scaled to this piston speed V and its
// temperatures by (V / V_previous)^2 (the exact scaling at g = 0, constant r; a guess otherwise:
// scaling by the two steady solutions' mean temperatures was measured worse at n = 3.5 and 6).
std::vector<double> initial_state(const CycleModel& model, const MassGrid& grid, const CycleStart& start, double V) {
  const int K = model.cells();
  const auto& prev = start.previous_periodic;
  if (prev.size() == std::size_t(model.size()) + 1 && prev.back() > 0 && V > 0) {
    const double ratio = V / prev.back(), log_T_shift = 2.0 * std::log(ratio);
    std::vector<double> y(prev.begin(), prev.end() - 1);
    for (int i = 0; i <= K; ++i) y[model.u_index(i)] *= ratio;
    for (int j = 0; j < K; ++j) y[model.theta_index(j)] += log_T_shift;
    return y;
  }
  if (start.s.size() < 2 || start.z.size() != start.s.size() || start.T.size() != start.s.size())
    throw RuntimeFailure("hydro (cycle-resolved): the starting state is incomplete");
  std::vector<double> z(K + 1), T(K);
  for (int i = 0; i <= K; ++i) z[i] = interpolate(start.s, start.z, grid.s[i]);
  for (int j = 0; j < K; ++j) T[j] = interpolate(start.s, start.T, 0.5 * (grid.s[j] + grid.s[j + 1]));
  return model.state_from(z, std::vector<double>(K + 1, 0.0), T);
}

// The measured period after the periodic state: one cycle (two after a period doubling), sampled at
// regular phases for the profiles and z_cm(phase); with the previous period's totals for the error.
struct MeasuredPeriod {
  int cycles = 1;
  CycleTotals totals, previous;
  double energy_change = 0, momentum_change = 0;  // over the period, per width
  std::vector<double> times;                      // the sample times
  std::unique_ptr<CycleProfiles> profiles;
};

MeasuredPeriod measure_period(const Scene& scene, const CycleModel& model, CycleIntegrator& integrator,
                              const PeriodicStats& stats, double t0, std::vector<double>& S, WallContact& contact) {
  MeasuredPeriod out;
  const double tau = scene.period(), m = scene.grains.mass;
  out.cycles = stats.period_doubling ? 2 : 1;
  const int bins = scene.measure.profiles ? scene.measure.profiles->bins : 60;
  const int phase_bins = scene.measure.profiles ? scene.measure.profiles->phase_bins : 0;
  const int samples = std::max(64, 8 * phase_bins);
  out.profiles = std::make_unique<CycleProfiles>(model, -0.5 * scene.piston.stroke, scene.lid_height(), bins, phase_bins);
  auto momentum = [&](const std::vector<double>& y) {
    double p = 0;
    for (int i = 0; i <= model.cells(); ++i) p += m * model.node_mass()[i] * y[model.u_index(i)];
    return p;
  };
  const double energy_start = model.energy(S.data()), momentum_start = momentum(S);
  for (int k = 0; k < out.cycles; ++k) {
    const double from = t0 + k * tau;
    std::vector<double> at(samples);
    for (int i = 0; i < samples; ++i) at[i] = from + (i + 0.5) * tau / samples;
    out.times.insert(out.times.end(), at.begin(), at.end());
    out.totals.add(integrator.advance(from, from + tau, S, contact, at, [&](double t, const double* y, WallContact) {
      out.profiles->add(y, scene.piston_phase(t));
    }));
  }
  out.energy_change = model.energy(S.data()) - energy_start;
  out.momentum_change = momentum(S) - momentum_start;
  out.previous = stats.last_cycle;
  if (out.cycles == 2) out.previous.add(stats.cycle_before_last);
  return out;
}

// The search for the periodic state: from the neighbour's state when one is given (30 cycles), then
// from the steady start, so a warm start never loses a state.
struct PeriodicSearch {
  PeriodicStats stats;
  std::vector<double> S;  // the state at phase 0 where the search ended
  WallContact contact{};
  bool warm = false;      // the state came from the neighbour's
  std::string warm_failure;
  int warm_cycles = 0;    // spent by a warm start that failed
};

PeriodicSearch find_periodic_state(const CycleModel& model, const MassGrid& grid, CycleIntegrator& integrator,
                                   const CycleStart& start, const PeriodicOptions& po, const StoppingRule& rule,
                                   double t0, double tau, double V) {
  PeriodicSearch out;
  out.warm = start.previous_periodic.size() == std::size_t(model.size()) + 1;
  out.S = initial_state(model, grid, start, V);
  // [choice] A warm start gets 30 cycles (where it helps it converges in 6-20); then the cold start.
  PeriodicOptions warm_po = po;
  warm_po.max_cycles = std::min(po.max_cycles, 30);
  PeriodicSolver periodic(model, integrator, t0, tau, out.warm ? warm_po : po);
  out.stats = periodic.solve(out.S, out.contact);
  if (out.warm && !out.stats.converged && !rule.interruption()) {
    // A neighbour's state can lie in another basin (measured at n = 6, 14-16 Hz, where the cold
    // start converges).
    out.warm_failure = fmt::format("warm start: {} cycles without a periodic state; then ", out.stats.cycles);
    const CycleTotals spent = out.stats.work;
    out.warm_cycles = out.stats.cycles;
    CycleStart cold = start;
    cold.previous_periodic.clear();
    out.S = initial_state(model, grid, cold, V);
    out.contact = WallContact{};
    PeriodicSolver cold_periodic(model, integrator, t0, tau, po);
    out.stats = cold_periodic.solve(out.S, out.contact);
    out.stats.work.add(spent);
    out.warm = false;
  }
  return out;
}

// The measured period runs even after the stopping rule said stop (its averages are the Result's),
// but within a grace from the first stop (grace_after).
std::function<std::optional<std::string>()> stop_after_grace(const StoppingRule& rule,
                                                             std::chrono::steady_clock::time_point run_start,
                                                             std::optional<std::chrono::steady_clock::time_point> first_stop) {
  return [&rule, run_start, first_stop]() mutable -> std::optional<std::string> {
    const auto now = std::chrono::steady_clock::now();
    if (!first_stop) {
      if (!rule.interruption()) return std::nullopt;
      first_stop = now;
    }
    const double grace = grace_after(*first_stop, run_start);
    if (std::chrono::duration<double>(now - *first_stop).count() <= grace) return std::nullopt;
    return fmt::format("{}, and the measured cycle did not end within a grace of {:.3g} s",
                       rule.interruption().value_or("stopped"), grace);
  };
}

// The measured period's averages for its balances (core/run/balance.hpp), without errors, and what
// it stored (the energy and z-momentum per width, end minus start, per second): the balances'
// identities are then the scheme's, their residuals the integration error.
PeriodAverages period_of(const CycleAverages& now, const MeasuredPeriod& period, double weight, double L, double span) {
  PeriodAverages a;
  a.piston_force.value = now.piston_force;
  a.pressure.value = now.P;
  a.weight_per_length = weight;
  a.injected.value = now.injected;
  a.dissipated.value = now.losses();
  a.stored_momentum_rate = period.momentum_change / span;
  a.stored_energy_rate = L * period.energy_change / span;
  return a;
}

// The larger of the two identities' residuals.
double integration_error(const PeriodAverages& a) {
  return std::max(std::abs(*momentum_balance(a).identity_residual), std::abs(*energy_balance(a).identity_residual));
}

// The stated error of each average: its change from the previous period (how periodic the state
// is), the integration error, or the tolerance the periodic state was asked for, whichever is
// largest. The last is not idle: the one-cycle map carries the integrator's noise, so two starts
// (cold, or warm along a scan's f) end on periodic states whose averages differ by up to 5e-5
// relative; without this floor 3 of 176 such pairs differed by more than 3 combined errors (up
// to 7). The discretisation error is measured apart, by refining (docs/hydro.md).
void set_averages(Result& r, const CycleAverages& now, const CycleAverages& before, double floor_rel) {
  auto est = [floor_rel](double a, double b) { return Estimate{a, std::max(std::abs(a - b), floor_rel * std::abs(a))}; };
  r.observables[obs::pressure] = est(now.P, before.P);
  r.observables[obs::piston_force] = est(now.piston_force, before.piston_force);
  r.observables[obs::lid_rate] = est(now.lid_rate, before.lid_rate);
  r.observables[obs::lid_impulse] = est(now.lid_impulse, before.lid_impulse);
  r.observables[obs::T_bed] = est(now.T_bed, before.T_bed);
  r.observables[obs::T_total] = est(now.T_total, before.T_total);
  r.power[power::injected] = est(now.injected, before.injected);
  r.power[power::piston] = est(now.lost_piston, before.lost_piston);
  r.power[power::lid] = est(now.lost_lid, before.lost_lid);
  r.power[power::disks] = est(now.lost_bulk, before.lost_bulk);
  r.power[power::dissipated] = est(now.losses(), before.losses());
}

void set_diagnostics(std::map<std::string, double>& d, const CycleAverages& now, double weight,
                     const PeriodicSearch& search, const MeasuredPeriod& period, double span, double M_total) {
  const PeriodicStats& stats = search.stats;
  const CycleTotals& c = period.totals;
  const auto& I = c.integral;
  d["lid_weight_share"] = weight > 0 ? now.P / weight : 0.0;
  d["periodic_residual"] = stats.residual;
  d["periodic_observable_change"] = stats.observable_change;
  d["period_doubling"] = stats.period_doubling ? 1.0 : 0.0;
  if (stats.two_cycle_change >= 0) d["two_cycle_observable_change"] = stats.two_cycle_change;
  d["cycles"] = stats.cycles + period.cycles + search.warm_cycles;
  if (search.warm_cycles) d["failed_warm_start_cycles"] = search.warm_cycles;
  d["steps_per_cycle"] = double(c.steps) / period.cycles;
  d["rhs_per_cycle"] = double(c.rhs_evaluations) / period.cycles;
  d["restarts_per_cycle"] = double(c.restarts) / period.cycles;
  d["piston_impacts"] = c.piston_impacts;
  d["lid_impacts"] = c.lid_impacts;
  d["missed_impacts"] = c.missed_impacts;
  d["piston_contact_fraction"] = I[rate::piston_contact] / span;
  d["lid_contact_fraction"] = I[rate::lid_contact] / span;
  d["z_cm"] = I[rate::mass_height] / span / M_total;
}

void set_messages(Result& r, const Scene& scene, const CycleModel& model, const PeriodicSearch& search,
                  const CycleStart& start) {
  const PeriodicStats& stats = search.stats;
  r.messages["model"] = model.anisotropic()
                           ? "cycle-resolved, anisotropic (T_z and T_x apart; moving piston, walls that push but never pull)"
                           : "cycle-resolved (moving piston, walls that push but never pull)";
  r.messages["model_error"] = measured_model_error(scene);
  r.messages["solver_path"] = search.warm_failure + stats.path;
  r.messages["initial_state"] = search.warm ? "the periodic state of the previous scene (scaled to this piston speed)" : start.from;
  if (stats.period_doubling)
    r.messages["period_doubling"] = fmt::format(
        "the state repeats every second cycle (observables change by {:.3g} over two cycles, {:.3g} over one); "
        "averages are over two cycles",
        stats.two_cycle_change, stats.observable_change);
  if (!stats.converged) {
    r.complete = false;
    r.messages["stopped"] = "the cycle-resolved problem reached no periodic state: " + stats.failure +
                            " (the averages are over the last cycle computed)";
  }
}

// The profiles (when the scene asks), the Knudsen number of the time-averaged one, z_cm(phase).
void set_profiles(Result& r, const Scene& scene, const MeasuredPeriod& period, double t0) {
  auto sets = period.profiles->result();
  const ProfileSet& mean = sets.front();
  const auto& Kn = mean.field.at("Kn");
  double max_kn = 0;
  for (double k : Kn)
    if (k > max_kn) max_kn = k;  // bins without gas are NaN
  r.diagnostics["max_knudsen"] = max_kn;
  r.messages["validity"] = knudsen_validity(mean.z, Kn) + " (time-averaged, n-weighted)";
  if (!scene.measure.profiles) return;
  r.profiles = std::move(sets);
  TimeSeries& ts = r.time_series;
  for (double t : period.times) ts.t.push_back(t - t0);
  ts.value["phase"] = period.profiles->sample_phases();
  ts.value["z_cm"] = period.profiles->centre_of_mass();
}

}  // namespace

Result solve_cycle_resolved(const Scene& scene, const RunControl& control, const CycleStart& start,
                            std::chrono::steady_clock::time_point run_start) {
  const auto clock_start = std::chrono::steady_clock::now();
  if (start.stopped_at &&
      std::chrono::duration<double>(clock_start - *start.stopped_at).count() > grace_after(*start.stopped_at, run_start))
    throw IntegrationInterrupted(fmt::format(
        "hydro (cycle-resolved): not started: {} in the steady solve that starts it",
        StoppingRule(scene, control, run_start).interruption().value_or("stopped")));
  const double m = scene.grains.mass, L = scene.box.width, tau = scene.period();
  const GranularGas gas(m, scene.grains.diameter, scene.restitution, settings(scene).sonine);
  const double M_total = double(scene.disk_count()) / L;
  const MassGrid grid = MassGrid::graded(settings(scene).cells, settings(scene).grading);
  // Both walls at rest in their own frames: the lid's loss and collision rate serve the piston too.
  const CycleModel model(gas, scene.piston_motion(), LidWall::for_scene(scene, gas), LidWall::for_scene(scene, gas),
                         grid, M_total, scene.lid_height(), scene.gravity_g(), ArtificialViscosity{},
                         settings(scene).closure_scale, anisotropic(scene), settings(scene).wall_temperature);
  const StoppingRule rule(scene, control, run_start);
  IntegratorOptions io;
  io.should_stop = [&rule]() { return rule.interruption(); };
  io.tolerance = settings(scene).time_tolerance;
  io.speed_scale = scene.piston_speed();
  io.height_scale = scene.lid_height() + 0.5 * scene.piston.stroke;
  CycleIntegrator integrator(model, io);

  PeriodicOptions po;
  po.tolerance = settings(scene).periodic_tolerance;
  po.should_stop = [&rule]() { return rule.interruption(); };
  const double t0 = phase_zero_time(scene);
  PeriodicSearch search = find_periodic_state(model, grid, integrator, start, po, rule, t0, tau, scene.piston_speed());

  integrator.set_should_stop(stop_after_grace(rule, run_start, start.stopped_at));
  const MeasuredPeriod period = measure_period(scene, model, integrator, search.stats, t0, search.S, search.contact);
  const double span = period.cycles * tau;

  Result r;
  r.level = level_name;
  r.scene = scene;
  const CycleAverages now = cycle_averages(period.totals, L, span, M_total),
                      before = cycle_averages(period.previous, L, span, M_total);
  // Over the periodic cycle in = out and F_p = P + N m g / L (the state repeats): the balances with
  // the averages' errors, their identities with what the period stored.
  const PeriodAverages unstated = period_of(now, period, weight_per_length(scene), L, span);
  set_averages(r, now, before, std::max(integration_error(unstated), po.tolerance));
  PeriodAverages measured = period_averages(r);
  measured.stored_momentum_rate = unstated.stored_momentum_rate;
  measured.stored_energy_rate = unstated.stored_energy_rate;
  write_balances(r.diagnostics, measured);
  set_diagnostics(r.diagnostics, now, measured.weight_per_length, search, period, span, M_total);
  r.diagnostics["cells"] = model.cells();
  r.diagnostics["table_clamped"] = double(gas.restitution().clamped());
  set_profiles(r, scene, period, t0);
  r.diagnostics["capped_density_evaluations"] = double(model.capped_evaluations());
  set_messages(r, scene, model, search, start);
  if (search.stats.converged) {
    r.warm_state = search.S;
    r.warm_state.push_back(scene.piston_speed());
  }
  r.cost.steps = search.stats.work.steps + period.totals.steps;
  r.cost.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return r;
}

}  // namespace vgas::hydro
