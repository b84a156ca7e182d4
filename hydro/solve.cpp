#include "hydro/level.hpp"
#include "hydro/solve.hpp"

#include <chrono>
#include <optional>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/model/kinetic.hpp"
#include "core/run/balance.hpp"
#include "core/run/steady_state.hpp"
#include "core/run/stopping_rule.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/scene_error.hpp"
#include "hydro/constitutive.hpp"
#include "hydro/cycle_integrator.hpp"
#include "hydro/cycle_solve.hpp"
#include "hydro/hydro_model.hpp"
#include "hydro/initial_guess.hpp"
#include "hydro/mass_continuation.hpp"
#include "hydro/memory_estimate.hpp"
#include "hydro/result_builder.hpp"
#include "hydro/settings.hpp"
#include "hydro/steady_solver.hpp"

namespace vgas::hydro {
namespace {

void reject_unsupported(const Scene& scene) {
  const std::string& file = scene.source_file;
  if (scene.rotation)
    throw InputError(file, "rotation", "the continuum level models smooth disks only; allowed: no [rotation] section "
                                       "(use --level particles or dsmc for rough disks)");
  const Settings::ClosureScale& k = settings(scene).closure_scale;
  const bool scaled = k.pressure != 1 || k.viscosity != 1 || k.heat_flux != 1 || k.cooling != 1 || k.piston_loss != 1 ||
                      k.lid_loss != 1;
  if (scaled && !resolves_cycle(scene))
    throw InputError(file, "hydro.closure_scale",
                     "scales the cycle-resolved model's closures; this scene runs the steady model; allowed: "
                     "hydro.model = \"cycle\" or \"anisotropic\", or no closure_scale");
}

double bottom_height(const Scene& scene) {
  // [choice] The time-averaged domain starts at the piston's mean position (0 for both waveforms),
  // or at its lowest position (-A/2) with [hydro] bottom = "lowest". docs/hydro.md explains why.
  return settings(scene).bottom == Settings::Bottom::mean ? 0.0 : -0.5 * scene.piston.stroke;
}

// No driving (piston at rest): every disk ends at rest on the bottom, T = 0, and the lid feels
// nothing. That is the steady state; the continuum equations (T > 0) are not needed for it.
Result rest_state(const Scene& scene) {
  Result r;
  r.level = level_name;
  r.scene = scene;
  const double weight = weight_per_length(scene);
  for (const char* name : {obs::pressure, obs::lid_rate, obs::lid_impulse, obs::T_total, obs::T_bed})
    r.observables[name] = Estimate{0.0, 0.0};
  r.observables[obs::piston_force] = Estimate{weight, 0.0};
  for (const char* name : {power::injected, power::dissipated, power::disks, power::lid, power::piston})
    r.power[name] = Estimate{0.0, 0.0};
  for (const char* name : {"newton_iterations", "residual_norm", "fallbacks_used", "mass_rel_error", "max_knudsen"})
    r.diagnostics[name] = 0.0;
  write_balances(r.diagnostics, period_averages(r));
  r.messages["validity"] = "no energy input (piston at rest): the steady state is the bed at rest, T = 0";
  r.messages["solver_path"] = "rest state (no solve)";
  if (scene.measure.profiles) {
    // The bed packed at random close packing on the bottom.
    ProfileSet p;
    const int bins = scene.measure.profiles->bins;
    const double lo = -0.5 * scene.piston.stroke, hi = scene.lid_height(), dz = (hi - lo) / bins;
    const double n_packed = random_close_packing * 4.0 / (std::numbers::pi * scene.grains.diameter * scene.grains.diameter);
    const double top = bottom_height(scene) + scene.disk_count() / scene.box.width / n_packed;
    for (int b = 0; b < bins; ++b) {
      const double a = lo + b * dz, c = a + dz;
      const double overlap = std::max(0.0, std::min(c, top) - std::max(a, bottom_height(scene)));
      p.z.push_back(a + 0.5 * dz);
      p.field["n"].push_back(n_packed * overlap / dz);
    }
    for (const char* f : {"T", "T_x", "T_z", "u_z", "Kn"}) p.field[f] = std::vector<double>(bins, 0.0);
    for (const auto& [name, values] : p.field) p.field_stderr[name] = std::vector<double>(values.size(), 0.0);
    r.profiles.push_back(std::move(p));
  }
  return r;
}

// The starting state of the steady solve: the previous solution of a neighbouring scene when given,
// else the dilute isothermal guess; with the words that say which.
std::pair<std::vector<double>, std::string> steady_start(const Scene& scene, const HydroModel& model,
                                                         const RunControl& control) {
  if (control.previous && control.previous->level == level_name) {
    if (auto T = previous_temperatures(model, *control.previous))
      return {model.state_from(*T, model.lid_pressure_for(*T)), "previous solution"};
  }
  const auto T = dilute_balance_temperature(model);
  // Elastic everywhere: no balance exists. Otherwise the balance lies outside the temperatures
  // the model covers (T/m up to 2e4 m^2/s^2): issue 29, r0 = 0.95 at a 10 m stroke was refused
  // as "nothing dissipates energy". Either way the key is named where it came from (--set or file).
  if (!T && !scene_dissipates(scene))
    throw_scene_error(scene, "restitution.r",
                      "nothing dissipates energy (elastic disks and elastic walls): no steady state exists; "
                      "allowed: r < 1 for the disks or the walls");
  if (!T)
    throw_scene_error(scene, scene.piston.stroke > 0 ? "piston.stroke" : "grains.layers",
                      fmt::format("the dilute energy balance (piston input = collisional loss) has no root for T/m in "
                                  "[1e-14, 2e4] m^2/s^2 at V = {:.4g} m/s, n = {:g}: the drive is outside what the "
                                  "continuum level covers; allowed: a gentler drive (smaller piston.stroke or "
                                  "piston.frequency)",
                                  scene.piston_speed(), scene.grains.layers));
  return {isothermal_state(model, *T), "dilute isothermal guess"};
}

// Newton's ladder, then continuation in the number of disks when it fails (and no stop was asked).
SolverStats solve_steady(HydroModel& model, const SolverOptions& options, std::vector<double>& y) {
  SolverStats stats;
  {
    SteadySolver solver(model, options);
    stats = solver.solve(y);
  }
  if (!stats.converged && !options.stop_reason()) {
    std::vector<double> continued = y;
    if (continue_in_mass(model, options, continued, stats)) {
      y = continued;
      stats.converged = true;
      stats.failure.clear();
    }
    SteadySolver check(model, options);
    stats.residual_norm = check.residual_norm(y);
  }
  return stats;
}

// Along a scan at fixed bed: the neighbour's periodic state, when it was solved on the same disks,
// grid, waveform, stroke and box.
std::vector<double> neighbour_periodic_state(const Scene& scene, const RunControl& control) {
  const Result* prev = control.previous;
  if (prev && prev->level == level_name && prev->scene.disk_count() == scene.disk_count() &&
      settings(prev->scene).cells == settings(scene).cells && settings(prev->scene).grading == settings(scene).grading &&
      prev->scene.piston.waveform == scene.piston.waveform && prev->scene.piston.stroke == scene.piston.stroke &&
      prev->scene.lid_height() == scene.lid_height())
    return prev->warm_state;
  return {};
}

// The cycle-resolved model, started from the steady solution (or the best state Newton found).
// Nothing is lost when it stops or fails: the steady fields stand, flagged, with the reason.
Result cycle_after_steady(const Scene& scene, const RunControl& control, const HydroModel& model,
                          const std::vector<double>& y, const SolverStats& stats, const std::string& start_from,
                          std::optional<std::chrono::steady_clock::time_point> first_stop,
                          std::chrono::steady_clock::time_point start) {
  const HydroFields f = model.fields(y.data());
  const std::string from = fmt::format("the steady solution ({}; from a {})",
                                       stats.converged ? "converged" : "not converged", start_from);
  std::vector<double> s(f.M.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = f.M[i] / f.M.back();
  CycleStart cycle_start{s, f.z, f.T, from, {}, first_stop};
  cycle_start.previous_periodic = neighbour_periodic_state(scene, control);
  Result result;
  try {
    result = solve_cycle_resolved(scene, control, cycle_start, start);
    result.diagnostics["steady_newton_iterations"] = double(stats.newton_iterations);
    result.diagnostics["steady_P"] = f.p_lid;
  } catch (const IntegrationInterrupted& e) {
    // Stopped (wall time, cancelled) before a cycle could be measured.
    result = build_result(scene, model, y, stats);
    result.complete = false;
    result.messages["model"] = "steady (time-averaged), in place of the cycle-resolved model, which was stopped";
    result.messages["stopped"] = std::string(e.what()) + "; the fields are the steady model's" +
                                 (stats.converged ? "" : " (not converged: " + stats.failure + ")") +
                                 ", which does not hold for this drive";
  } catch (const RuntimeFailure& e) {
    result = build_result(scene, model, y, stats);
    result.complete = false;
    result.messages["model"] = "steady (time-averaged), in place of the cycle-resolved model, which failed";
    result.messages["stopped"] = std::string("the cycle-resolved model failed (") + e.what() +
                                 "); the fields are the steady model's, which does not hold for this drive";
  }
  return result;
}

}  // namespace

Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  reject_unsupported(scene);
  refuse_if_too_large(scene);  // before anything is allocated
  if (auto why = no_steady_state(scene)) throw InputError(scene.source_file, "restitution", *why);
  progress.set_total(1, "solve");
  if (scene.piston.stroke == 0.0) {
    Result r = rest_state(scene);
    progress.advance_to(1);
    progress.finish();
    return r;
  }

