#include "core/run/cycle_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <utility>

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

  fill_balances(out, box, loss);
  fill_identities(out, box, loss);
  auto& dg = out.diagnostics;
  // How many cycles P and T_total stay correlated (0.5: independent cycles); a run of fewer than
  // ~20 tau_int measured cycles has an uncertain error itself (Wolff 2004, Eq. 42).
  dg["P_tau_int_cycles"] = correlated_ratio(lid_impulse_.values(), duration_.values()).tau_int;
  dg["T_total_tau_int_cycles"] = correlated_ratio(kinetic_integral_.values(), duration_.values()).tau_int;
  fill_drift(out, batches);
}

// Balances (docs/physics.md §3): F_piston = P + N m g / L and injected = dissipated, within errors
// (statistical: the stored energy and momentum change little over the measured cycles).
void CycleLedger::fill_balances(Result& out, const LedgerBox& box, const CycleSeries& loss) const {
  const double L = box.width, M = box.disks * box.mass;
  const auto& lid = lid_impulse_.values();
  const auto& piston = piston_impulse_.values();
  const auto& work = piston_work_.values();
  const auto& dt = duration_.values();
  CycleSeries momentum_per_length, energy;
  for (std::size_t i = 0; i < cycles(); ++i) {
    momentum_per_length.add((piston[i] - lid[i] - M * box.g * dt[i]) / L);
    energy.add(work[i] - loss.values()[i]);
  }
  auto& dg = out.diagnostics;
  const Estimate mom_imb = rate(momentum_per_length);
  const double F = std::abs(out.observables[obs::piston_force].value);
  const double F_scale = F > 0 ? F : 1.0;
  dg["momentum_imbalance"] = mom_imb.value;  // N/m
  dg["momentum_imbalance_stderr"] = mom_imb.stderr_;
  dg["momentum_imbalance_relative"] = mom_imb.value / F_scale;
  dg["momentum_imbalance_relative_stderr"] = mom_imb.stderr_ / F_scale;
  dg["weight_per_length"] = M * box.g / L;

  const Estimate en_imb = rate(energy);
  const double scale = std::max(std::abs(out.power[power::injected].value), std::abs(out.power[power::dissipated].value));
  dg["energy_imbalance"] = en_imb.value;  // W
  dg["energy_imbalance_stderr"] = en_imb.stderr_;
  dg["energy_imbalance_relative"] = scale > 0 ? en_imb.value / scale : 0.0;
  dg["energy_imbalance_relative_stderr"] = scale > 0 ? en_imb.stderr_ / scale : 0.0;
}

// The exact bookkeeping identities (round-off only, and a level's rare approximations such as
// DSMC wall rides): impulses and weight against the momentum change, work against losses plus
// the change of stored energy, summed over all measured cycles.
void CycleLedger::fill_identities(Result& out, const LedgerBox& box, const CycleSeries& loss) const {
  const double M = box.disks * box.mass;
  const auto& lid = lid_impulse_.values();
  const auto& piston = piston_impulse_.values();
  const auto& work = piston_work_.values();
  const auto& dt = duration_.values();
  double sum_mom = 0, sum_mom_scale = 0, sum_en = 0, sum_en_scale = 0;
  for (std::size_t i = 0; i < cycles(); ++i) {
    const double weight_impulse = M * box.g * dt[i];
    sum_mom += piston[i] - lid[i] - weight_impulse - momentum_change_.values()[i];
    sum_mom_scale += std::abs(piston[i]) + std::abs(lid[i]) + weight_impulse;
    sum_en += (work[i] - loss.values()[i]) - energy_change_.values()[i];
    sum_en_scale += std::abs(work[i]) + std::abs(loss.values()[i]);
  }
  auto& dg = out.diagnostics;
  dg["momentum_identity_residual"] = sum_mom_scale > 0 ? sum_mom / sum_mom_scale : 0.0;
  dg["energy_identity_residual"] = sum_en_scale > 0 ? sum_en / sum_en_scale : 0.0;
  double total_time = 0, stored = 0;
  for (std::size_t i = 0; i < cycles(); ++i) total_time += dt[i], stored += energy_change_.values()[i];
  dg["stored_energy_rate"] = total_time > 0 ? stored / total_time : 0.0;  // W
  dg["measured_time"] = total_time;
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
