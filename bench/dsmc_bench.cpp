// `vgas bench dsmc`: particle-steps and collisions per second of the DSMC level on one core
// (issue 4, "Speed"), for 1e4, 1e5 and 1e6 simulated disks:
//  - "standard": the case comparable with other DSMC codes: elastic, gravity-free, ~10 simulated
//    disks per cell, ~0.07 collisions per disk per step, a periodic box (streaming, sort, collide);
//  - "vibrated": the default scene (n = 2, f = 20 Hz, r(v), gravity) with dsmc.sim_per_real set to
//    reach the simulated disk count (full run: walls, graded cells, measurements);
//  - "dense": the paper's bed at n = 6, 20 Hz (data/scenes/fig2b.toml) with the default knobs, its
//    CPU seconds per cycle against the particle level's on the same scene (issue 33).
// Prints figures, never fails a build.
#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "dsmc/periodic_box.hpp"
#include "dsmc/settings.hpp"
#include "dsmc/solve.hpp"

namespace vgas::bench {
namespace {

// A benchmark of one level reads its scenes with that level's section alone.
SceneSections own_section() { return {dsmc::settings_section()}; }

struct Row {
  std::string kind;
  long long sim_disks = 0;
  double particle_steps_per_s = 0, collisions_per_s = 0, collisions_per_disk_step = 0, disks_per_cell = 0;
  double acceptance = 0, cpu_s = 0;
  long long steps = 0;
  // "dense" only: CPU seconds per cycle of both levels (transient included).
  double cpu_s_per_cycle = 0, particles_cpu_s_per_cycle = 0;
};

Row standard_case(int sims, double particle_steps_budget) {
  // Cells of 2 d on a side at area fraction 0.05 (mean free path ~ 5 d), weight chosen for 10
  // simulated disks per cell; dt = 0.07 / (Enskog collision frequency).
  const double d = 0.002;
  const int cells_side = static_cast<int>(std::lround(std::sqrt(sims / 10.0)));
  dsmc::PeriodicBoxSpec s;
  s.sim_disks = sims;
  s.columns = s.rows = cells_side;
  s.width = s.height = 2.0 * d * cells_side;
  s.area_fraction = 0.05;
  s.law = ConstantRestitution{1.0};
  s.speed = 1.0;
  dsmc::PeriodicBox box(s);
  const double dt = 0.07 / box.collision_frequency();
  box.advance(dt, 3);  // warm-up (first touches of memory)
  const auto c0 = box.tally();
  const int steps = std::max(5, static_cast<int>(particle_steps_budget / sims));
  const double t0 = process_cpu_seconds();
  box.advance(dt, steps);
  const double cpu = process_cpu_seconds() - t0;
  const auto c1 = box.tally();
  Row r;
  r.kind = "standard";
  r.sim_disks = sims;
  r.steps = steps;
  r.cpu_s = cpu;
  const double coll = static_cast<double>(c1.collisions - c0.collisions);
  r.particle_steps_per_s = double(steps) * sims / cpu;
  r.collisions_per_s = coll / cpu;
  r.collisions_per_disk_step = 2.0 * coll / (double(steps) * sims);
  r.disks_per_cell = double(sims) / (cells_side * cells_side);
  r.acceptance = coll / std::max(1.0, double(c1.candidates - c0.candidates));
  return r;
}

// A row from a whole vibrated-box run and its CPU seconds.
Row whole_run_row(const char* kind, const Result& res, double cpu) {
  Row r;
  r.kind = kind;
  r.sim_disks = static_cast<long long>(res.diagnostics.at("sim_disks"));
  r.steps = res.cost.steps;
  r.cpu_s = cpu;
  r.particle_steps_per_s = double(res.cost.steps) * res.diagnostics.at("sim_disks") / cpu;
  r.collisions_per_s = res.diagnostics.at("collisions") / cpu;
  r.collisions_per_disk_step = res.diagnostics.at("collisions_per_disk_per_step");
  r.disks_per_cell = res.diagnostics.at("sim_disks") / std::max(1.0, res.diagnostics.at("mean_cells"));
  r.acceptance = res.diagnostics.at("acceptance");
  return r;
}

Row vibrated_case(int sims, int cycles) {
  const Scene base = default_scene({}, own_section());
  const double spr = double(sims) / base.disk_count();
  const Scene s = default_scene({fmt::format("dsmc.sim_per_real={}", spr), fmt::format("run.cycles={}", cycles),
                                 "run.transient=1", "run.batches=2"}, own_section());
  Progress quiet;
  const double t0 = process_cpu_seconds();
  const Result res = dsmc::solve(s, interruptible_run(), quiet);
  const double cpu = process_cpu_seconds() - t0;
  return whole_run_row("vibrated", res, cpu);
}

Row dense_case(int transient, int cycles) {
  const std::vector<std::string> knobs{"grains.layers=6", "piston.frequency=20", fmt::format("run.cycles={}", cycles),
                                       fmt::format("run.transient={}", transient), "run.batches=2"};
  const Scene s = load_scene(std::string(VGAS_SOURCE_DIR) + "/data/scenes/fig2b.toml", knobs, compare::scene_sections());
  Progress quiet;
  double t0 = process_cpu_seconds();
  const Result dsmc = dsmc::solve(s, interruptible_run(), quiet);
  const double cpu = process_cpu_seconds() - t0;
  t0 = process_cpu_seconds();
  compare::solver_for("particles")(s, interruptible_run(), quiet);
  const double particles_cpu = process_cpu_seconds() - t0;
  Row r = whole_run_row("dense", dsmc, cpu);
  r.cpu_s_per_cycle = cpu / (transient + cycles);
  r.particles_cpu_s_per_cycle = particles_cpu / (transient + cycles);
  return r;
}

void print(const Row& r) {
  fmt::print("  {:<9} {:>8d} sim disks {:>10.3g} particle-steps/s {:>10.3g} collisions/s  {:>6.3f} coll/disk/step "
             "{:>6.1f} disks/cell  acceptance {:>5.3f}  ({} steps, {:.2f} CPU s)\n",
             r.kind, r.sim_disks, r.particle_steps_per_s, r.collisions_per_s, r.collisions_per_disk_step,
             r.disks_per_cell, r.acceptance, r.steps, r.cpu_s);
  if (r.kind == "dense")
    fmt::print("  {:<9} {:.4f} CPU s per cycle, particles {:.5f}: {:.1f} x\n", "", r.cpu_s_per_cycle,
               r.particles_cpu_s_per_cycle, r.cpu_s_per_cycle / r.particles_cpu_s_per_cycle);
  std::fflush(stdout);
}

}  // namespace

int run_dsmc(const BenchOptions& options) {
  const bool quick = options.quick;
  fmt::print("vgas bench dsmc: one core, rates per CPU second{}\n", quick ? " (quick)" : "");
  std::vector<Row> rows;
  auto add = [&rows](Row r) {
    if (compare::interrupt_requested()) return;  // cut short: dropped
    print(r);
    rows.push_back(std::move(r));
  };
  const std::vector<int> sizes = quick ? std::vector<int>{10000, 100000} : std::vector<int>{10000, 100000, 1000000};
  fmt::print("standard case: elastic, no gravity, periodic box, ~10 disks per cell, ~0.07 collisions per disk per step\n");
  for (int n : sizes) add(standard_case(n, quick ? 5e6 : 1e8));
  fmt::print("vibrated box: default scene (n = 2, f = 20 Hz, r(v), gravity), dsmc.sim_per_real scaled\n");
  for (int n : sizes) add(vibrated_case(n, quick ? 2 : (n >= 1000000 ? 2 : 10)));
  fmt::print("dense bed: fig2b.toml at n = 6, 20 Hz, default knobs, against the particle level (transient included)\n");
  add(quick ? dense_case(5, 10) : dense_case(20, 40));
  if (options.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows)
      j.push_back({{"case", r.kind}, {"sim_disks", r.sim_disks}, {"particle_steps_per_s", r.particle_steps_per_s},
                   {"collisions_per_s", r.collisions_per_s}, {"collisions_per_disk_per_step", r.collisions_per_disk_step},
                   {"disks_per_cell", r.disks_per_cell}, {"acceptance", r.acceptance}, {"steps", r.steps},
                   {"cpu_s", r.cpu_s}, {"cpu_s_per_cycle", r.cpu_s_per_cycle},
                   {"particles_cpu_s_per_cycle", r.particles_cpu_s_per_cycle}});
    write_json_file(*options.json, j);
  }
  if (compare::interrupt_requested()) {
    fmt::print(stderr, "vgas: interrupted: the {} rows finished are above{}\n", rows.size(), options.json ? " and in --json" : "");
    return 1;
  }
  return 0;
}

}  // namespace vgas::bench