  const GranularGas gas(scene.grains.mass, scene.grains.diameter, scene.restitution, settings(scene).sonine);
  ModelGeometry geo{double(scene.disk_count()) / scene.box.width, bottom_height(scene), scene.lid_height(),
                    scene.gravity_g()};
  HydroModel model(gas, PistonWall::for_scene(scene), LidWall::for_scene(scene, gas),
                   MassGrid::graded(settings(scene).cells, settings(scene).grading), geo);
  auto [y, start_from] = steady_start(scene, model, control);

  SolverOptions options;
  options.tolerance = settings(scene).tolerance;
  // At every residual evaluation and between rungs the solver asks whether to stop: cancelled, or
  // out of wall time.
  const StoppingRule rule(scene, control, start);
  // The first stop is remembered: the cycle-resolved model's grace runs from it (cycle_solve.cpp).
  std::optional<std::chrono::steady_clock::time_point> first_stop;
  options.should_stop = [&rule, &first_stop]() {
    auto why = rule.interruption();
    if (why && !first_stop) first_stop = std::chrono::steady_clock::now();
    return why;
  };
  const SolverStats stats = solve_steady(model, options, y);

  Result result;
  if (resolves_cycle(scene)) {
    result = cycle_after_steady(scene, control, model, y, stats, start_from, first_stop, start);
  } else {
    result = build_result(scene, model, y, stats);
    result.messages["initial_state"] = start_from;
    result.messages["model"] = "steady (time-averaged)";
  }
  if (scene.tc) result.messages["ignored"] = "[tc] (inelastic-collapse regulariser of the particle engine) has no role "
                                             "at the continuum level";
  result.cost.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.advance_to(1);
  progress.finish();
  return result;
}

}  // namespace vgas::hydro
