#pragma once
// The cycle ledger (docs/physics.md §3), one for every level that counts wall collisions cycle by cycle
// (particles, dsmc): per-cycle totals -> observables (P, N_c, dI, T_total, F_piston), power per
// channel, and the period's averages and stored changes from which core/run/balance.hpp writes the
// momentum and energy balances and their exact bookkeeping identities. Every total is over one whole
// cycle, in real-disk units (a level with weighted disks multiplies before adding); errors from the
// autocorrelation of the cycles (core/stats/correlated_error.hpp).
//
// Conventions, chosen once (they had drifted between two copies; docs/architecture.md):
// - dI = lid impulse / lid hits is left out (unknown) when no disk reached the lid, not 0/0.
// - The balances' conventions (signs, scales, errors) are those of every level, in core/run/balance.hpp.
#include <cstddef>
#include <string>
#include <vector>

#include "core/run/result.hpp"
#include "core/stats/batch_means.hpp"

namespace vgas {

// One cycle's totals, real-disk units.
struct CycleTotals {
  double lid_impulse = 0;      // sum of m |dv_z| at the lid (N s)
  double lid_hits = 0;         // lid collisions
  double piston_impulse = 0;   // sum of m dv_z at the piston (N s)
  double piston_work = 0;      // sum of u_piston * m dv_z (J): energy injected
  double loss_disks = 0;       // kinetic energy lost in disk-disk collisions (J)
  double loss_lid = 0;         // J
  double loss_piston = 0;      // work by the piston minus the disk's energy gain (J)
  double kinetic_integral = 0; // time integral of the translational kinetic energy (J s)
  double momentum_change = 0;  // total z-momentum at the end minus at the start (N s)
  double energy_change = 0;    // stored energy (kinetic + rotational + potential) end minus start (J)
  double duration = 0;         // s
};

// A level with weighted disks (DSMC: each stands for W real ones) counts in its own disks and adds
// this: every total times W, the duration as it is.
CycleTotals weighted(const CycleTotals& c, double W);

// What the ledger needs of the box to turn totals into observables.
struct LedgerBox {
  double width = 0;  // L (m)
  int disks = 0;     // N, real disks
  double mass = 0;   // m (kg)
  double g = 0;      // m/s^2; 0 without gravity
};

class CycleLedger {
 public:
  void add(const CycleTotals& c);
  std::size_t cycles() const { return lid_impulse_.size(); }
  // One observable so far, for the precision target of the stopping rule (run.rel_error_of):
  // P, N_c, dI, T_total or piston_force (target_observables()); unknown before the first cycle.
  Estimate observable(const std::string& name, const LedgerBox& box) const;
  static const std::vector<std::string>& target_observables();
  // Observables, power and balance diagnostics into `out`; nothing before the first cycle.
  // `batches` (run.batches) only sets how much data the drift test between halves needs.
  void fill(Result& out, const LedgerBox& box, int batches) const;

 private:
  // Sum of a per-cycle total over the summed durations, its error from the correlated cycles.
  Estimate rate(const CycleSeries& total) const;
  // Parts of fill(): the balances and their identities (core/run/balance.hpp), the drift alarm.
  void fill_balances(Result& out, const LedgerBox& box) const;
  void fill_drift(Result& out, int batches) const;

  CycleSeries lid_impulse_, lid_hits_, piston_impulse_, piston_work_, loss_disks_, loss_lid_, loss_piston_,
      kinetic_integral_, momentum_change_, energy_change_, duration_;
};

}  // namespace vgas
