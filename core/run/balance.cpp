#include "core/run/balance.hpp"

#include <algorithm>
#include <cmath>

namespace vgas {
namespace {

// source = sink (+ what the period stored, per unit time).
Balance balance_of(const Estimate& source, const Estimate& sink, const std::optional<double>& stored_rate) {
  Balance b;
  b.imbalance.value = source.value - sink.value;
  b.imbalance.stderr_ = std::hypot(source.stderr_, sink.stderr_);
  b.scale = std::max(std::abs(source.value), std::abs(sink.value));
  if (stored_rate) b.identity_residual = b.scale > 0 ? (b.imbalance.value - *stored_rate) / b.scale : 0.0;
  return b;
}

void write(std::map<std::string, double>& d, const BalanceNames& names, const Balance& b,
           const std::optional<double>& stored_rate) {
  d[names.imbalance] = b.imbalance.value;
  d[names.stderr_] = b.imbalance.stderr_;
  d[names.relative] = b.relative();
  d[names.relative_stderr] = b.relative_stderr();
  if (stored_rate) {
    d[names.stored_rate] = *stored_rate;
    d[names.identity] = *b.identity_residual;
  }
}

bool both_known(const Estimate& a, const Estimate& b) { return a.known() && b.known(); }

}  // namespace

// The momentum identity: the piston carries the lid's push and the bed's weight.
Balance momentum_balance(const PeriodAverages& a) {
  Estimate sink = a.pressure;
  sink.value += a.weight_per_length;  // exact: adds no error
  return balance_of(a.piston_force, sink, a.stored_momentum_rate);
}

Balance energy_balance(const PeriodAverages& a) { return balance_of(a.injected, a.dissipated, a.stored_energy_rate); }

void write_balances(std::map<std::string, double>& diagnostics, const PeriodAverages& a) {
  diagnostics[balance::weight] = a.weight_per_length;
  if (both_known(a.piston_force, a.pressure))
    write(diagnostics, balance::momentum, momentum_balance(a), a.stored_momentum_rate);
  if (both_known(a.injected, a.dissipated)) write(diagnostics, balance::energy, energy_balance(a), a.stored_energy_rate);
}

double weight_per_length(int disks, double mass, double g, double width) { return disks * mass * g / width; }

double weight_per_length(const Scene& scene) {
  return weight_per_length(scene.disk_count(), scene.grains.mass, scene.gravity_g(), scene.box.width);
}

PeriodAverages period_averages(const Result& r) {
  PeriodAverages a;
  a.piston_force = r.get(obs::piston_force);
  a.pressure = r.get(obs::pressure);
  a.weight_per_length = weight_per_length(r.scene);
  auto power = [&r](const char* name) { return r.power.count(name) ? r.power.at(name) : Estimate{}; };
  a.injected = power(power::injected);
  a.dissipated = power(power::dissipated);
  return a;
}

void recompute_stored_balances(Result& r) {
  bool had_balances = false;
  for (const char* name : {balance::momentum.imbalance, balance::energy.imbalance}) had_balances |= r.diagnostics.count(name) > 0;
  for (const char* old : {"energy_balance_rel", "momentum_balance_rel", "energy_closure_rel", "momentum_closure_rel"})
    had_balances |= r.diagnostics.erase(old) > 0;
  if (!had_balances) return;  // not a level's result (a test's, a hand-made one): nothing to recompute
  PeriodAverages a = period_averages(r);
  auto stored = [&r](const BalanceNames& names) -> std::optional<double> {
    const auto it = r.diagnostics.find(names.stored_rate);
    if (it != r.diagnostics.end()) return it->second;
    r.diagnostics.erase(names.identity);
    return std::nullopt;
  };
  a.stored_momentum_rate = stored(balance::momentum);
  a.stored_energy_rate = stored(balance::energy);
  write_balances(r.diagnostics, a);
}

}  // namespace vgas
