// `vgas scan`: the grid, the store, the run, the fits, the summaries.
#include <fmt/core.h>
#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "compare/commands.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "compare/scan.hpp"
#include "compare/scan_mpi.hpp"
#include "compare/scan_outputs.hpp"
#include "compare/theta_precision.hpp"
#include "core/errors.hpp"
#include "core/memory_estimate.hpp"
#include "core/value_range.hpp"
#include "core/result_io.hpp"

namespace vgas::compare {

namespace {

// With --theta-error: one base scene per frequency, with the precision target its speed needs
// (a stochastic level's points only; a deterministic level, the continuum, takes no target).
std::map<double, Scene> targeted_bases(const ScanOptions& o) {
  std::map<double, Scene> bases;
  if (!o.theta_error) return bases;
  std::vector<double> V;  // a point's scene does not depend on its level
  for (double f : o.frequencies) V.push_back(ScanPoint{{}, o.layers.front(), f}.scene(o.scene).piston_speed());
  const auto e = relative_errors_for_theta(V, *o.theta_error);
  for (std::size_t i = 0; i < o.frequencies.size(); ++i) {
    Scene s = o.scene;  // a point's scene is parsed again from the base's text and overrides
    std::string names;  // a TOML array, as the point's scene parses its overrides again
    for (auto& X : o.theta_of) names += (names.empty() ? "\"" : ", \"") + X + "\"";
    s.overrides.push_back(fmt::format("run.rel_error={:.6g}", e[i]));
    s.overrides.push_back(fmt::format("run.rel_error_of=[{}]", names));
    s.run.rel_error = e[i];
    s.run.rel_error_of = o.theta_of;
    bases[o.frequencies[i]] = s;
  }
  return bases;
}

std::vector<ScanTask> scan_tasks(const ScanOptions& o, const std::vector<ScanPoint>& points, const std::map<double, Scene>& bases,
                                 ScanStore* store) {
  std::vector<ScanTask> tasks;
  for (const ScanPoint& p : points) {
    const LevelDescriptor* level = find_level(p.level);
    const bool targeted = !bases.empty() && level && level->stochastic;
    tasks.push_back({targeted ? &bases.at(p.frequency) : &o.scene, store, p});
  }
  return tasks;
}

// The text of the settings besides the scene that change a point, stored in the scan file and
// compared on resume (compare/scan_store.hpp).
std::string point_settings(const ScanOptions& o) {
  if (!o.theta_error) return "";
  return fmt::format("--theta-error {:.17g} --theta-of {}", *o.theta_error, fmt::join(o.theta_of, ","));
}

// Every point's scene is parsed before any work, and every level's refusals applied to it, so an
// impossible grid value is refused (exit 2) naming its option, not point by point after hours of
// others (issue 29: --layers 1e9 failed at run time with exit 1, blaming --set).
void validate_grid(const ScanOptions& o) {
  for (const char* scanned : {"grains.layers", "piston.frequency"})
    for (const std::string& s : o.scene.overrides)
      if (s.rfind(scanned, 0) == 0 && s.find_first_not_of(" \t", std::string(scanned).size()) == s.find('=', 0))
        throw InputError("--set", scanned, fmt::format("is what the scan's {} sets at each point; allowed: give the values "
                                                       "with {}, not --set",
                                                       std::string(scanned) == "grains.layers" ? "--layers" : "--freq",
                                                       std::string(scanned) == "grains.layers" ? "--layers" : "--freq"));
  const std::size_t points = o.layers.size() * o.frequencies.size() * o.levels.size();
  if (points > max_range_values)
    throw InputError("command line", "--layers/--freq",
                     fmt::format("the grid holds {} points ({} n x {} f x {} levels); allowed: at most {}", points,
                                 o.layers.size(), o.frequencies.size(), o.levels.size(), max_range_values));
  for (double n : o.layers)
    for (double f : o.frequencies) {
      Scene s;
      try {
        s = ScanPoint{{}, n, f}.scene(o.scene);
        for (const std::string& level : o.levels) {
          const LevelDescriptor& l = *find_level(level);
          if (l.refuse_unusable_laws) l.refuse_unusable_laws(s);
          l.refuse_if_too_large(s, physical_memory_bytes());
        }
      } catch (const InputError& e) {
        const bool layers = e.key() == "grains.layers", freq = e.key() == "piston.frequency";
        if (!layers && !freq) throw;
        throw InputError("command line", layers ? "--layers" : "--freq",
                         fmt::format("the point n = {:g}, f = {:g} Hz: {} {}", n, f, e.key(), e.problem()));
      }
    }
}

}  // namespace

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
  if (o.theta_error && o.frequencies.size() < 2)
    throw InputError("--theta-error", "theta-error", "needs two or more frequencies (--freq) to fit theta");
  validate_grid(o);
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
  const ScanSummary s = bases.empty()
                            ? execute_scan(o.scene, points, store, solver_for, o.common.threads, progress, interrupt.flag())
                            : execute_tasks(scan_tasks(o, points, bases, &store), solver_for, o.common.threads, progress,
                                            interrupt.flag());
  std::vector<Result> all;
  for (auto& [k, r] : store.results()) all.push_back(r);
  const auto fits = fit_exponents(all);
  store.set_fits(fits);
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
