#include "hydro/level.hpp"

#include "hydro/closure_terms.hpp"
#include "hydro/memory_estimate.hpp"
#include "hydro/settings.hpp"
#include "hydro/solve.hpp"

namespace vgas::hydro {

namespace {

std::vector<Knob> knobs(const Scene& s) {
  // The model is a knob too: the steady (time-averaged), the cycle-resolved and the anisotropic model.
  const char* current = !resolves_cycle(s) ? "steady" : anisotropic(s) ? "anisotropic" : "cycle";
  const Knob models{"hydro.model", {"steady", "cycle", "anisotropic"}, current, KnobKind::model,
                    std::nullopt, {}};
  // Grid order (tests/physics/hydro_grid_order.cpp): steady 2 (trapezoid collocation), cycle-resolved
  // 1 (the shock the piston drives each cycle, spread by artificial viscosity).
  const double grid_order = resolves_cycle(s) ? 1.0 : 2.0;
  return {ladder("hydro.cells", settings(s).cells, {0.125, 0.25, 0.5, 2.0}, true, KnobKind::discretisation, 10, 1e6, true, grid_order),
          ladder("hydro.time_tolerance", settings(s).time_tolerance, {100.0, 10.0, 0.1}, false, KnobKind::discretisation, 1e-12,
                 1e-2, false),
          ladder("hydro.periodic_tolerance", settings(s).periodic_tolerance, {100.0, 10.0, 0.1}, false,
                 KnobKind::discretisation, 1e-9, 0.1, false),
          models};
}

LevelDescriptor describe() {
  LevelDescriptor d;
  d.name = level_name;
  d.description = "continuum hydrodynamics: steady (time-averaged) or cycle-resolved";
  d.scene_section = settings_section();
  d.solve = solve;
  d.estimate_memory = estimate_memory;
  d.refuse_if_too_large = [](const Scene& s, double machine_bytes) { refuse_if_too_large(s, machine_bytes); };
  d.accuracy_knobs = knobs;
  // Deterministic, and a neighbouring frequency's solution is a good warm start for its solvers.
  d.continues_along_scan = true;
  d.stochastic = false;
  d.exact_dynamics = false;
  d.plot_style = "lc rgb '#c0392b' lw 2 pt 9 ps 0.8 dt 4";
  d.continuum_closures = continuum_closures;
  return d;
}

}  // namespace

const LevelDescriptor& level() {
  static const LevelDescriptor d = describe();
  return d;
}

}  // namespace vgas::hydro
