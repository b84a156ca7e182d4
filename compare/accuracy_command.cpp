// `vgas accuracy SCENE [--levels ...] [--observables ...]`: what each level's accuracy costs in
// time (issue 13). Every knob that sets a level's error (compare/accuracy_knobs.hpp) is turned one
// at a time from the scene's setting, with the settings the knob holds; every run reports each
// observable with its own error, its change to the knob's finest setting and its deviation from the
// reference (the most precise particle run), with its wall time. The error budget at each level's
// default takes the error apart (compare/accuracy_budget.hpp). Figures: error against wall time,
// log-log, one curve per knob and level, one figure per observable.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "compare/accuracy_budget.hpp"
#include "compare/commands.hpp"
#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "core/result_io.hpp"
#include "core/scene_io.hpp"

namespace vgas::compare {
namespace {

// A level of the exact dynamics (the particle level): the reference of the study.
bool is_exact(const std::string& level) {
  const LevelDescriptor* l = find_level(level);
  return l && l->exact_dynamics;
}

struct LevelSweep {
  std::string level;
  std::vector<std::pair<Knob, std::vector<KnobRun>>> knobs;
  const Result* scene_default = nullptr;
};

std::string pct(double x) { return std::isfinite(x) ? fmt::format("{:.2g}%", 100 * x) : "–"; }

// The knob's settings held along its ladder, for the table, the CSV and the figure's key: "" when none.
std::string held_text(const Knob& k, const char* separator) {
  std::string out;
  for (auto& h : k.held) out += (out.empty() ? "" : separator) + h;
  return out;
}

// The knob as a reader sees it: its key and, when it holds other settings, which.
std::string knob_title(const Knob& k) { return k.held.empty() ? k.key : fmt::format("{} ({} held)", k.key, held_text(k, ", ")); }

// The level's own error of one run for the figure: its statistical error and its change to the
// knob's finest setting, in quadrature (the finest run: its own error only).
double own_total(const RungError& e) {
  const double a = std::isfinite(e.own) ? e.own : 0.0, b = std::isfinite(e.to_finest) ? e.to_finest : 0.0;
  return std::hypot(a, b);
}

ErrorBudget budget_of(const LevelSweep& sweep, const Result* reference, const std::string& observable) {
  ErrorBudget b;
  if (!sweep.scene_default) return b;
  const Result& def = *sweep.scene_default;
  const RungError self = rung_error(def, def, reference, observable);
  b.statistical = self.own;
  double budget_sigma = std::isfinite(self.own) ? self.own : 0.0;
  for (auto& [knob, runs] : sweep.knobs) {
    if (runs.empty()) continue;
    if (knob.kind == KnobKind::transient) {
      const RungError e = rung_error(def, runs.back().result, reference, observable);
      b.transient = e.to_finest > 2 * e.to_finest_sigma ? e.to_finest : 0.0;
    }
    if (knob.kind != KnobKind::discretisation) continue;
    RungError e = rung_error(def, runs.back().result, reference, observable);
    const Convergence c = convergence(knob, runs, observable);
    if (c.extrapolated && c.resolved && std::isfinite(e.value)) e.to_finest = std::abs(e.value / *c.extrapolated - 1);
    const double d = e.to_finest > 2 * e.to_finest_sigma || observable == "profile" ? e.to_finest : 0.0;
    if (std::isfinite(d) && !(d <= b.discretisation)) b.discretisation = d, b.discretisation_knob = knob.key;
  }
  if (reference) {
    const double sigma = std::isfinite(self.to_reference_sigma) ? self.to_reference_sigma : budget_sigma;
    const double explained = std::hypot(2 * sigma, std::isfinite(b.discretisation) ? b.discretisation : 0.0);
    b.model = self.to_reference > explained ? self.to_reference : 0.0;
  }
  return b;
}

}  // namespace

int run_accuracy(const AccuracyOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  Progress progress = Progress::for_stderr(o.common.quiet, "accuracy");
  std::vector<LevelSweep> sweeps;
  const Scene base = parse_scene(o.scene.source_text, o.scene.source_file, o.scene.overrides, scene_sections());
  int total = 0;
  for (auto& level : o.levels)
    for (auto& k : accuracy_knobs(level, base)) total += static_cast<int>(k.values.size());
  progress.set_total(total, "runs");
  // Ctrl-C or SIGTERM: the run under way is dropped (a run cut short would be taken for a cheap
  // setting), no more start, and the tables and figures are made of the runs finished (issue 29).
  InterruptGuard interrupt;
  int finished = 0;

  // The scene's default run of each level is run once and shared by all of its knobs.
  std::map<std::string, Result> defaults;
  for (auto& level : o.levels) {
    LevelSweep sweep{level, {}, nullptr};
    for (auto& knob : accuracy_knobs(level, base)) {
      std::vector<KnobRun> runs;
      for (auto& v : knob.values) {
        if (interrupt.fired()) break;
        const bool is_default = v == knob.scene_value;
        try {
          if (is_default && defaults.count(level)) {
            runs.push_back({v, defaults.at(level)});
          } else {
            std::vector<std::string> overrides = o.scene.overrides;
            overrides.insert(overrides.end(), knob.held.begin(), knob.held.end());
            overrides.push_back(knob.key + "=" + (knob.key == "hydro.model" ? "\"" + v + "\"" : v));
            const Scene s = parse_scene(o.scene.source_text, o.scene.source_file, overrides, scene_sections());
            Progress quiet;
            RunControl control;
            control.cancelled = interrupt.flag();
            Result r = solver_for(level)(s, control, quiet);
            if (interrupt.fired()) break;
            runs.push_back({v, std::move(r)});
            if (is_default) defaults[level] = runs.back().result;
          }
          ++finished;
        } catch (const std::exception& e) {
          progress.message(fmt::format("{} {}={} failed: {}", level, knob_title(knob), v, e.what()));
        }
        progress.add(1);
      }
      sweep.knobs.emplace_back(knob, std::move(runs));
    }
    sweeps.push_back(std::move(sweep));
  }
  progress.finish();
  for (auto& sweep : sweeps)
    if (defaults.count(sweep.level)) sweep.scene_default = &defaults.at(sweep.level);

  // Reference: the particle run (the exact dynamics) with the most measured cycles (least noise).
  const Result* ref = nullptr;
  for (auto& sweep : sweeps)
    for (auto& [knob, runs] : sweep.knobs)
      if (is_exact(sweep.level) && knob.key == "run.cycles" && !runs.empty()) ref = &runs.back().result;

  std::vector<std::string> header{"level", "knob", "kind", "value", "held", "scene_default", "wall_s"};
  for (auto& ob : o.observables)
    for (auto col : {"value", "own_relative_error", "change_to_finest", "change_to_finest_sigma", "deviation_from_reference"})
      header.push_back(ob + "_" + col);
  CsvTable csv(header);
  std::string md = fmt::format("# What accuracy costs on {}\n\nReference: the particle run with the most cycles{}.\n"
                               "Relative errors: own = the run's standard error; to finest = the change to the knob's finest "
                               "setting (± its standard error); to reference = the deviation from the reference. "
                               "profile = the distance of n(z) (docs/compare.md). A knob shown with \"(key=value held)\" "
                               "runs every rung with that setting, so another setting does not follow it.\n",
                               o.scene.source_file, ref ? fmt::format(" (P = {:.5g} ± {:.2g} N/m)", ref->get(obs::pressure).value, ref->get(obs::pressure).stderr_) : " (none: particles not run)");
  std::map<std::string, std::string> data;  // per observable: gnuplot blocks
  std::map<std::string, std::string> plots, reference_plots;  // per observable: the two panels' plot commands
  std::map<std::string, int> points;  // per observable: points with a finite error (none: no figure)
  std::map<std::string, int> reference_points;  // per observable: points with a distance to the reference
  std::map<std::string, std::pair<double, double>> y_range;  // per observable: the errors' range, both panels
  for (auto& ob : o.observables) y_range[ob] = {INFINITY, 0.0};
  int block = 0;
  // A curve's colour is its knob's place in its level, its dash its level's: the 14 curves of three
  // levels stay distinct with gnuplot's 8 colours.
  int level_index = 0;
  for (auto& sweep : sweeps) {
    ++level_index;
    int knob_index = 0;
    md += fmt::format("\n## {}\n\n| knob | kind | value | wall (s) |", sweep.level);
    for (auto& ob : o.observables) md += fmt::format(" {} own | {} to finest | {} to reference |", ob, ob, ob);
    md += "\n|---|---|---|---|";
    for (std::size_t i = 0; i < o.observables.size(); ++i) md += "---|---|---|";
    md += "\n";
    for (auto& [knob, runs] : sweep.knobs) {
      if (runs.empty()) continue;
      const Result& finest = runs.back().result;
      for (auto& ob : o.observables)
        data[ob] += fmt::format("# {} {}: wall_s own_error value error_to_reference\n", sweep.level, knob_title(knob));
      for (auto& run : runs) {
        std::vector<std::string> row{sweep.level, knob.key, kind_name(knob.kind), run.value, held_text(knob, ";"),
                                     run.value == knob.scene_value ? "1" : "0", CsvTable::num(run.result.cost.wall_s)};
        md += fmt::format("| {} | {} | {}{} | {:.3g} |", knob_title(knob), kind_name(knob.kind), run.value,
                          run.value == knob.scene_value ? " (default)" : "", run.result.cost.wall_s);
        for (auto& ob : o.observables) {
          const RungError e = rung_error(run.result, finest, ref, ob);
          row.insert(row.end(), {CsvTable::num(e.value), CsvTable::num(e.own), CsvTable::num(e.to_finest),
                                 CsvTable::num(e.to_finest_sigma), CsvTable::num(e.to_reference)});
          md += fmt::format(" {} | {}{} | {} |", pct(e.own), pct(e.to_finest),
                            std::isfinite(e.to_finest_sigma) && &run.result != &finest ? " ± " + pct(e.to_finest_sigma) : "",
                            pct(e.to_reference));
          const double err = ob == "profile" ? e.to_finest : own_total(e);
          // Beside its own convergence, every rung's distance to the reference: a level whose
          // own error is small can still be far from the exact answer (issue 28).
          const bool own_ok = err > 0 && std::isfinite(err), ref_ok = e.to_reference > 0 && std::isfinite(e.to_reference);
          if (own_ok || ref_ok) {
            data[ob] += fmt::format("{} {} {} {}\n", CsvTable::num(run.result.cost.wall_s), own_ok ? CsvTable::num(err) : "nan",
                                    run.value, ref_ok ? CsvTable::num(e.to_reference) : "nan");
            for (double v : {own_ok ? err : NAN, ref_ok ? e.to_reference : NAN})
              if (std::isfinite(v)) y_range[ob] = {std::min(y_range[ob].first, v), std::max(y_range[ob].second, v)};
            points[ob] += own_ok;
            reference_points[ob] += ref_ok;
          }
        }
        md += "\n";
        csv.row(row);
      }
      for (auto& ob : o.observables) {
        data[ob] += "\n\n";
        // Column 2 (own error) in the left panel, 4 (error to the reference) in the right one.
        for (auto [column, plot] : {std::pair{2, &plots[ob]}, std::pair{4, &reference_plots[ob]}})
          *plot += fmt::format("{}{} index {} using 1:{} with linespoints lc {} dt {} title {} noenhanced",
                               plot->empty() ? "plot " : ", ", gp_quote(o.out_dir + "/accuracy_" + ob + ".dat"), block, column,
                               knob_index + 1, level_index, gp_quote(sweep.level + " " + knob_title(knob)));
      }
      ++block;
      ++knob_index;
      for (auto& ob : o.observables) {
        const Convergence c = convergence(knob, runs, ob);
        if (c.observed_order)
          md += fmt::format("\n{} {}: observed order {:.2g} on the three finest settings{}{}.\n", knob.key, ob, *c.observed_order,
                            c.resolved ? "" : " (the finest difference is within 2 standard errors: not resolved)",
                            c.extrapolated ? fmt::format("; extrapolated with order {:g}: {:.5g}", *knob.order, *c.extrapolated) : "");
      }
      md += "\n";
    }
  }

  md += "\n## Errors taken apart at each level's default\n\n"
        "Relative errors; a transient, discretisation or model error is counted only beyond 2 standard errors of the "
        "difference (else 0); discretisation: the largest over the level's discretisation knobs, against the "
        "extrapolated value where the order is known and the finest differences are resolved; model: the deviation from "
        "the reference beyond what the level's own errors explain.\n\n"
        "| level | observable | statistical | transient | discretisation (knob) | model | dominant |\n|---|---|---|---|---|---|---|\n";
  for (auto& sweep : sweeps)
    for (auto& ob : o.observables) {
      const bool reference = is_exact(sweep.level);
      const ErrorBudget b = budget_of(sweep, reference ? nullptr : ref, ob);
      md += fmt::format("| {} | {} | {} | {} | {}{} | {} | {} |\n", sweep.level, ob, pct(b.statistical), pct(b.transient),
                        pct(b.discretisation), b.discretisation > 0 ? " (" + b.discretisation_knob + ")" : "",
                        reference ? "0 (the reference)" : pct(b.model), b.dominant());
    }

  csv.write(o.out_dir + "/accuracy.csv");
  for (auto& ob : o.observables) {
    write_text_file_atomic(o.out_dir + "/accuracy_" + ob + ".dat", data[ob]);
    // A scene without what the observable needs (e.g. no profiles for "profile") has no point to draw:
    // gnuplot would fail on a plot of empty blocks, so the table says so instead.
    if (plots[ob].empty() || !points[ob]) {
      md += fmt::format("\nNo figure for {}: no run gave it a finite error.\n", ob);
      continue;
    }
    // Both panels on the same decades, so that the eye compares them.
    const double lo = std::pow(10.0, std::floor(std::log10(y_range[ob].first))),
                 hi = std::max(10 * lo, std::pow(10.0, std::ceil(std::log10(y_range[ob].second))));
    std::string panels = fmt::format(
        // Decades as powers of ten (gnuplot's default '%h' printed "1.000000" on a log axis).
        "set logscale xy\nset format x '10^{{%L}}'\nset format y '10^{{%L}}'\nset yrange [{:g}:{:g}]\n"
        "set xlabel 'wall time (s)'\nset ylabel {} noenhanced\nset grid\n"
        "set title 'own error: statistical and the change to the finest setting'\n",
        lo, hi, gp_quote("relative error of " + ob));
    // Without a reference run (particles not run) only the own error can be drawn.
    if (reference_points[ob] > 0)
      // The right panel is wider by the key's room, so the two plot areas come out alike.
      panels = fmt::format("set multiplot title {} noenhanced\n{}unset key\nset size 0.4,0.94\nset origin 0,0\n{}\n"
                           "set title {}\nset key outside right\nset size 0.6,0.94\nset origin 0.4,0\n{}\nunset multiplot\n",
                           gp_quote("error of " + ob + " against wall time"), panels, plots[ob],
                           gp_quote("against the reference: the particle run with the most cycles"), reference_plots[ob]);
    else
      panels += "set key outside right\n" + plots[ob] + "\n";
    render_figure(o.out_dir + "/accuracy_" + ob, panels, reference_points[ob] > 0 ? 1600 : 1100, 650);
  }
  if (interrupt.fired())
    md = fmt::format("**Interrupted ({}): {} of the {} runs finished; the tables hold only those.**\n\n", interrupt_signal_name(),
                     finished, total) + md;
  write_text_file_atomic(o.out_dir + "/accuracy.md", md);
  fmt::print("{}\nfiles: {}/accuracy.csv accuracy.md accuracy_<observable>.png\n", md, o.out_dir);
  if (interrupt.fired()) {
    fmt::print(stderr, "vgas: interrupted: the {} runs finished of {} are in {}/accuracy.md and accuracy.csv\n", finished, total,
               o.out_dir);
    return 1;
  }
  return 0;
}

}  // namespace vgas::compare
