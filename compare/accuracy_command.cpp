// `vgas accuracy SCENE`: what each level's accuracy costs in time. Each level runs a ladder of
// settings of one accuracy knob; every run reports its pressure with its own error, its deviation
// from the reference (the most precise particle run) and its wall time.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>

#include "compare/commands.hpp"
#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/levels.hpp"
#include "core/result_io.hpp"
#include "core/scene_io.hpp"

namespace vgas::compare {
namespace {

struct Rung {
  std::string level, knob, value;
  Result result;
};

// The knob each level is refined in, and its ladder (coarse to fine).
std::vector<std::pair<std::string, std::vector<std::string>>> ladder(const std::string& level) {
  if (level == "particles") return {{"run.cycles", {"10", "20", "40", "80", "160"}}};
  if (level == "dsmc") return {{"dsmc.sim_per_real", {"1", "2", "4", "8"}}};
  return {{"hydro.cells", {"25", "50", "100", "200", "400"}}};
}

}  // namespace

int run_accuracy(const AccuracyOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  std::vector<Rung> rungs;
  Progress progress = Progress::for_stderr(o.common.quiet, "accuracy");
  int total = 0;
  for (auto& level : o.levels)
    for (auto& [knob, values] : ladder(level)) total += static_cast<int>(values.size());
  progress.set_total(total, "runs");
  for (auto& level : o.levels)
    for (auto& [knob, values] : ladder(level))
      for (auto& v : values) {
        std::vector<std::string> overrides = o.scene.overrides;
        overrides.push_back(knob + "=" + v);
        if (knob == "run.cycles") overrides.push_back("run.batches=10");
        const Scene s = parse_scene(o.scene.source_text, o.scene.source_file, overrides);
        try {
          Progress quiet;
          rungs.push_back({level, knob, v, solver_for(level)(s, RunControl{}, quiet)});
        } catch (const std::exception& e) {
          progress.message(fmt::format("{} {}={} failed: {}", level, knob, v, e.what()));
        }
        progress.add(1);
      }
  progress.finish();
  // Reference: the most precise particle run, else the last run of the first level.
  const Result* ref = nullptr;
  for (auto& r : rungs)
    if (r.level == "particles") ref = &r.result;
  if (!ref && !rungs.empty()) ref = &rungs.back().result;
  const Estimate Pref = ref ? ref->get("P") : Estimate{};

  CsvTable t({"level", "knob", "value", "P", "P_stderr", "relative_stderr", "relative_deviation_from_reference", "wall_s"});
  std::string md = fmt::format("# Accuracy against cost on {}\n\nReference: the most precise particle run, P = {:.5g} ± {:.2g} N/m.\n\n"
                               "| level | knob | value | P (N/m) | own relative error | deviation from reference | wall time (s) |\n"
                               "|---|---|---|---|---|---|---|\n",
                               o.scene.source_file, Pref.value, Pref.stderr_);
  std::string data;
  std::map<std::string, int> block_of;
  std::string plots;
  for (auto& r : rungs) {
    const Estimate P = r.result.get("P");
    const double rel = P.stderr_ / P.value, dev = std::abs(P.value / Pref.value - 1);
    t.row({r.level, r.knob, r.value, CsvTable::num(P.value), CsvTable::num(P.stderr_), CsvTable::num(rel), CsvTable::num(dev),
           CsvTable::num(r.result.cost.wall_s)});
    md += fmt::format("| {} | {} | {} | {:.5g} ± {:.2g} | {:.2g} | {:.2g} | {:.3g} |\n", r.level, r.knob, r.value, P.value, P.stderr_,
                      rel, dev, r.result.cost.wall_s);
  }
  for (auto& level : o.levels) {
    data += fmt::format("# {}: wall_s relative_error (own stderr, or the change to the finest rung for a deterministic level)\n", level);
    const Rung* finest = nullptr;
    for (auto& r : rungs)
      if (r.level == level) finest = &r;
    for (auto& r : rungs) {
      if (r.level != level) continue;
      const Estimate P = r.result.get("P");
      double err = P.stderr_ / P.value;
      if (!(err > 0) && finest && &r != finest) err = std::abs(P.value / finest->result.get("P").value - 1);
      if (err > 0 && std::isfinite(err)) data += fmt::format("{} {}\n", CsvTable::num(r.result.cost.wall_s), CsvTable::num(err));
    }
    data += "\n\n";
    plots += fmt::format("{}{} index {} using 1:2 with linespoints title '{}'", block_of.empty() ? "plot " : ", ",
                         gp_quote(o.out_dir + "/accuracy.dat"), block_of.size(), level);
    block_of[level] = static_cast<int>(block_of.size());
  }
  t.write(o.out_dir + "/accuracy.csv");
  write_text_file_atomic(o.out_dir + "/accuracy.dat", data);
  render_figure(o.out_dir + "/accuracy",
                "set title 'error of P against wall time'\nset logscale xy\nset xlabel 'wall time (s)'\n"
                "set ylabel 'relative error of P'\nset grid\n" + plots + "\n");
  md += "\nThe particle and DSMC errors are their own batch-mean standard errors; the hydro error is the change to its "
        "finest grid (discretisation), its deviation from the reference is the model error.\n";
  write_text_file_atomic(o.out_dir + "/accuracy.md", md);
  fmt::print("{}\nfiles: {}/accuracy.csv accuracy.md accuracy.png\n", md, o.out_dir);
  return 0;
}

}  // namespace vgas::compare
