#include "core/run/cycle_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <utility>

#include "core/run/balance.hpp"
#include "core/stats/correlated_error.hpp"
#include "core/stats/measurement_drift.hpp"

namespace vgas {

CycleTotals weighted(const CycleTotals& c, double W) {
  CycleTotals real;
  real.lid_impulse = W * c.lid_impulse;
  real.lid_hits = W * c.lid_hits;
  real.piston_impulse = W * c.piston_impulse;
  real.piston_work = W * c.piston_work;
  real.loss_disks = W * c.loss_disks;
  real.loss_lid = W * c.loss_lid;
  real.loss_piston = W * c.loss_piston;
  real.kinetic_integral = W * c.kinetic_integral;
  real.momentum_change = W * c.momentum_change;
  real.energy_change = W * c.energy_change;
  real.duration = c.duration;
  return real;
}

void CycleLedger::add(const CycleTotals& c) {
  lid_impulse_.add(c.lid_impulse);
  lid_hits_.add(c.lid_hits);
  piston_impulse_.add(c.piston_impulse);
  piston_work_.add(c.piston_work);
  loss_disks_.add(c.loss_disks);
  loss_lid_.add(c.loss_lid);
  loss_piston_.add(c.loss_piston);
  kinetic_integral_.add(c.kinetic_integral);
  momentum_change_.add(c.momentum_change);
  energy_change_.add(c.energy_change);
  duration_.add(c.duration);
}

Estimate CycleLedger::rate(const CycleSeries& total) const {
  return correlated_ratio(total.values(), duration_.values()).mean;
}

const std::vector<std::string>& CycleLedger::target_observables() {
  static const std::vector<std::string> names{obs::pressure, obs::lid_rate, obs::lid_impulse, obs::T_total,
                                              obs::piston_force};
  return names;
}

Estimate CycleLedger::observable(const std::string& name, const LedgerBox& box) const {
  if (cycles() == 0) return {};
  if (name == obs::pressure) return scaled(rate(lid_impulse_), 1.0 / box.width);
  if (name == obs::lid_rate) return rate(lid_hits_);
  if (name == obs::lid_impulse) {
    double hits = 0;
    for (double h : lid_hits_.values()) hits += h;
    return hits > 0 ? correlated_ratio(lid_impulse_.values(), lid_hits_.values()).mean : Estimate{};
  }
  if (name == obs::T_total) return scaled(rate(kinetic_integral_), 1.0 / box.disks);
  if (name == obs::piston_force) return scaled(rate(piston_impulse_), 1.0 / box.width);
  return {};
}

void CycleLedger::fill(Result& out, const LedgerBox& box, int batches) const {
  if (cycles() == 0) return;
  // P = sum of lid impulses / (time L); N_c = lid hits / time; dI = impulse / hits (left out
  // without hits); T_total; the piston's force per length (docs/physics.md §3).
  for (const std::string& name : target_observables()) {
    const Estimate e = observable(name, box);
    if (e.known() || name != obs::lid_impulse) out.observables[name] = e;
  }

  CycleSeries loss;
  for (std::size_t i = 0; i < cycles(); ++i)
    loss.add(loss_disks_.values()[i] + loss_lid_.values()[i] + loss_piston_.values()[i]);
  out.power[power::injected] = rate(piston_work_);
  out.power[power::disks] = rate(loss_disks_);
  out.power[power::lid] = rate(loss_lid_);
  out.power[power::piston] = rate(loss_piston_);
  out.power[power::dissipated] = rate(loss);

  fill_balances(out, box);
  auto& dg = out.diagnostics;
  // How many cycles P and T_total stay correlated (0.5: independent cycles); a run of fewer than
  // ~20 tau_int measured cycles has an uncertain error itself (Wolff 2004, Eq. 42).
  dg["P_tau_int_cycles"] = correlated_ratio(lid_impulse_.values(), duration_.values()).tau_int;
  dg["T_total_tau_int_cycles"] = correlated_ratio(kinetic_integral_.values(), duration_.values()).tau_int;
  fill_drift(out, batches);
}

// The period's balances (core/run/balance.hpp): the averages just filled, the weight, and what the
// measured cycles stored (the stored energy and the z-momentum, end minus start, per second).
void CycleLedger::fill_balances(Result& out, const LedgerBox& box) const {
  double total_time = 0, momentum = 0, energy = 0;
  for (std::size_t i = 0; i < cycles(); ++i) {
    total_time += duration_.values()[i];
    momentum += momentum_change_.values()[i];
    energy += energy_change_.values()[i];
  }
  PeriodAverages a;
  a.piston_force = out.observables[obs::piston_force];
  a.pressure = out.observables[obs::pressure];
  a.weight_per_length = weight_per_length(box.disks, box.mass, box.g, box.width);
  a.injected = out.power[power::injected];
  a.dissipated = out.power[power::dissipated];
  if (total_time > 0) {
    a.stored_momentum_rate = momentum / (box.width * total_time);
    a.stored_energy_rate = energy / total_time;
  }
  write_balances(out.diagnostics, a);
  out.diagnostics["measured_time"] = total_time;
}

// A state still changing between the halves of the measurement is not the steady state.
void CycleLedger::fill_drift(Result& out, int batches) const {
  auto& dg = out.diagnostics;
  std::string drifting;
  for (auto [name, series] : {std::pair{"P", &lid_impulse_}, std::pair{"T_total", &kinetic_integral_}}) {
    const auto d = drift_between_halves(series->values(), duration_.values(), batches);
    if (!d) continue;
    dg[std::string(name) + "_drift_relative"] = d->relative;
    dg[std::string(name) + "_drift_sigma"] = d->sigma();
    if (std::abs(d->sigma()) > drift_alarm_sigma)
      drifting += fmt::format("{}{} changes by {:+.1f}% +- {:.1f}% from the first to the second half of the measured "
                              "cycles ({:.1f} standard errors)",
                              drifting.empty() ? "" : "; ", name, 100 * d->relative, 100 * d->relative_stderr, d->sigma());
  }
  if (!drifting.empty())
    out.messages["drift"] = drifting + ": a transient not yet over, or fluctuations correlated over more than a batch; "
                                       "the stated errors contain neither; raise run.transient (or run.cycles)";
}

}  // namespace vgas
