#include "particles/cycle_record.hpp"

#include <cmath>

namespace vgas::particles {

void CycleRecord::add(const CycleTotals& c) {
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

namespace {
// Batch means of a per-cycle total divided by the batch means of the cycle durations: a rate.
Estimate rate(const CycleSeries& total, const CycleSeries& duration, int batches) {
  return ratio_of_means(total.batch_means(batches), duration.batch_means(batches));
}
}  // namespace

Estimate CycleRecord::pressure(double width, int batches) const {
  return scaled(rate(lid_impulse_, duration_, batches), 1.0 / width);
}

void CycleRecord::fill(Result& out, double width, int disks, double mass, double g, int batches) const {
  if (cycles() == 0) return;
  const int b = batches;
  // P = sum of lid impulses / (time L); N_c = lid hits / time; dI = impulse / hits (PHYSICS.md §3).
  out.observables[obs::pressure] = pressure(width, b);
  out.observables[obs::lid_rate] = rate(lid_hits_, duration_, b);
  double hits = 0;
  for (double h : lid_hits_.values()) hits += h;
  // dI is undefined without a lid collision: left out (unknown) rather than 0/0.
  if (hits > 0) out.observables[obs::lid_impulse] = ratio_of_means(lid_impulse_.batch_means(b), lid_hits_.batch_means(b));
  out.observables[obs::T_total] = scaled(rate(kinetic_integral_, duration_, b), 1.0 / disks);
  out.observables[obs::piston_force] = scaled(rate(piston_impulse_, duration_, b), 1.0 / width);

  const Estimate injected = rate(piston_work_, duration_, b);
  const Estimate ld = rate(loss_disks_, duration_, b), ll = rate(loss_lid_, duration_, b),
                 lp = rate(loss_piston_, duration_, b);
  std::vector<double> loss(loss_disks_.size());
  for (std::size_t i = 0; i < loss.size(); ++i)
    loss[i] = loss_disks_.values()[i] + loss_lid_.values()[i] + loss_piston_.values()[i];
  CycleSeries loss_series;
  for (double v : loss) loss_series.add(v);
  const Estimate dissipated = rate(loss_series, duration_, b);
  out.power[power::injected] = injected;
  out.power[power::disks] = ld;
  out.power[power::lid] = ll;
  out.power[power::piston] = lp;
  out.power[power::dissipated] = dissipated;

  // Momentum balance: piston force = P + N m g / L, within errors (PHYSICS.md §3).
  const double weight = disks * mass * g / width;
  std::vector<double> mom(piston_impulse_.size());
  for (std::size_t i = 0; i < mom.size(); ++i)
    mom[i] = (piston_impulse_.values()[i] - lid_impulse_.values()[i] - disks * mass * g * duration_.values()[i]) / width;
  CycleSeries mom_series;
  for (double v : mom) mom_series.add(v);
  const Estimate mom_imb = rate(mom_series, duration_, b);
  const double F = out.observables[obs::piston_force].value;
  out.diagnostics["momentum_imbalance"] = mom_imb.value;  // N/m
  out.diagnostics["momentum_imbalance_stderr"] = mom_imb.stderr_;
  out.diagnostics["momentum_imbalance_relative"] = mom_imb.value / (std::abs(F) > 0 ? std::abs(F) : 1.0);
  out.diagnostics["momentum_imbalance_relative_stderr"] = mom_imb.stderr_ / (std::abs(F) > 0 ? std::abs(F) : 1.0);
  out.diagnostics["weight_per_length"] = weight;

  // Energy balance: injected = dissipated in steady state (PHYSICS.md §3).
  CycleSeries energy_series;
  for (std::size_t i = 0; i < loss.size(); ++i) energy_series.add(piston_work_.values()[i] - loss[i]);
  const Estimate en_imb = rate(energy_series, duration_, b);
  const double scale = std::max(std::abs(injected.value), std::abs(dissipated.value));
  out.diagnostics["energy_imbalance"] = en_imb.value;  // W
  out.diagnostics["energy_imbalance_stderr"] = en_imb.stderr_;
  out.diagnostics["energy_imbalance_relative"] = scale > 0 ? en_imb.value / scale : 0.0;
  out.diagnostics["energy_imbalance_relative_stderr"] = scale > 0 ? en_imb.stderr_ / scale : 0.0;

  // The exact bookkeeping identities (round-off only): impulses against the momentum change,
  // work against losses plus the change of stored energy, summed over all measured cycles.
  double sum_mom = 0, sum_mom_scale = 0, sum_en = 0, sum_en_scale = 0;
  for (std::size_t i = 0; i < mom.size(); ++i) {
    sum_mom += mom[i] * width - momentum_change_.values()[i];
    sum_mom_scale += std::abs(piston_impulse_.values()[i]) + std::abs(lid_impulse_.values()[i]);
    sum_en += piston_work_.values()[i] - loss[i] - energy_change_.values()[i];
    sum_en_scale += std::abs(piston_work_.values()[i]) + std::abs(loss[i]);
  }
  out.diagnostics["momentum_identity_residual"] = sum_mom_scale > 0 ? sum_mom / sum_mom_scale : 0.0;
  out.diagnostics["energy_identity_residual"] = sum_en_scale > 0 ? sum_en / sum_en_scale : 0.0;
  double total_time = 0;
  for (double t : duration_.values()) total_time += t;
  double stored = 0;
  for (double e : energy_change_.values()) stored += e;
  out.diagnostics["stored_energy_rate"] = total_time > 0 ? stored / total_time : 0.0;  // W
  out.diagnostics["measured_time"] = total_time;
}

}  // namespace vgas::particles
