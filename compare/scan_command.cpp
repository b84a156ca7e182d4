// `vgas scan`: the grid, the store, the run, the fits, the summaries.
#include <fmt/core.h>

#include <filesystem>

#include "compare/commands.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "compare/scan.hpp"
#include "compare/scan_mpi.hpp"
#include "compare/scan_outputs.hpp"
#include "core/result_io.hpp"

namespace vgas::compare {

int run_scan(const ScanOptions& o) {
  const auto points = scan_grid(o.levels, o.layers, o.frequencies);
  InterruptGuard interrupt;
  if (!mpi_world().writer()) {  // another rank of an MPI job: run what rank 0 hands out, nothing else
    std::vector<ScanTask> tasks;
    for (const ScanPoint& p : points) tasks.push_back({&o.scene, nullptr, p});
    return serve_scan_tasks(tasks, solver_for, o.common.threads, interrupt.flag());
  }
  ScanStore store(o.out, o.scene);
  Progress progress = Progress::for_stderr(o.common.quiet, "scan");
  const ScanSummary s = execute_scan(o.scene, points, store, solver_for, o.common.threads, progress, interrupt.flag());
  std::vector<Result> all;
  for (auto& [k, r] : store.results()) all.push_back(r);
  const auto fits = fit_exponents(all);
  store.set_fits(fits);
  const std::string stem = (std::filesystem::path(o.out).parent_path() / std::filesystem::path(o.out).stem()).string();
  write_points_csv(store.results(), stem + ".csv");
  write_fits_csv(fits, stem + "_fits.csv");
  draw_scan_figures(store.results(), fits, stem, o.scene.source_file);
  if (o.json) {
    nlohmann::json j;
    j["points"] = nlohmann::json::array();
    for (auto& [k, r] : store.results()) j["points"].push_back(result_to_json(r));
    j["fits"] = nlohmann::json::array();
    for (auto& f : fits)
      j["fits"].push_back({{"level", f.level}, {"layers", f.layers}, {"observable", f.observable}, {"theta", f.fit.theta},
                           {"theta_stderr", f.fit.theta_stderr}, {"max_log_residual", f.fit.max_log_residual},
                           {"is_power_law", f.fit.is_power_law}});
    write_json_file(*o.json, j);
  }
  fmt::print("scan {}: {} points requested, {} already done, {} ran ({} incomplete), {} failed\n", o.out, s.requested,
             s.skipped, s.ran, s.incomplete, s.failed);
  for (auto& f : s.failures) fmt::print("  failed: {}\n", f);
  fmt::print("{:<10} {:>6} {:>8} {:>14} {:>10}\n", "level", "n", "X", "theta", "power law");
  for (auto& f : fits)
    fmt::print("{:<10} {:>6g} {:>8} {:>7.3f}±{:<6.3f} {:>10}\n", f.level, f.layers, f.observable, f.fit.theta,
               f.fit.theta_stderr, f.fit.is_power_law ? "yes" : "no");
  if (interrupt.fired()) {
    fmt::print("interrupted: finished points are in {}; rerun the same command to resume\n", o.out);
    return 1;
  }
  return s.failed > 0 ? 1 : 0;
}

}  // namespace vgas::compare
