#include "dsmc/level.hpp"

#include "dsmc/cell_columns.hpp"
#include "dsmc/memory_estimate.hpp"
#include "dsmc/precision_target.hpp"
#include "dsmc/settings.hpp"
#include "dsmc/solve.hpp"

namespace vgas::dsmc {

namespace {

std::vector<Knob> knobs(const Scene& s) {
  const double cycles = s.run.cycles, transient = s.run.transient;
  return {
      ladder("dsmc.sim_per_real", settings(s).sim_per_real, {0.25, 0.5, 2.0}, true, KnobKind::statistical, 1, 1e6, false),
      // Expected: second order in cell size and in time step for transport coefficients
      // (Alexander, Garcia & Alder 1998; Hadjiconstantinou 2000; Garcia & Wagner 2000, for
      // Bird's DSMC); this Enskog variant's orders are measured by the ladder (docs/accuracy.md).
      ladder("dsmc.cell_per_mfp", settings(s).cell_per_mfp, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 1e-3, 100, false, 2.0),
      // The cells are also bounded below by dsmc.min_per_cell simulated disks each: at the default
      // scene that bound, not cell_per_mfp <= 0.66, sets them (docs/accuracy.md).
      ladder("dsmc.min_per_cell", settings(s).min_per_cell, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 2, 1e6, true),
      // The time step's order is measured, not the literature's 2: P - P(0) ~ h^1.5 over
      // h = period/25 ... period/400 (tests/physics/dsmc_time_step_order.cpp, docs/accuracy.md).
      ladder("dsmc.dt_per_collision", settings(s).dt_per_collision, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 1e-3, 10,
             false, 1.5),
      // The step is also at most a period / dsmc.steps_per_period (PHYSICS.md §6: <= tau / 200).
      ladder("dsmc.steps_per_period", settings(s).steps_per_period, {0.25, 0.5, 2.0}, true, KnobKind::discretisation, 10, 1e7, true),
      ladder("run.cycles", cycles, {0.25, 0.5, 2.0}, true, KnobKind::statistical, s.run.batches, 1e6, true),
      ladder("run.transient", transient, {0.0, 0.4, 2.0}, true, KnobKind::transient, 0, 1e6, true)};
}

LevelDescriptor describe() {
  LevelDescriptor d;
  d.name = "dsmc";
  d.description = "Enskog DSMC with weighted disks";
  d.scene_section = settings_section();
  d.solve = solve;
  d.estimate_memory = estimate_memory;
  // `vgas check` asks this before any run: the cell geometry's refusal goes with the memory's, as in solve().
  d.refuse_if_too_large = [](const Scene& s, double machine_bytes) {
    refuse_too_few_rows(s);
    refuse_untrusted_targets(s);
    refuse_if_too_large(s, machine_bytes);
  };
  d.refuse_unusable_laws = refuse_unusable_laws;
  d.accuracy_knobs = knobs;
  d.continues_along_scan = false;
  d.stochastic = true;
  d.exact_dynamics = false;
  d.plot_style = "lc rgb '#1f5fbf' lw 2 pt 5 ps 0.8 dt 2";
  d.pair_collision_rate = [](const Result& r) {
    const double t = diagnostic_or_zero(r, "simulated_time");
    if (!(t > 0)) return 0.0;
    return diagnostic_or_zero(r, "collisions") * diagnostic_or_zero(r, "weight") / t;  // simulated pairs stand for weight real ones
  };
  return d;
}

}  // namespace

const LevelDescriptor& level() {
  static const LevelDescriptor d = describe();
  return d;
}

}  // namespace vgas::dsmc
