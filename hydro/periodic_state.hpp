#pragma once
// The periodic state of the cycle-resolved model (docs/physics.md §5b): the fixed point S = Phi(S) of
// the one-cycle map at piston phase 0. Plain cycles first: dissipation makes the map strongly
// contracting (measured ~0.1 per cycle at n = 2, 20 Hz; docs/hydro.md). Where it contracts slowly
// (ratio of successive residuals above 1/2) KINSOL's Anderson-accelerated fixed point takes over
// for a bounded number of cycles, then plain cycles again. The state residual cannot fall below
// the integrator's noise (~10x its tolerance: each cycle restarts at every wall switch), so the
// periodic state is declared by its cycle observables (lid pressure, piston force, thermal energy,
// piston work, centre of mass): their relative change over a cycle below the tolerance twice in a
// row. A state whose observables repeat over two cycles (twice in a row) but change by more than
// 10x the tolerance over one is a period doubling: periodic with period 2 (then averaged over two).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hydro/cycle_integrator.hpp"

namespace vgas::hydro {

struct PeriodicOptions {
  double tolerance = 1e-4;   // relative change of the cycle observables from one cycle to the next
  int max_cycles = 100;      // cycle-map evaluations in all (converging states take 6-30)
  int anderson_depth = 5;
  int anderson_cycles = 30;  // at most, per attempt
  std::function<std::optional<std::string>()> should_stop;
};

struct PeriodicStats {
  bool converged = false;
  bool period_doubling = false;
  int cycles = 0;                 // cycle-map evaluations
  double residual = 0;            // scaled max-norm of Phi(S) - S at the last cycle
  double observable_change = 0;   // largest relative change of the cycle observables, last cycle
  double two_cycle_change = -1;   // the same over two cycles (from the third cycle on)
  std::string path;               // e.g. "plain(6)" or "plain(8)>anderson(12)>plain(3)"
  std::string failure;
  CycleTotals work;               // integrator work over all cycles
  CycleTotals last_cycle;         // what the last cycle added up
  CycleTotals cycle_before_last;  // and the one before (a period-2 state's other half)
};

class PeriodicSolver {
 public:
  // t0: a time at piston phase 0; the map is the integration from t0 to t0 + period.
  PeriodicSolver(const CycleModel& model, CycleIntegrator& integrator, double t0, double period,
                 PeriodicOptions options);
  // Solves in place from S (contact flags in `contact`); on failure S is the last cycle's end.
  PeriodicStats solve(std::vector<double>& S, WallContact& contact);
  CycleTotals map(std::vector<double>& S, WallContact& contact);
  double scaled_distance(const std::vector<double>& a, const std::vector<double>& b) const;

  using Observables = std::array<double, 5>;
  Observables observables(const CycleTotals& cycle) const;

 private:
  bool anderson(std::vector<double>& S, WallContact& contact, PeriodicStats& stats);
  const CycleModel& model_;
  CycleIntegrator& integrator_;
  double t0_, period_;
  PeriodicOptions options_;
  std::vector<double> scale_;
};

}  // namespace vgas::hydro
