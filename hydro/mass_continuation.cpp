#include "hydro/mass_continuation.hpp"

#include <cmath>
#include <fmt/format.h>

#include "hydro/adaptive_grid.hpp"
#include "hydro/initial_guess.hpp"

namespace vgas::hydro {
namespace {

// Re-fit z and p_lid to a new N / L for the temperatures of a state.
std::vector<double> refit(const HydroModel& model, const std::vector<double>& y) {
  std::vector<double> T(model.nodes());
  for (int i = 0; i < model.nodes(); ++i) T[i] = model.gas().mass() * std::exp(y[3 * i + 1]);
  return model.state_from(T, model.lid_pressure_for(T));
}

// Move the model to a grid adapted to a converged state, and the state onto it.
std::vector<double> regrid(HydroModel& model, const std::vector<double>& y) {
  const int nodes = model.nodes();
  std::vector<double> z(nodes), logT(nodes);
  for (int i = 0; i < nodes; ++i) z[i] = y[3 * i], logT[i] = y[3 * i + 1];
  const std::vector<double> s_old = model.grid().s;
  model.set_grid(adapted_grid(s_old, z, logT, nodes - 1));
  const auto logT_new = interpolate_on(s_old, logT, model.grid().s);
  std::vector<double> T(nodes);
  for (int i = 0; i < nodes; ++i) T[i] = model.gas().mass() * std::exp(logT_new[i]);
  return model.state_from(T, model.lid_pressure_for(T));
}

}  // namespace

bool continue_in_mass(HydroModel& model, const SolverOptions& options, std::vector<double>& y, SolverStats& stats) {
  const double target = model.geometry().mass_per_width;
  const MassGrid original_grid = model.grid();
  SolverOptions newton_only = options;
  newton_only.allow_pseudo_transient = false;
  SteadySolver solver(model, newton_only);
  auto attempt = [&](std::vector<double>& state) {
    SolverStats s = solver.solve(state);
    stats.newton_iterations += s.newton_iterations;
    stats.function_evaluations += s.function_evaluations;
    stats.newton_attempts += s.newton_attempts;
    return s.converged;
  };

  // A start that converges: halve the fraction until it does.
  double fraction = 0.25;
  std::vector<double> state;
  bool started = false;
  for (; fraction >= 1.0 / 64 && !started; fraction *= 0.5) {
    model.set_mass_per_width(fraction * target);
    const auto T = dilute_balance_temperature(model);
    if (!T) break;
    state = isothermal_state(model, *T);
    started = attempt(state);
    if (started) break;
  }
  if (!started) {
    model.set_mass_per_width(target);
    model.set_grid(original_grid);
    stats.failure += "; continuation in N found no fraction of the disks (down to 1/64) that converges";
    return false;
  }
  stats.path += fmt::format(">continuation-N(from {:.3g} N", fraction);
  double step = fraction;
  int steps = 0;
  std::vector<double> previous_grid = model.grid().s;
  while (fraction < 1.0 && steps < 200) {
    if (const auto why = options.stop_reason()) {
      stats.failure += "; continuation in N stopped: " + *why;
      break;
    }
    const double next = std::min(1.0, fraction + step);
    model.set_mass_per_width(next * target);
    std::vector<double> trial = refit(model, state);
    ++steps;
    ++stats.fallbacks_used;
    if (attempt(trial)) {
      // Follow the solution with the grid (a cluster forms and moves as N grows).
      state = regrid(model, trial);
      if (!attempt(state)) state = trial, model.set_grid(MassGrid{previous_grid});
      previous_grid = model.grid().s;
      fraction = next;
      step = std::min(2.0 * step, 0.5);
    } else {
      step *= 0.5;
      if (step < 1e-3) break;
    }
  }
  stats.path += fmt::format(", {} steps, reached {:.4g} N)", steps, fraction);
  model.set_mass_per_width(target);
  if (fraction < 1.0) {
    model.set_grid(original_grid);  // y stays on the grid it was given
    stats.failure += fmt::format("; continuation in N stalled at {:.4g} N (the steady branch may end there, e.g. "
                                 "at a collapse of the cluster)", fraction);
    return false;
  }
  y = state;
  return true;
}

}  // namespace vgas::hydro
