#include "dsmc/level.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <string>

#include "dsmc/cell_columns.hpp"
#include "dsmc/memory_estimate.hpp"
#include "dsmc/precision_target.hpp"
#include "dsmc/settings.hpp"
#include "dsmc/solve.hpp"

namespace vgas::dsmc {

namespace {

// Drops the rungs other than the scene's own whose settings (`set` puts a rung's value, and what the
// knob holds, on the scene's) refuse_too_few_rows would refuse before their run.
void drop_rungs_with_too_few_rows(Knob& k, const Scene& s, const std::function<void(Settings&, double)>& set) {
  std::erase_if(k.values, [&](const std::string& v) {
    Settings rung = settings(s);
    set(rung, std::stod(v));
    return v != k.scene_value && !leaves_enough_rows(rung, s.disk_count(), rung.cells_x);  // cells_x = 0 always does
  });
}

// The disks per cell bound the cells from below. On 2D cells the automatic column count follows it
// (dsmc/cell_columns.hpp), so the columns are held at the scene's count: the ladder turns the disks
// per cell alone, and the rungs where those columns would leave fewer than 8 rows are dropped.
Knob per_cell_knob(const Scene& s) {
  Knob k = ladder("dsmc.min_per_cell", settings(s).min_per_cell, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 2, 1e6, true);
  const int columns = cell_columns(s).count;
  if (columns <= 1) return k;  // 1D rows: nothing follows min_per_cell
  k.held = {fmt::format("dsmc.cells_x={}", columns)};
  drop_rungs_with_too_few_rows(k, s, [&](Settings& rung, double v) {
    rung.min_per_cell = static_cast<int>(v);
    rung.cells_x = columns;
  });
  return k;
}

// The cell columns, coarse to fine = fewer to more: 1, 2, the scene's count (its cells_x, or the
// automatic choice when that is 0) and the most the 8-row rule allows at the scene's min_per_cell.
// A row holds min_per_cell simulated disks per column, so at fixed disks per cell more columns buy
// horizontal resolution with taller rows: not a pure refinement, and "to finest" compares with the
// most columns allowed, not with a converged geometry.
Knob columns_knob(const Scene& s) {
  const int own = cell_columns(s).count;
  std::vector<int> counts{1, 2, own, most_columns(settings(s), s.disk_count())};
  std::sort(counts.begin(), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  Knob k{"dsmc.cells_x", {}, std::to_string(own), KnobKind::discretisation, std::nullopt, {}};
  for (int c : counts) k.values.push_back(std::to_string(c));
  drop_rungs_with_too_few_rows(k, s, [](Settings& rung, double v) { rung.cells_x = static_cast<int>(v); });
  return k;
}

// Simulated disks per disk. With automatic columns (cells_x = 0) on 2D cells the column count still
// follows the rungs (most_columns grows with N_sim: 1, 2, 5, 10 at the default scene); with an
// explicit count, the rungs with too few simulated disks for its 8 rows are dropped.
Knob sim_per_real_knob(const Scene& s) {
  Knob k = ladder("dsmc.sim_per_real", settings(s).sim_per_real, {0.25, 0.5, 2.0}, true, KnobKind::statistical, 1, 1e6, false);
  drop_rungs_with_too_few_rows(k, s, [](Settings& rung, double v) { rung.sim_per_real = v; });
  return k;
}

std::vector<Knob> knobs(const Scene& s) {
  const double cycles = s.run.cycles, transient = s.run.transient;
  return {
      sim_per_real_knob(s),
      // Expected: second order in cell size and in time step for transport coefficients
      // (Alexander, Garcia & Alder 1998; Hadjiconstantinou 2000; Garcia & Wagner 2000, for
      // Bird's DSMC); this Enskog variant's orders are measured by the ladder (docs/accuracy.md).
      ladder("dsmc.cell_per_mfp", settings(s).cell_per_mfp, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 1e-3, 100, false, 2.0),
      // The cells are also bounded below by dsmc.min_per_cell simulated disks each: at the default
      // scene that bound, not cell_per_mfp <= 0.66, sets them (docs/accuracy.md).
      per_cell_knob(s),
      columns_knob(s),
      // The time step's order is measured: with the cells swept both ways on alternate steps a
      // single power law P - P(0) ~ h^p fits p = 1.80 (1.76 ... 1.85) over h = period/25 ...
      // period/800, a first-order plus a larger second-order term (docs/accuracy.md, "The DSMC time
      // step"; tests/physics/dsmc_time_step_order.cpp).
      ladder("dsmc.dt_per_collision", settings(s).dt_per_collision, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 1e-3, 10,
             false, 1.8),
      // The step is also at most a period / dsmc.steps_per_period (docs/physics.md §6: <= tau / 200).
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
  // [measure] closure: the coarse-grained fields of the closure test (docs/closure.md, "The DSMC level").
  d.measures_closure_fields = true;
  return d;
}

}  // namespace

const LevelDescriptor& level() {
  static const LevelDescriptor d = describe();
  return d;
}

}  // namespace vgas::dsmc
