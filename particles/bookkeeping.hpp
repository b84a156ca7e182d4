#pragma once
// The engine's energy and momentum bookkeeping (docs/physics.md §3): the totals of the current cycle
// (filled by the collision handlers), the running translational kinetic energy and sum of v_z
// (integrated exactly between collisions by Engine<E>::advance_sums, which knows the flight), the
// stored energy and momentum at the start of the cycle, and the ledger of measured cycles.
#include "core/run/cycle_ledger.hpp"

namespace vgas::particles {

struct Bookkeeping {
  CycleTotals cycle;                            // the current cycle's totals (hot: every collision)
  double sums_t = 0, kinetic = 0, vz_sum = 0;   // running E_kin and sum of v_z, valid at sums_t
  double start_energy = 0, start_momentum = 0;  // stored energy and z momentum at the cycle's start
  CycleLedger ledger;                           // the measured cycles

  // The cycle ends with stored `energy` and z `momentum` (all disks at the cycle end): its changes
  // close the balances, a measured cycle goes to the ledger, and the next cycle starts from zero.
  void close_cycle(double energy, double momentum, double period, bool measuring);
};

}  // namespace vgas::particles
