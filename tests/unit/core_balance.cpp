// The one balance formulation (core/run/balance.hpp) on numbers made by hand: signs, the larger
// side as the scale, errors in quadrature, the identities, and a stored result read as if written today.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/io/scene_io.hpp"
#include "core/run/balance.hpp"

using namespace vgas;

namespace {

// F = 1.0 +- 0.03 against P + weight = 0.6 + 0.3 (P +- 0.04): an imbalance of +0.1 +- 0.05.
// Injected 2.0 +- 0.012 against dissipated 2.5 +- 0.016: -0.5 +- 0.02, the dissipated side the larger.
PeriodAverages hand_made() {
  PeriodAverages a;
  a.piston_force = {1.0, 0.03};
  a.pressure = {0.6, 0.04};
  a.weight_per_length = 0.3;
  a.injected = {2.0, 0.012};
  a.dissipated = {2.5, 0.016};
  return a;
}

}  // namespace

TEST_CASE("balance: the imbalance is source - sink, over the larger side, errors in quadrature", "[core][unit]") {
  const PeriodAverages a = hand_made();
  const Balance m = momentum_balance(a), e = energy_balance(a);
  CHECK(m.imbalance.value == Approx(0.1).epsilon(1e-12));
  CHECK(m.imbalance.stderr_ == Approx(0.05).epsilon(1e-12));  // hypot(0.03, 0.04); the weight is exact
  CHECK(m.scale == 1.0);                                       // F, the larger of F and P + weight
  CHECK(m.relative() == Approx(0.1).epsilon(1e-12));
  CHECK(m.relative_stderr() == Approx(0.05).epsilon(1e-12));
  CHECK_FALSE(m.identity_residual);  // no stored rate given

  CHECK(e.imbalance.value == Approx(-0.5).epsilon(1e-12));  // signed: more dissipated than injected
  CHECK(e.imbalance.stderr_ == Approx(0.02).epsilon(1e-12));
  CHECK(e.scale == 2.5);
  CHECK(e.relative() == Approx(-0.2).epsilon(1e-12));

  // The sides swapped in size: the scale follows the larger one (P + weight = 1.2 over F = 1).
  PeriodAverages b = a;
  b.pressure.value = 0.9;
  CHECK(momentum_balance(b).relative() == Approx(-0.2 / 1.2).epsilon(1e-12));
}

TEST_CASE("balance: the identity is the imbalance against what the period stored", "[core][unit]") {
  PeriodAverages a = hand_made();
  a.stored_momentum_rate = 0.1;   // the whole imbalance went into the bed's momentum
  a.stored_energy_rate = -0.5 + 1e-6;  // a bookkeeping error of 1e-6 W
  const Balance m = momentum_balance(a), e = energy_balance(a);
  REQUIRE(m.identity_residual);
  REQUIRE(e.identity_residual);
  CHECK(std::abs(*m.identity_residual) < 1e-15);
  CHECK(*e.identity_residual == Approx(-1e-6 / 2.5).epsilon(1e-9));
}

TEST_CASE("balance: both sides vanishing is balanced, not 0/0", "[core][unit]") {
  PeriodAverages a;
  a.piston_force = a.pressure = a.injected = a.dissipated = {0.0, 0.0};
  a.stored_momentum_rate = a.stored_energy_rate = 0.0;
  for (const Balance& b : {momentum_balance(a), energy_balance(a)}) {
    CHECK(b.relative() == 0.0);
    CHECK(b.relative_stderr() == 0.0);
    CHECK(*b.identity_residual == 0.0);
  }
}

TEST_CASE("balance: written under the shared names, a balance with an unknown side left out", "[core][unit]") {
  std::map<std::string, double> d;
  PeriodAverages a = hand_made();
  a.pressure = Estimate{};  // P unknown: no momentum balance
  a.stored_energy_rate = -0.5;
  write_balances(d, a);
  CHECK(d.at(balance::weight) == 0.3);
  CHECK(d.count(balance::momentum.imbalance) == 0);
  CHECK(d.count(balance::momentum.identity) == 0);
  CHECK(d.at(balance::energy.imbalance) == Approx(-0.5));
  CHECK(d.at(balance::energy.stderr_) == Approx(0.02));
  CHECK(d.at(balance::energy.relative) == Approx(-0.2));
  CHECK(d.at(balance::energy.relative_stderr) == Approx(0.008));
  CHECK(d.at(balance::energy.stored_rate) == -0.5);
  CHECK(std::abs(d.at(balance::energy.identity)) < 1e-15);
  // An unknown error stays unknown (not 0: a reader must not take it for an exact level).
  std::map<std::string, double> u;
  PeriodAverages c = hand_made();
  c.piston_force.stderr_ = std::numeric_limits<double>::quiet_NaN();
  write_balances(u, c);
  CHECK(std::isnan(u.at(balance::momentum.stderr_)));
}

