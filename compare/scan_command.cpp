// `vgas scan`: the grid, the store, the run, the fits, the summaries.
#include <fmt/core.h>
#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "compare/commands.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "compare/scan.hpp"
#include "compare/scan_job.hpp"
#include "compare/scan_mpi.hpp"
#include "compare/scan_outputs.hpp"
#include "compare/theta_precision.hpp"
#include "core/errors.hpp"
#include "core/result_io.hpp"

namespace vgas::compare {

int run_scan(const ScanOptions& o) {
  const auto points = scan_grid(o.levels, o.layers, o.frequencies);
  const std::map<double, Scene> bases = targeted_bases(o);  // refuses a --theta-error it cannot serve
  InterruptGuard interrupt;
  if (!mpi_world().writer())  // another rank of an MPI job: run what rank 0 hands out, nothing else
    return serve_scan_tasks(scan_tasks(o, points, bases, nullptr), solver_for, o.common.threads, interrupt.flag());
  ScanStore store(o.out, o.scene);
  Progress progress = Progress::for_stderr(o.common.quiet, "scan");
  const auto [s, fits] = execute_scan_job(o, store, progress, interrupt.flag());
  std::vector<Result> all;
  for (auto& [k, r] : store.results()) all.push_back(r);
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
  if (o.theta_error) {
    const std::string md = theta_precision_report(all, fits, *o.theta_error, o.theta_of);
    fmt::print("\ntheta with --theta-error {:g} on {}: the cost of the target\n{}", *o.theta_error,
               fmt::join(o.theta_of, ", "), md);
    write_text_file_atomic(stem + "_theta_precision.md", md);
  }
  if (interrupt.fired()) {
    fmt::print("interrupted: finished points are in {}; rerun the same command to resume\n", o.out);
    return 1;
  }
  return s.failed > 0 ? 1 : 0;
}

}  // namespace vgas::compare
