#pragma once
// The per-cycle totals of a run and the observables made from them (PHYSICS.md §3): lid rate,
// impulse and pressure, piston force, power per channel, T_total, and the momentum and energy
// balances. Every total is over one whole cycle; errors are batch means over whole cycles.
#include <vector>

#include "core/batch_means.hpp"
#include "core/result.hpp"

namespace vgas::particles {

struct CycleTotals {
  double lid_impulse = 0;      // sum of m |dv_z| at the lid (N s)
  double lid_hits = 0;         // lid collisions
  double piston_impulse = 0;   // sum of m dv_z at the piston (N s)
  double piston_work = 0;      // sum of u_piston * m dv_z (J): energy injected
  double loss_disks = 0;       // kinetic energy lost in disk-disk collisions (J)
  double loss_lid = 0;
  double loss_piston = 0;      // work by the piston minus the disk's energy gain
  double kinetic_integral = 0; // time integral of the translational kinetic energy (J s)
  double momentum_change = 0;  // total z-momentum at the end minus at the start (N s)
  double energy_change = 0;    // stored energy (kinetic + rotational + potential) end minus start (J)
  double duration = 0;         // s
};

class CycleRecord {
 public:
  void add(const CycleTotals& c);
  std::size_t cycles() const { return lid_impulse_.size(); }
  // P and its standard error so far (for the rel_error stopping rule).
  Estimate pressure(double width, int batches) const;
  // Observables, power and balance diagnostics into `out`.
  void fill(Result& out, double width, int disks, double mass, double g, int batches) const;

 private:
  CycleSeries lid_impulse_, lid_hits_, piston_impulse_, piston_work_, loss_disks_, loss_lid_, loss_piston_,
      kinetic_integral_, momentum_change_, energy_change_, duration_;
};

}  // namespace vgas::particles
