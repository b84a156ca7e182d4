#include "particles/bookkeeping.hpp"

namespace vgas::particles {

void Bookkeeping::close_cycle(double energy, double momentum, double period, bool measuring) {
  cycle.energy_change = energy - start_energy;
  cycle.momentum_change = momentum - start_momentum;
  cycle.duration = period;
  start_energy = energy, start_momentum = momentum;
  if (measuring) ledger.add(cycle);
  cycle = CycleTotals{};
}

}  // namespace vgas::particles
