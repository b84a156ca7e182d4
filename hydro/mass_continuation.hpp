#pragma once
// The last rung of the solver ladder (docs/physics.md §5, "continue in V or N from a dilute isothermal
// guess"): continuation in the number of disks. Start from a fraction of N, where the bed is dilute
// and Newton converges from the isothermal guess, and step N up to the scene's value, each step
// starting from the last solution on the same normalised mass grid; halve the step on failure.
#include "hydro/hydro_model.hpp"
#include "hydro/steady_solver.hpp"

namespace vgas::hydro {

// On success y holds the solution at the model's original N / L, on a grid adapted to it along the
// way (the model is left on that grid); on failure the model is back on its original grid and y is
// untouched. stats are updated (newton counts, path, fallbacks_used); returns convergence.
bool continue_in_mass(HydroModel& model, const SolverOptions& options, std::vector<double>& y, SolverStats& stats);

}  // namespace vgas::hydro
