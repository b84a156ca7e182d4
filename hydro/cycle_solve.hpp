#pragma once
// The cycle-resolved continuum model's driver (docs/physics.md §5b): from a starting state (the steady
// solution's heights and temperatures, interpolated onto the model's mass grid), the periodic state of the one-cycle
// map, then one more cycle sampled for the time averages, the phase-resolved profiles and z_cm.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "core/run/solver.hpp"

namespace vgas::hydro {

struct CycleStart {
  std::vector<double> s;  // normalised mass coordinate M / M_total of the nodes, 0 .. 1
  std::vector<double> z;  // node heights, at piston phase 0
  std::vector<double> T;  // node temperatures
  std::string from;       // what it is, for the Result's messages
  // The periodic state of a neighbouring scene (same bed and grid), at phase 0, with its piston
  // speed (the last element): when given, the start; z, T above are the fallback.
  std::vector<double> previous_periodic;
  // When the stopping rule stopped the steady stage: the grace of the measured cycle
  // (cycle_solve.cpp) runs from there, and past it the cycle model is not started.
  std::optional<std::chrono::steady_clock::time_point> stopped_at;
};

// run_start: when the level's run began (the wall-time limit counts from there).
Result solve_cycle_resolved(const Scene& scene, const RunControl& control, const CycleStart& start,
                            std::chrono::steady_clock::time_point run_start = std::chrono::steady_clock::now());

// The time at which the piston's phase is 0 (lowest position) for the scene's waveform.
double phase_zero_time(const Scene& scene);

}  // namespace vgas::hydro
