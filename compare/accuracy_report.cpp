#include "compare/accuracy_report.hpp"

#include <fmt/core.h>

#include "compare/gnuplot.hpp"
#include "core/io/result_io.hpp"

namespace vgas::compare {
namespace {

// A level of the exact dynamics (the particle level): the reference of the study.
bool is_exact(const std::string& level) {
  const LevelDescriptor* l = find_level(level);
  return l && l->exact_dynamics;
}

std::string pct(double x) { return std::isfinite(x) ? fmt::format("{:.2g}%", 100 * x) : "–"; }

// The level's own error of one run for the figure: its statistical error and its change to the
// knob's finest setting, in quadrature (the finest run: its own error only).
double own_total(const RungError& e) {
  const double a = std::isfinite(e.own) ? e.own : 0.0, b = std::isfinite(e.to_finest) ? e.to_finest : 0.0;
  return std::hypot(a, b);
}

std::vector<std::string> csv_header(const std::vector<std::string>& observables) {
  std::vector<std::string> header{"level", "knob", "kind", "value", "held", "scene_default", "wall_s"};
  for (auto& ob : observables)
    for (auto col : {"value", "own_relative_error", "change_to_finest", "change_to_finest_sigma", "deviation_from_reference"})
      header.push_back(ob + "_" + col);
  return header;
}

std::string report_head(const std::string& scene_file, const Result* ref) {
  return fmt::format("# What accuracy costs on {}\n\nReference: the particle run with the most cycles{}.\n"
                     "Relative errors: own = the run's standard error; to finest = the change to the knob's finest "
                     "setting (± its standard error); to reference = the deviation from the reference. "
                     "profile = the distance of n(z) (docs/compare.md). A knob shown with \"(key=value held)\" "
                     "runs every rung with that setting, so another setting does not follow it.\n",
                     scene_file, ref ? fmt::format(" (P = {:.5g} ± {:.2g} N/m)", ref->get(obs::pressure).value, ref->get(obs::pressure).stderr_) : " (none: particles not run)");
}

// The gnuplot commands of one observable's figure around its plot commands: log-log on decades,
// the own error on the left, the distance to the reference (when there is one) on the right.
std::string figure_commands(const std::string& observable, const std::string& plot, const std::string& reference_plot,
                            double y_min, double y_max, bool with_reference) {
  // Both panels on the same decades, so that the eye compares them.
  const double lo = std::pow(10.0, std::floor(std::log10(y_min))), hi = std::max(10 * lo, std::pow(10.0, std::ceil(std::log10(y_max))));
  std::string panels = fmt::format(
      // Decades as powers of ten (gnuplot's default '%h' printed "1.000000" on a log axis).
      "set logscale xy\nset format x '10^{{%L}}'\nset format y '10^{{%L}}'\nset yrange [{:g}:{:g}]\n"
      "set xlabel 'wall time (s)'\nset ylabel {} noenhanced\nset grid\n"
      "set title 'own error: statistical and the change to the finest setting'\n",
      lo, hi, gp_quote("relative error of " + observable));
  // Without a reference run (particles not run) only the own error can be drawn.
  if (!with_reference) return panels + "set key outside right\n" + plot + "\n";
  // The right panel is wider by the key's room, so the two plot areas come out alike.
  return fmt::format("set multiplot title {} noenhanced\n{}unset key\nset size 0.4,0.94\nset origin 0,0\n{}\n"
                     "set title {}\nset key outside right\nset size 0.6,0.94\nset origin 0.4,0\n{}\nunset multiplot\n",
                     gp_quote("error of " + observable + " against wall time"), panels, plot,
                     gp_quote("against the reference: the particle run with the most cycles"), reference_plot);
}

// The reference: the particle run (the exact dynamics) with the most measured cycles (least
// noise); nullptr when the particles were not run.
const Result* reference_run(const std::vector<LevelSweep>& sweeps) {
  const Result* ref = nullptr;
  for (auto& sweep : sweeps)
    for (auto& [knob, runs] : sweep.knobs)
      if (is_exact(sweep.level) && knob.key == "run.cycles" && !runs.empty()) ref = &runs.back().result;
  return ref;
}

}  // namespace

AccuracyReport::AccuracyReport(const AccuracyOptions& options, const std::vector<LevelSweep>& sweeps)
    : options_(options),
      reference_(reference_run(sweeps)),
      csv_(csv_header(options.observables)),
      md_(report_head(options.scene.source_file, reference_)) {
  for (auto& ob : options_.observables) figures_[ob];
  for (auto& sweep : sweeps) add_level(sweep);
  add_budgets(sweeps);
}

void AccuracyReport::add_level(const LevelSweep& sweep) {
  // A curve's colour is its knob's place in its level, its dash its level's: the 14 curves of three
  // levels stay distinct with gnuplot's 8 colours.
  ++level_index_;
  int knob_index = 0;
  md_ += fmt::format("\n## {}\n\n| knob | kind | value | wall (s) |", sweep.level);
  for (auto& ob : options_.observables) md_ += fmt::format(" {} own | {} to finest | {} to reference |", ob, ob, ob);
  md_ += "\n|---|---|---|---|";
  for (std::size_t i = 0; i < options_.observables.size(); ++i) md_ += "---|---|---|";
  md_ += "\n";
  for (auto& [knob, runs] : sweep.knobs) {
    if (runs.empty()) continue;
    add_knob(sweep.level, knob, runs, knob_index);
    ++block_;
    ++knob_index;
  }
}

void AccuracyReport::add_knob(const std::string& level, const Knob& knob, const std::vector<KnobRun>& runs, int knob_index) {
  const Result& finest = runs.back().result;
  for (auto& ob : options_.observables)
    figures_[ob].data += fmt::format("# {} {}: wall_s own_error value error_to_reference\n", level, knob_title(knob));
  for (auto& run : runs) add_run(level, knob, run, finest);
  add_curves(level, knob, knob_index);
  add_convergence(knob, runs);
  md_ += "\n";
}

void AccuracyReport::add_run(const std::string& level, const Knob& knob, const KnobRun& run, const Result& finest) {
  std::vector<std::string> row{level, knob.key, kind_name(knob.kind), run.value, held_text(knob, ";"),
                               run.value == knob.scene_value ? "1" : "0", CsvTable::num(run.result.cost.wall_s)};
  md_ += fmt::format("| {} | {} | {}{} | {:.3g} |", knob_title(knob), kind_name(knob.kind), run.value,
                     run.value == knob.scene_value ? " (default)" : "", run.result.cost.wall_s);
  for (auto& ob : options_.observables) {
    const RungError e = rung_error(run.result, finest, reference_, ob);
    row.insert(row.end(), {CsvTable::num(e.value), CsvTable::num(e.own), CsvTable::num(e.to_finest),
                           CsvTable::num(e.to_finest_sigma), CsvTable::num(e.to_reference)});
    md_ += fmt::format(" {} | {}{} | {} |", pct(e.own), pct(e.to_finest),
                       std::isfinite(e.to_finest_sigma) && &run.result != &finest ? " ± " + pct(e.to_finest_sigma) : "",
                       pct(e.to_reference));
    const double err = ob == "profile" ? e.to_finest : own_total(e);
    // Beside its own convergence, every rung's distance to the reference: a level whose own error
    // is small can still be far from the exact answer (issue 28).
    const bool own_ok = err > 0 && std::isfinite(err), ref_ok = e.to_reference > 0 && std::isfinite(e.to_reference);
    if (!own_ok && !ref_ok) continue;
    Figure& f = figures_[ob];
    f.data += fmt::format("{} {} {} {}\n", CsvTable::num(run.result.cost.wall_s), own_ok ? CsvTable::num(err) : "nan", run.value,
                          ref_ok ? CsvTable::num(e.to_reference) : "nan");
    for (double v : {own_ok ? err : NAN, ref_ok ? e.to_reference : NAN})
      if (std::isfinite(v)) f.y_min = std::min(f.y_min, v), f.y_max = std::max(f.y_max, v);
    f.points += own_ok;
    f.reference_points += ref_ok;
  }
  md_ += "\n";
  csv_.row(row);
}

// The knob's curve on both panels of every observable's figure.
void AccuracyReport::add_curves(const std::string& level, const Knob& knob, int knob_index) {
  for (auto& ob : options_.observables) {
    Figure& f = figures_[ob];
    f.data += "\n\n";
    // Column 2 (own error) in the left panel, 4 (error to the reference) in the right one.
    for (auto [column, plot] : {std::pair{2, &f.plot}, std::pair{4, &f.reference_plot}})
      *plot += fmt::format("{}{} index {} using 1:{} with linespoints lc {} dt {} title {} noenhanced", plot->empty() ? "plot " : ", ",
                           gp_quote(options_.out_dir + "/accuracy_" + ob + ".dat"), block_, column, knob_index + 1, level_index_,
                           gp_quote(level + " " + knob_title(knob)));
  }
}

void AccuracyReport::add_convergence(const Knob& knob, const std::vector<KnobRun>& runs) {
  for (auto& ob : options_.observables) {
    const Convergence c = convergence(knob, runs, ob);
    if (c.observed_order)
      md_ += fmt::format("\n{} {}: observed order {:.2g} on the three finest settings{}{}.\n", knob.key, ob, *c.observed_order,
                         c.resolved ? "" : " (the finest difference is within 2 standard errors: not resolved)",
                         c.extrapolated ? fmt::format("; extrapolated with order {:g}: {:.5g}", *knob.order, *c.extrapolated) : "");
  }
}

void AccuracyReport::add_budgets(const std::vector<LevelSweep>& sweeps) {
  md_ += "\n## Errors taken apart at each level's default\n\n"
         "Relative errors; a transient, discretisation or model error is counted only beyond 2 standard errors of the "
         "difference (else 0); discretisation: the largest over the level's discretisation knobs, against the "
         "extrapolated value where the order is known and the finest differences are resolved; model: the deviation from "
         "the reference beyond what the level's own errors explain.\n\n"
         "| level | observable | statistical | transient | discretisation (knob) | model | dominant |\n|---|---|---|---|---|---|---|\n";
  for (auto& sweep : sweeps)
    for (auto& ob : options_.observables) {
      const bool reference = is_exact(sweep.level);
      const ErrorBudget b = error_budget(sweep, reference ? nullptr : reference_, ob);
      md_ += fmt::format("| {} | {} | {} | {} | {}{} | {} | {} |\n", sweep.level, ob, pct(b.statistical), pct(b.transient),
                         pct(b.discretisation), b.discretisation > 0 ? " (" + b.discretisation_knob + ")" : "",
                         reference ? "0 (the reference)" : pct(b.model), b.dominant());
    }
}

void AccuracyReport::write_tables_and_figures() {
  csv_.write(options_.out_dir + "/accuracy.csv");
  for (auto& ob : options_.observables) {
    const Figure& f = figures_[ob];
    write_text_file_atomic(options_.out_dir + "/accuracy_" + ob + ".dat", f.data);
    draw(ob, f);
  }
}

void AccuracyReport::draw(const std::string& observable, const Figure& f) {
  // A scene without what the observable needs (e.g. no profiles for "profile") has no point to draw:
  // gnuplot would fail on a plot of empty blocks, so the table says so instead.
  if (f.plot.empty() || !f.points) {
    md_ += fmt::format("\nNo figure for {}: no run gave it a finite error.\n", observable);
    return;
  }
  const bool with_reference = f.reference_points > 0;
  render_figure(options_.out_dir + "/accuracy_" + observable,
                figure_commands(observable, f.plot, f.reference_plot, f.y_min, f.y_max, with_reference), with_reference ? 1600 : 1100, 650);
}

}  // namespace vgas::compare
