#pragma once
// From a steady continuum solution to the Result every level returns (docs/physics.md §3–4):
// observables with stderr 0 (deterministic), the power budget per channel, profiles on the scene's
// z bins when [measure] asks for them, and the solver's diagnostics.
#include "core/run/result.hpp"
#include "hydro/hydro_model.hpp"
#include "hydro/steady_solver.hpp"

namespace vgas::hydro {

Result build_result(const Scene& scene, const HydroModel& model, const std::vector<double>& y,
                    const SolverStats& stats);

// The solution on the bins of a fixed z grid [z_lo, z_hi]: n is the mass in each bin over its width
// (mass exact), T the mass-weighted mean, Kn interpolated; zero density below the model's bottom.
ProfileSet profile_on_bins(const HydroFields& f, const std::vector<double>& Kn, double z_lo, double z_hi, int bins);

}  // namespace vgas::hydro
