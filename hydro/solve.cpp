#include "hydro/solve.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "core/errors.hpp"
#include "hydro/constitutive.hpp"
#include "hydro/hydro_model.hpp"
#include "hydro/initial_guess.hpp"
#include "hydro/result_builder.hpp"
#include "hydro/steady_solver.hpp"

namespace vgas::hydro {
namespace {

void reject_unsupported(const Scene& scene) {
  const std::string& file = scene.source_file;
  if (scene.rotation)
    throw InputError(file, "rotation", "the continuum level models smooth disks only; allowed: no [rotation] section "
                                       "(use --level particles or dsmc for rough disks)");
}

double bottom_height(const Scene& scene) {
  // [choice] The time-averaged domain starts at the piston's mean position (0 for both waveforms),
  // or at its lowest position (-A/2) with [hydro] bottom = "lowest". docs/hydro.md explains why.
  return scene.hydro.bottom == HydroSpec::Bottom::mean ? 0.0 : -0.5 * scene.piston.stroke;
}

}  // namespace

Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  reject_unsupported(scene);
  progress.set_total(1, "solve");

  const GranularGas gas(scene.grains.mass, scene.grains.diameter, scene.restitution, scene.hydro.sonine);
  PistonWall piston(scene.wall_law(), scene.piston.waveform, scene.piston_speed(), scene.grains.mass);
  LidWall lid(scene.wall_law(), scene.grains.mass);
  ModelGeometry geo{double(scene.disk_count()) / scene.box.width, bottom_height(scene), scene.lid_height(),
                    scene.gravity_g()};
  HydroModel model(gas, std::move(piston), std::move(lid), MassGrid::graded(scene.hydro.cells, scene.hydro.grading),
                   geo);

  // Initial state: the previous solution of a neighbouring scene when given, else dilute isothermal.
  std::vector<double> y;
  std::string start_from = "dilute isothermal guess";
  if (control.previous && control.previous->level == "hydro") {
    if (auto T = previous_temperatures(model, *control.previous)) {
      y = model.state_from(*T, model.lid_pressure_for(*T));
      start_from = "previous solution";
    }
  }
  if (y.empty()) {
    const auto T = dilute_balance_temperature(model);
    if (!T)
      throw InputError(scene.source_file, "restitution",
                       "nothing dissipates energy (elastic disks and elastic walls): no steady state exists; "
                       "allowed: r < 1 for the disks or the walls");
    y = isothermal_state(model, *T);
  }

  SolverOptions options;
  options.tolerance = scene.hydro.tolerance;
  SteadySolver solver(model, options);
  SolverStats stats = solver.solve(y);

  Result result = build_result(scene, model, y, stats);
  result.messages["initial_state"] = start_from;
  if (scene.tc) result.messages["ignored"] = "[tc] (inelastic-collapse regulariser of the particle engine) has no role "
                                             "at the continuum level";
  result.cost.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.advance_to(1);
  progress.finish();
  return result;
}

}  // namespace vgas::hydro
