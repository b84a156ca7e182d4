#pragma once
// The end of a run: the ledger's observables and balances, the samplers' measurements, and the
// event counts, rates and engine facts as diagnostics and cost. Compiled once.
#include <cstddef>

#include "core/run/cycle_ledger.hpp"
#include "core/run/result.hpp"
#include "particles/disk_state.hpp"
#include "particles/event_counters.hpp"
#include "particles/samplers.hpp"

namespace vgas::particles {

// What the engine knows at the end that the Result reports (no state of the run loop).
struct EngineFacts {
  double wall_s, cpu_s;       // the run's wall and thread CPU time
  bool lists;                 // neighbour lists (else cells)
  double shell;               // lists only: the shell's half-side (m)
  double piston_floor_speed;  // the smallest rebound speed off the piston (m/s)
  std::size_t bytes_per_disk;
  double simulated_time;
  int grid_columns, grid_rows, piston_rows;
  int batches;                // scene.run.batches
};

// Fills `out` (after the invariant check): observables, power, profiles and measurements,
// diagnostics and cost.
void assemble_result(Result& out, const EngineFacts& facts, const EngineConstants& c, const EventCounters& counts,
                     const CycleLedger& ledger, Samplers& samplers);

}  // namespace vgas::particles
