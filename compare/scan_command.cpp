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
#include "core/io/result_io.hpp"
#include "core/run/memory_estimate.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/value_range.hpp"

namespace vgas::compare {


std::string scan_output_stem(const std::string& out) {
  const std::filesystem::path p(out);
  return p.extension() == ".h5" ? (p.parent_path() / p.stem()).string() : out;
}

std::vector<PlannedOutput> scan_planned_outputs(const ScanOptions& o) {
  const std::string stem = scan_output_stem(o.out);
  std::vector<PlannedOutput> out{{o.out, "--out", OutputFormat::hdf5},
                                 {o.out + ".lock", "the lock of --out", OutputFormat::any, true},  // checked by ScanLock
                                 {stem + ".csv", "the CSV summary of --out", OutputFormat::csv},
                                 {stem + "_fits.csv", "the fits of --out", OutputFormat::csv}};
  if (o.json) out.push_back({*o.json, "--json", OutputFormat::json});
  if (o.theta_error) out.push_back({stem + "_theta_precision.md", "the --theta-error report", OutputFormat::text});
  for (const std::string& level : o.levels)
    for (const char* figure : {"_P", "_theta"}) {
      const std::string f = stem + "_" + level + figure;
      out.push_back({f + ".png", "a figure of --out", OutputFormat::png});
      out.push_back({f + ".svg", "a figure of --out", OutputFormat::svg});
      out.push_back({f + ".gp", "a figure's script", OutputFormat::text});
      out.push_back({f + ".dat", "a figure's data", OutputFormat::text});
      out.push_back({f + ".gnuplot.log", "a figure's gnuplot log"});
    }
  for (const std::string& input : {o.scene.source_file})
    if (!input.empty() && input.front() != '<') out.push_back({input, "the scene file", OutputFormat::any, true});
  return out;
}

int run_scan(const ScanOptions& o) {
  const auto points = scan_grid(o.levels, o.layers, o.frequencies);
  validate_scan(o);
  const std::map<double, Scene> bases = targeted_bases(o);
  InterruptGuard interrupt;
  if (!mpi_world().writer())  // another rank of an MPI job: run what rank 0 hands out, nothing else
    return serve_scan_tasks(scan_tasks(o, points, bases, nullptr), solver_for, o.common.threads, interrupt.flag());
  check_planned_outputs(scan_planned_outputs(o), !o.common.dry_run);
  if (o.common.dry_run) {
    fmt::print("dry run: {} points on {} level(s) would be computed into {}; nothing was run or written\n", points.size(),
               o.levels.size(), o.out);
    return 0;
  }
  ScanStore store(o.out, o.scene, point_settings(o), o.keep_incomplete);
  const int recomputed = o.keep_incomplete ? 0 : store.incomplete_stored();
  if (recomputed > 0)
    fmt::print(stderr, "vgas: {} stored point(s) of {} are incomplete and are computed again (--keep-incomplete keeps them)\n",
               recomputed, o.out);
  Progress progress = Progress::for_stderr(o.common.quiet, "scan");
  const auto [s, fits] = execute_scan_job(o, store, progress, interrupt.flag());
  std::vector<Result> all;
  for (auto& [k, r] : store.results()) all.push_back(r);
  const std::string stem = scan_output_stem(o.out);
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
  int incomplete = 0;  // of the points of this grid now in the file
  const auto stored = store.results();
  for (const ScanPoint& p : points) {
    const auto it = stored.find(p.key());
    if (it == stored.end() || it->second.complete) continue;
    ++incomplete;
    std::string why;
    for (auto& [k, m] : it->second.messages) why += (why.empty() ? "" : "; ") + k + ": " + m;
    fmt::print("  incomplete: {}{}\n", p.key(), why.empty() ? "" : " (" + why + ")");
  }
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
  if (incomplete > 0 && !o.keep_incomplete)
    fmt::print("{} point(s) incomplete: rerun the same command to compute them again, or add --keep-incomplete to keep them\n",
               incomplete);
  return s.failed > 0 || (incomplete > 0 && !o.keep_incomplete) ? 1 : 0;
}

}  // namespace vgas::compare
