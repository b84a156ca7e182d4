#include "particles/level.hpp"

#include "particles/memory_estimate.hpp"
#include "particles/settings.hpp"
#include "particles/solve.hpp"

namespace vgas::particles {

namespace {

std::vector<Knob> knobs(const Scene& s) {
  const double cycles = s.run.cycles, transient = s.run.transient;
  const std::vector<double> halvings{0.125, 0.25, 0.5, 2.0};
  return {ladder("run.cycles", cycles, halvings, true, KnobKind::statistical, s.run.batches, 1e6, true),
          ladder("run.transient", transient, {0.0, 0.2, 0.5, 2.0}, true, KnobKind::transient, 0, 1e6, true)};
}

LevelDescriptor describe() {
  LevelDescriptor d;
  d.name = "particles";
  d.description = "event-driven hard disks: the exact dynamics of the model";
  d.scene_section = settings_section();
  d.solve = solve;
  d.estimate_memory = estimate_memory;
  d.refuse_if_too_large = [](const Scene& s, double machine_bytes) { refuse_if_too_large(s, machine_bytes); };
  d.refuse_unusable_laws = refuse_unusable_laws;
  d.accuracy_knobs = knobs;
  d.continues_along_scan = false;
  d.stochastic = true;
  d.exact_dynamics = true;
  d.measures_closure_fields = true;
  d.plot_style = "lc rgb '#000000' lw 2 pt 7 ps 0.8 dt 1";
  d.pair_collision_rate = [](const Result& r) {
    const double t = diagnostic_or_zero(r, "simulated_time");
    if (!(t > 0)) return 0.0;
    return diagnostic_or_zero(r, "events_pair") / t;
  };
  return d;
}

}  // namespace

const LevelDescriptor& level() {
  static const LevelDescriptor d = describe();
  return d;
}

}  // namespace vgas::particles
