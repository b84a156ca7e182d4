// `vgas closure SCENE`: the continuum level's constitutive relations tested a priori against the
// fields a counting level measures (compare/closure_test.hpp, docs/closure.md).
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <mutex>

#include "compare/closure_report.hpp"
#include "compare/commands.hpp"
#include "compare/interrupt.hpp"
#include "compare/job_batches.hpp"
#include "compare/levels.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {
namespace {

// The scene with its closure fields asked for: the scene's own [measure] closure, or P windows.
Scene with_closure_fields(const Scene& s, int phase_bins) {
  if (s.measure.closure) return s;
  std::vector<std::string> overrides = s.overrides;
  overrides.push_back(fmt::format("measure.closure.phase_bins={}", phase_bins));
  return parse_scene(s.source_text, s.source_file, overrides, scene_sections());
}

// The continuum level whose closures are tested, once every level of --levels is found to measure
// the closure fields.
const LevelDescriptor& continuum_level(const ClosureOptions& o) {
  const LevelDescriptor* continuum = closure_level();
  if (!continuum) throw InputError("closure", "--levels", "no registered level declares continuum closures");
  std::vector<std::string> measuring;
  for (const LevelDescriptor& d : registered_levels())
    if (d.measures_closure_fields) measuring.push_back(d.name);
  for (const auto& level : o.levels)
    if (std::find(measuring.begin(), measuring.end(), level) == measuring.end())
      throw InputError("closure", "--levels",
                       fmt::format("{} does not measure the closure fields (docs/closure.md); allowed: {}", level,
                                   fmt::join(measuring, ", ")));
  return *continuum;
}

// What the runs gave: the counting levels' results (with closure fields), the continuum model's
// own (for its P against theirs), and the levels that failed, with why.
struct ClosureRuns {
  std::map<std::string, Result> measured, model;
  std::map<std::string, std::string> failures;
};

// `solve` on the scene with its progress line; the interrupt stops it at its next cycle end.
Result run_level(const SolveFunction& solve, const std::string& name, const Scene& scene, bool quiet,
                 const InterruptGuard& interrupt) {
  Progress progress = Progress::for_stderr(quiet, name);
  RunControl control;
  control.cancelled = interrupt.flag();
  Result r = solve(scene, control, progress);
  progress.finish();
  return r;
}

// The counting levels and the continuum model side by side (one thread each, up to --threads).
ClosureRuns run_levels(const ClosureOptions& o, const Scene& scene, const LevelDescriptor& continuum,
                       const InterruptGuard& interrupt) {
  ClosureRuns runs;
  std::mutex m;
  // `model`: the continuum level, kept as it is; a counting level is kept only with closure fields.
  auto job = [&](const std::string& level, bool model) -> std::function<void()> {
    return [&, level, model] {
      try {
        Result r = run_level(model ? continuum.solve : solver_for(level), level, scene, o.common.quiet, interrupt);
        std::lock_guard lock(m);
        if (model) runs.model[level] = std::move(r);
        else if (r.closure.empty()) runs.failures[level] = "the " + level + " level measured no closure fields";
        else runs.measured[level] = std::move(r);
      } catch (const std::exception& e) {
        std::lock_guard lock(m);
        runs.failures[level] = e.what();
      }
    };
  };
  std::vector<std::function<void()>> jobs;
  for (const auto& level : o.levels) jobs.push_back(job(level, false));
  jobs.push_back(job(continuum.name, true));
  run_in_batches(jobs, o.common.threads);
  return runs;
}

// closure.h5 (the counting levels' results and the closure terms), closure.json, closure.md (also
// printed) and the figures; whether every figure was drawn.
bool write_closure_outputs(const std::string& stem, const Scene& scene, const ClosureTests& tests, const ClosureRuns& runs) {
  std::map<std::string, Result> all = runs.measured;
  for (auto& [level, r] : runs.model) all[level] = r;
  h5::write_file_atomic(stem + ".h5", [&](hid_t file) {
    h5::write_attr(file, "kind", std::string("closure"));
    for (auto& [level, r] : runs.measured) {
      auto g = h5::create_group(file, level);
      write_result(g.id(), r);
    }
    write_closure_terms(file, tests);
  });
  write_json_file(stem + ".json", closure_json(scene, tests, all));
  const std::string md = closure_markdown(scene, tests, all);
  write_text_file_atomic(stem + ".md", md);
  const bool drawn = draw_closure_figures(scene, tests, stem);
  fmt::print("{}", md);
  return drawn;
}

}  // namespace

int run_closure(const ClosureOptions& o) {
  const LevelDescriptor& continuum = continuum_level(o);
  const Scene scene = with_closure_fields(o.scene, o.phase_bins);
  const ContinuumClosures closures = continuum.continuum_closures(scene);
  std::filesystem::create_directories(o.out_dir);

  // Ctrl-C stops the runs at their next cycle end, and the closure test reads what they measured.
  InterruptGuard interrupt;
  const ClosureRuns runs = run_levels(o, scene, continuum, interrupt);
  ClosureTests tests;
  for (const auto& [level, r] : runs.measured) tests[level] = closure_test(r, closures);
  const std::string stem = (std::filesystem::path(o.out_dir) / "closure").string();
  const bool drawn = write_closure_outputs(stem, scene, tests, runs);
  for (const auto& [level, why] : runs.failures) fmt::print(stderr, "vgas: closure: {} failed: {}\n", level, why);
  fmt::print("files: {0}.h5 {0}.json {0}.md {0}_<term>.png {0}_<term>_map.png{1} {0}_walls.png{2}\n", stem,
             runs.measured.size() > 1 ? fmt::format(" {}_<term>_map_<level>.png", stem) : "",
             drawn ? "" : " (some figures failed: see the .gnuplot.log beside them)");
  bool complete = true;
  for (const auto& [level, r] : runs.measured) complete = complete && r.complete;
  if (interrupt.fired()) fmt::print(stderr, "vgas: interrupted: the closure test read what was measured until then\n");
  return runs.failures.empty() && complete && !interrupt.fired() && drawn ? 0 : 1;
}

}  // namespace vgas::compare
