#include "compare/accuracy_knobs.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <set>
#include <sstream>

#include "core/errors.hpp"

namespace vgas::compare {

namespace {

std::string num(double v) { return fmt::format("{:g}", v); }

// The scene's value times each factor, as scene text, coarse to fine (`finer_is_larger`: cycles,
// cells, simulated disks), duplicates and values outside [lo, hi] dropped; the scene's value kept.
Knob ladder(std::string key, double value, std::vector<double> factors, bool finer_is_larger, KnobKind kind,
            double lo, double hi, bool integer, std::optional<double> order = std::nullopt) {
  std::vector<double> v;
  for (double f : factors) {
    double x = value * f;
    if (integer) x = std::round(x);
    if (x >= lo && x <= hi) v.push_back(x);
  }
  v.push_back(value);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (!finer_is_larger) std::reverse(v.begin(), v.end());
  Knob k{std::move(key), {}, num(value), kind, order};
  for (double x : v) k.values.push_back(num(x));
  return k;
}

}  // namespace

const char* kind_name(KnobKind k) {
  switch (k) {
    case KnobKind::statistical: return "statistical";
    case KnobKind::transient: return "transient";
    case KnobKind::discretisation: return "discretisation";
    case KnobKind::model: return "model";
  }
  return "?";
}

std::vector<Knob> accuracy_knobs(const std::string& level, const Scene& s) {
  const double cycles = s.run.cycles, transient = s.run.transient;
  const std::vector<double> halvings{0.125, 0.25, 0.5, 2.0};
  if (level == "particles")
    return {ladder("run.cycles", cycles, halvings, true, KnobKind::statistical, s.run.batches, 1e6, true),
            ladder("run.transient", transient, {0.0, 0.2, 0.5, 2.0}, true, KnobKind::transient, 0, 1e6, true)};
  if (level == "dsmc")
    return {
        ladder("dsmc.sim_per_real", s.dsmc.sim_per_real, {0.25, 0.5, 2.0}, true, KnobKind::statistical, 1, 1e6, false),
        // Expected: second order in cell size and in time step for transport coefficients
        // (Alexander, Garcia & Alder 1998; Hadjiconstantinou 2000; Garcia & Wagner 2000, for
        // Bird's DSMC); this Enskog variant's orders are measured by the ladder (docs/accuracy.md).
        ladder("dsmc.cell_per_mfp", s.dsmc.cell_per_mfp, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 1e-3, 100, false, 2.0),
        // The cells are also bounded below by dsmc.min_per_cell simulated disks each: at the default
        // scene that bound, not cell_per_mfp <= 0.66, sets them (docs/accuracy.md).
        ladder("dsmc.min_per_cell", s.dsmc.min_per_cell, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 2, 1e6, true),
        // The time step's order is measured, not the literature's 2: P - P(0) ~ h^1.5 over
        // h = period/25 ... period/400 (tests/physics/dsmc_time_step_order.cpp, docs/accuracy.md).
        ladder("dsmc.dt_per_collision", s.dsmc.dt_per_collision, {4.0, 2.0, 0.5}, false, KnobKind::discretisation, 1e-3, 10,
               false, 1.5),
        // The step is also at most a period / dsmc.steps_per_period (PHYSICS.md §6: <= tau / 200).
        ladder("dsmc.steps_per_period", s.dsmc.steps_per_period, {0.25, 0.5, 2.0}, true, KnobKind::discretisation, 10, 1e7, true),
        ladder("run.cycles", cycles, {0.25, 0.5, 2.0}, true, KnobKind::statistical, s.run.batches, 1e6, true),
        ladder("run.transient", transient, {0.0, 0.4, 2.0}, true, KnobKind::transient, 0, 1e6, true)};
  if (level == "hydro") {
    // The model is a knob too: the steady (time-averaged) against the cycle-resolved model.
    const Knob models{"hydro.model", {"steady", "cycle"}, s.hydro_resolves_cycle() ? "cycle" : "steady", KnobKind::model,
                      std::nullopt};
    // Grid order (tests/physics/hydro_grid_order.cpp): steady 2 (trapezoid collocation), cycle-resolved
    // 1 (the shock the piston drives each cycle, spread by artificial viscosity).
    const double grid_order = s.hydro_resolves_cycle() ? 1.0 : 2.0;
    return {ladder("hydro.cells", s.hydro.cells, {0.125, 0.25, 0.5, 2.0}, true, KnobKind::discretisation, 10, 1e6, true, grid_order),
            ladder("hydro.time_tolerance", s.hydro.time_tolerance, {100.0, 10.0, 0.1}, false, KnobKind::discretisation, 1e-12,
                   1e-2, false),
            ladder("hydro.periodic_tolerance", s.hydro.periodic_tolerance, {100.0, 10.0, 0.1}, false,
                   KnobKind::discretisation, 1e-9, 0.1, false),
            models};
  }
  throw InputError("--levels", "levels", fmt::format("\"{}\" has no accuracy knobs; allowed: particles, dsmc, hydro", level));
}

std::vector<std::string> parse_accuracy_observables(const std::string& text) {
  static const std::set<std::string> allowed{"P", "N_c", "dI", "T_total", "T_bed", "piston_force", "profile"};
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    if (!allowed.count(item))
      throw InputError("--observables", "observables",
                       fmt::format("\"{}\" is not an observable; allowed: P, N_c, dI, T_total, T_bed, piston_force, profile", item));
    out.push_back(item);
  }
  if (out.empty())
    throw InputError("--observables", "observables", "empty; allowed: a comma-separated list of P, N_c, dI, T_total, T_bed, piston_force, profile");
  return out;
}

}  // namespace vgas::compare
