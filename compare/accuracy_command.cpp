// `vgas accuracy SCENE [--levels ...] [--observables ...]`: what each level's accuracy costs in
// time (issue 13). Every knob that sets a level's error (compare/accuracy_knobs.hpp) is turned one
// at a time from the scene's setting, with the settings the knob holds; every run reports each
// observable with its own error, its change to the knob's finest setting and its deviation from the
// reference (the most precise particle run), with its wall time. The error budget at each level's
// default takes the error apart (compare/accuracy_budget.hpp). Figures: error against wall time,
// log-log, one curve per knob and level, one figure per observable.
#include <fmt/core.h>

#include <filesystem>
#include <map>

#include "compare/accuracy_knobs.hpp"
#include "compare/accuracy_report.hpp"
#include "compare/commands.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"

namespace vgas::compare {
namespace {

// Every run of the study: each level's sweeps, and the runs finished.
struct AccuracyRuns {
  std::vector<LevelSweep> sweeps;
  std::map<std::string, Result> defaults;  // each level's run at the scene's settings, shared by its knobs
  int finished = 0;
};

int count_runs(const AccuracyOptions& o, const Scene& base) {
  int total = 0;
  for (auto& level : o.levels)
    for (auto& k : accuracy_knobs(level, base)) total += static_cast<int>(k.values.size());
  return total;
}

// One rung: the scene with the knob at `value` (and the settings it holds), run at `level`.
Result run_rung(const AccuracyOptions& o, const std::string& level, const Knob& knob, const std::string& value,
                const InterruptGuard& interrupt) {
  std::vector<std::string> overrides = o.scene.overrides;
  overrides.insert(overrides.end(), knob.held.begin(), knob.held.end());
  overrides.push_back(knob.key + "=" + (knob.key == "hydro.model" ? "\"" + value + "\"" : value));
  const Scene s = parse_scene(o.scene.source_text, o.scene.source_file, overrides, scene_sections());
  Progress quiet;
  RunControl control;
  control.cancelled = interrupt.flag();
  return solver_for(level)(s, control, quiet);
}

// The knob's ladder at `level`, coarse to fine; the rung at the scene's setting is run once per
// level (`runs.defaults`). A run that fails is said and left out; an interrupt ends the ladder.
std::vector<KnobRun> run_ladder(const AccuracyOptions& o, const std::string& level, const Knob& knob, AccuracyRuns& runs,
                                const InterruptGuard& interrupt, Progress& progress) {
  std::vector<KnobRun> ladder;
  for (auto& v : knob.values) {
    if (interrupt.fired()) break;
    const bool is_default = v == knob.scene_value;
    try {
      if (is_default && runs.defaults.count(level)) {
        ladder.push_back({v, runs.defaults.at(level)});
      } else {
        Result r = run_rung(o, level, knob, v, interrupt);
        if (interrupt.fired()) break;  // a run cut short would be taken for a cheap setting
        ladder.push_back({v, std::move(r)});
        if (is_default) runs.defaults[level] = ladder.back().result;
      }
      ++runs.finished;
    } catch (const std::exception& e) {
      progress.message(fmt::format("{} {}={} failed: {}", level, knob_title(knob), v, e.what()));
    }
    progress.add(1);
  }
  return ladder;
}

// Every level's knobs, one at a time from the scene's settings.
void run_sweeps(const AccuracyOptions& o, const Scene& base, AccuracyRuns& runs, const InterruptGuard& interrupt, Progress& progress) {
  for (auto& level : o.levels) {
    LevelSweep sweep{level, {}, nullptr};
    for (auto& knob : accuracy_knobs(level, base)) sweep.knobs.emplace_back(knob, run_ladder(o, level, knob, runs, interrupt, progress));
    runs.sweeps.push_back(std::move(sweep));
  }
  for (auto& sweep : runs.sweeps)
    if (runs.defaults.count(sweep.level)) sweep.scene_default = &runs.defaults.at(sweep.level);
}

}  // namespace

int run_accuracy(const AccuracyOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  Progress progress = Progress::for_stderr(o.common.quiet, "accuracy");
  const Scene base = parse_scene(o.scene.source_text, o.scene.source_file, o.scene.overrides, scene_sections());
  const int total = count_runs(o, base);
  progress.set_total(total, "runs");
  // Ctrl-C or SIGTERM: the run under way is dropped (a run cut short would be taken for a cheap
  // setting), no more start, and the tables and figures are made of the runs finished (issue 29).
  InterruptGuard interrupt;
  AccuracyRuns runs;
  run_sweeps(o, base, runs, interrupt, progress);
  progress.finish();

  AccuracyReport report(o, runs.sweeps);
  report.write_tables_and_figures();
  std::string md = report.markdown();
  if (interrupt.fired())
    md = fmt::format("**Interrupted ({}): {} of the {} runs finished; the tables hold only those.**\n\n", interrupt_signal_name(),
                     runs.finished, total) + md;
  write_text_file_atomic(o.out_dir + "/accuracy.md", md);
  fmt::print("{}\nfiles: {}/accuracy.csv accuracy.md accuracy_<observable>.png\n", md, o.out_dir);
  if (interrupt.fired()) {
    fmt::print(stderr, "vgas: interrupted: the {} runs finished of {} are in {}/accuracy.md and accuracy.csv\n", runs.finished, total,
               o.out_dir);
    return 1;
  }
  return 0;
}

}  // namespace vgas::compare
