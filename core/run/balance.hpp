#pragma once
// The period's two balances (docs/physics.md §3), written once for every level: the cycle ledger
// (particles, DSMC), the cycle-resolved and the steady continuum models all hand their period's
// averages to write_balances; the paper's balance claim and the tests read the names below.
//
//   momentum: F_piston = P + N m g / L   (N/m; the bed's weight per length is the lid's complement)
//   energy:   injected = dissipated      (W per box)
//
// Conventions, one each:
// - The imbalance is source - sink, signed: F_piston - P - N m g / L, injected - dissipated.
// - Every relative number is over the larger side, max(|source|, |sink|): neither side's vanishing
//   blows the ratio up; 0 when both sides vanish (nothing to balance: a bed at rest without gravity).
// - The imbalance's error is the sides' errors in quadrature. The two sides are positively
//   correlated (a hotter bed pushes both walls harder), so this bounds the error from above. The
//   Gamma-method error of the per-cycle imbalance is no substitute: that series telescopes (it sums
//   to the stored change between the period's ends), its autocorrelations cancel, and the error
//   comes out too small: 7 of the 939 points of the full paper run (particles, 400 cycles) lay beyond
//   4 such errors (up to 23), none beyond 0.31 errors of the sides, which are 1-2000 times larger
//   (median 31) (docs/physics.md §3).
// - Where a level tracks what its period stored (the bed's z-momentum and energy at the period's
//   ends), the exact bookkeeping identity imbalance = stored change per unit time is written too,
//   as a residual over the same scale: round-off, and a level's rare approximations (DSMC's wall
//   rides, the continuum's time integration), only. The steady continuum model stores nothing.
#include <map>
#include <optional>
#include <string>

#include "core/run/result.hpp"

namespace vgas {

// The diagnostics' names of one balance.
struct BalanceNames {
  const char* imbalance;        // source - sink
  const char* stderr_;          // its standard error
  const char* relative;         // the imbalance over the larger side
  const char* relative_stderr;  // its error over the larger side
  const char* identity;         // (imbalance - stored rate) over the larger side
  const char* stored_rate;      // the stored quantity's change over the period, per unit time
};

namespace balance {
inline constexpr BalanceNames momentum{"momentum_imbalance",          "momentum_imbalance_stderr",
                                       "momentum_imbalance_relative", "momentum_imbalance_relative_stderr",
                                       "momentum_identity_residual",  "stored_momentum_rate"};
inline constexpr BalanceNames energy{"energy_imbalance",          "energy_imbalance_stderr",
                                     "energy_imbalance_relative", "energy_imbalance_relative_stderr",
                                     "energy_identity_residual",  "stored_energy_rate"};
inline constexpr const char* weight = "weight_per_length";  // N m g / L (N/m)
}  // namespace balance

// What a level averaged over its measured period (its cycles, or the steady state).
struct PeriodAverages {
  Estimate piston_force, pressure;  // F_piston and P, N/m
  double weight_per_length = 0;     // N m g / L, exact
  Estimate injected, dissipated;    // W per box
  // Where the level tracks them: the bed's z-momentum change per length (N/m) and its stored energy
  // change (W), between the period's ends, per unit time.
  std::optional<double> stored_momentum_rate, stored_energy_rate;
};

// One balance of the period.
struct Balance {
  Estimate imbalance;                      // source - sink, with its error
  double scale = 0;                        // the larger side, max(|source|, |sink|)
  std::optional<double> identity_residual; // when the stored rate is known
  double relative() const { return scale > 0 ? imbalance.value / scale : 0.0; }
  double relative_stderr() const { return scale > 0 ? imbalance.stderr_ / scale : 0.0; }
};

Balance momentum_balance(const PeriodAverages& a);
Balance energy_balance(const PeriodAverages& a);

// Both balances (the weight too) into a Result's diagnostics; a balance whose sides are not both
// known (P unknown, no power budget) is left out.
void write_balances(std::map<std::string, double>& diagnostics, const PeriodAverages& a);

// N m g / L (N/m), of N disks of mass m under g in a box of width L, or of a scene: one
// expression, so that a level's weight and the one recomputed from its stored scene agree to the bit.
double weight_per_length(int disks, double mass, double g, double width);
double weight_per_length(const Scene& scene);
// A Result's period averages: its piston force and P, its injected and dissipated power, the
// weight from its scene; no stored rates (a level adds its own).
PeriodAverages period_averages(const Result& r);

// A stored Result's balances recomputed from its stored averages and stored rates, as the level
// wrote them (read_result does it: the same function of the same numbers, so a result written
// today reads back unchanged). A result stored before this formulation reads as if written today:
// the continuum level's `energy_balance_rel`, `momentum_balance_rel`, `energy_closure_rel` and
// `momentum_closure_rel` (unsigned, on their own scales) are dropped, the counting levels' errors and
// relative numbers take today's rules; an identity whose stored rate was not stored (the
// continuum level's then, the counting levels' momentum one) is left out rather than guessed.
// A Result with no balances under either names (not a level's) is left as it is.
void recompute_stored_balances(Result& r);

}  // namespace vgas