TEST_CASE("balance: the weight per length is N m g / L", "[core][unit]") {
  const Scene s = default_scene({"grains.layers=3", "gravity.g=19.6"});
  CHECK(weight_per_length(s) == Approx(s.disk_count() * s.grains.mass * 19.6 / s.box.width).epsilon(1e-15));
  CHECK(weight_per_length(s) == weight_per_length(s.disk_count(), s.grains.mass, s.gravity_g(), s.box.width));
}

namespace {
// A result as the cycle-resolved continuum level wrote it before the one formulation.
Result old_cycle_hydro() {
  Result r;
  r.level = "hydro";
  r.scene = default_scene();
  const double W = weight_per_length(r.scene);
  r.observables[obs::pressure] = {0.5, 5e-5};
  r.observables[obs::piston_force] = {0.5 + W + 2e-5, 6e-5};
  r.power[power::injected] = {0.2, 2e-5};
  r.power[power::dissipated] = {0.2 - 1e-6, 2e-5};
  r.diagnostics["energy_balance_rel"] = 5e-6;
  r.diagnostics["momentum_balance_rel"] = 2.5e-5;
  r.diagnostics["energy_closure_rel"] = 1e-6;
  r.diagnostics["momentum_closure_rel"] = 1e-5;
  r.diagnostics["lid_weight_share"] = 0.5 / W;
  return r;
}
}  // namespace

TEST_CASE("balance: a result stored with the old names reads as if written today", "[core][unit]") {
  Result r = old_cycle_hydro();
  recompute_stored_balances(r);
  for (const char* old : {"energy_balance_rel", "momentum_balance_rel", "energy_closure_rel", "momentum_closure_rel"})
    CHECK(r.diagnostics.count(old) == 0);
  std::map<std::string, double> today;
  write_balances(today, period_averages(r));
  for (const auto& [name, value] : today) {
    INFO(name);
    CHECK(r.diagnostics.at(name) == value);
  }
  CHECK(r.diagnostics.at(balance::momentum.imbalance) == Approx(2e-5).epsilon(1e-6));
  // The old closures were unsigned: the identities are not guessed from them.
  CHECK(r.diagnostics.count(balance::momentum.identity) == 0);
  CHECK(r.diagnostics.count(balance::energy.identity) == 0);
  CHECK(r.diagnostics.at("lid_weight_share") == old_cycle_hydro().diagnostics.at("lid_weight_share"));

  // The counting levels' old error (of the per-cycle imbalance) gives way to the sides' errors;
  // their identity with a stored rate is recomputed, without one it is left out.
  Result ledger = old_cycle_hydro();
  ledger.level = "particles";
  ledger.diagnostics.clear();
  ledger.diagnostics[balance::momentum.imbalance] = 2e-5;
  ledger.diagnostics[balance::momentum.stderr_] = 1e-7;
  ledger.diagnostics[balance::momentum.identity] = 3e-17;
  ledger.diagnostics[balance::energy.identity] = 4e-17;
  ledger.diagnostics[balance::energy.stored_rate] = 1e-6;
  recompute_stored_balances(ledger);
  CHECK(ledger.diagnostics.at(balance::momentum.stderr_) == Approx(std::hypot(5e-5, 6e-5)));
  CHECK(ledger.diagnostics.count(balance::momentum.identity) == 0);
  CHECK(std::abs(ledger.diagnostics.at(balance::energy.identity)) < 1e-15);

  // Today's result reads back unchanged; a result without balances (not a level's) is left alone.
  const Result again = r;
  recompute_stored_balances(r);
  CHECK(r.diagnostics == again.diagnostics);
  Result bare;
  bare.scene = default_scene();
  bare.observables[obs::pressure] = {0.5, 0.01};
  bare.observables[obs::piston_force] = {0.8, 0.01};
  recompute_stored_balances(bare);
  CHECK(bare.diagnostics.empty());
}
