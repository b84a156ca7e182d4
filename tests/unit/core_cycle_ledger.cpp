// The one cycle ledger (core/run/cycle_ledger.hpp) on totals made by hand: the observables are the
// ratios of docs/physics.md §3, and the three conventions that had drifted between two copies hold.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/run/cycle_ledger.hpp"

using namespace vgas;

namespace {
const LedgerBox box{0.2, 100, 3e-5, 9.8};  // L, N, m, g
const double M = box.disks * box.mass;

// A cycle whose totals satisfy both bookkeeping identities exactly (up to round-off).
CycleTotals consistent_cycle(int k) {
  CycleTotals c;
  c.duration = 1.0 / 30;
  c.lid_hits = 40 + k % 3;
  c.lid_impulse = 2e-4 + 1e-6 * k;
  c.piston_impulse = c.lid_impulse + M * box.g * c.duration + 1e-7 * (k % 2 ? 1 : -1);
  c.momentum_change = c.piston_impulse - c.lid_impulse - M * box.g * c.duration;
  c.piston_work = 1e-4 + 1e-7 * k;
  c.loss_disks = 6e-5, c.loss_lid = 1e-5, c.loss_piston = 2e-5 + 1e-7 * (k % 4);
  c.energy_change = c.piston_work - c.loss_disks - c.loss_lid - c.loss_piston;
  c.kinetic_integral = 1e-4 * c.duration;
  return c;
}

CycleLedger ledger_of(int cycles) {
  CycleLedger l;
  for (int k = 0; k < cycles; ++k) l.add(consistent_cycle(k));
  return l;
}
}  // namespace

TEST_CASE("cycle ledger: observables are the ratios of the cycle totals", "[core][unit]") {
  Result r;
  ledger_of(40).fill(r, box, 10);
  const double P = r.get(obs::pressure).value, Nc = r.get(obs::lid_rate).value, dI = r.get(obs::lid_impulse).value;
  CHECK(P * box.width == Approx(dI * Nc).epsilon(1e-12));  // P L = dI N_c
  const double F = r.get(obs::piston_force).value;
  // F = P + N m g / L + the momentum imbalance, exactly by linearity of the means.
  CHECK(F == Approx(P + r.diagnostics.at("weight_per_length") + r.diagnostics.at("momentum_imbalance")).epsilon(1e-12));
  CHECK(r.diagnostics.at("weight_per_length") == Approx(M * box.g / box.width));
  CHECK(r.power.at(power::dissipated).value ==
        Approx(r.power.at(power::disks).value + r.power.at(power::lid).value + r.power.at(power::piston).value));
  CHECK(r.get(obs::T_total).value == Approx(1e-4 / box.disks));
  CHECK(std::abs(r.diagnostics.at("momentum_identity_residual")) < 1e-12);
  CHECK(std::abs(r.diagnostics.at("energy_identity_residual")) < 1e-12);
  CHECK(r.diagnostics.at("measured_time") == Approx(40.0 / 30));
}

TEST_CASE("cycle ledger: dI is unknown, not 0/0, when nothing reached the lid", "[core][unit]") {
  CycleLedger l;
  for (int k = 0; k < 20; ++k) {
    CycleTotals c = consistent_cycle(k);
    c.lid_hits = 0, c.lid_impulse = 0;
    c.momentum_change = c.piston_impulse - M * box.g * c.duration;
    l.add(c);
  }
  Result r;
  l.fill(r, box, 10);
  CHECK(r.observables.count(obs::lid_impulse) == 0);
  CHECK(r.get(obs::pressure).value == 0.0);
  CHECK(r.get(obs::lid_rate).value == 0.0);
}

TEST_CASE("cycle ledger: the energy imbalance is relative to the larger side of the balance", "[core][unit]") {
  for (const double work : {1e-4, 2e-4}) {  // injected below, then above, the dissipated power
    CycleLedger l;
    for (int k = 0; k < 20; ++k) {
      CycleTotals c = consistent_cycle(k);
      c.piston_work = work, c.loss_disks = 1.5e-4, c.loss_lid = 0, c.loss_piston = 0;
      l.add(c);
    }
    Result r;
    l.fill(r, box, 10);
    const double inj = r.power.at(power::injected).value, diss = r.power.at(power::dissipated).value;
    CHECK(r.diagnostics.at("energy_imbalance") == Approx(inj - diss));
    CHECK(r.diagnostics.at("energy_imbalance_relative") == Approx((inj - diss) / std::max(inj, diss)));
  }
}

TEST_CASE("cycle ledger: the momentum identity's scale is the larger side, the weight's impulse included", "[core][unit]") {
  CycleTotals c = consistent_cycle(0);
  const double error = 1e-9;  // a bookkeeping error of known size
  c.momentum_change += error;
  CycleLedger l;
  l.add(c);
  Result r;
  l.fill(r, box, 1);
  // The sides of F_piston = P + N m g / L over the cycle, in N s: I_piston and I_lid + M g dt.
  const double scale = std::max(std::abs(c.piston_impulse), std::abs(c.lid_impulse + M * box.g * c.duration));
  CHECK(r.diagnostics.at("momentum_identity_residual") == Approx(-error / scale).epsilon(1e-6));
  CHECK(r.diagnostics.at("stored_momentum_rate") == Approx(c.momentum_change / (box.width * c.duration)));
}

TEST_CASE("cycle ledger: an empty ledger writes nothing", "[core][unit]") {
  Result r;
  CycleLedger{}.fill(r, box, 10);
  CHECK(r.observables.empty());
  CHECK(r.diagnostics.empty());
}
