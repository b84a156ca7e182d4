#include "compare/scan_outputs.hpp"

#include <fmt/format.h>

#include <set>

#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "core/io/result_io.hpp"

namespace vgas::compare {

void write_points_csv(const std::map<std::string, Result>& results, const std::string& path) {
  std::vector<std::string> header{"level", "layers", "frequency", "V", "N", "complete"};
  const std::vector<std::string>& names = obs::common();
  for (auto& n : names) header.push_back(n), header.push_back(n + "_stderr");
  for (auto n : {"injected", "dissipated"}) header.push_back(std::string("power_") + n), header.push_back(std::string("power_") + n + "_stderr");
  header.push_back("wall_s");
  CsvTable t(header);
  for (auto& [key, r] : results) {
    std::vector<std::string> row{r.level, CsvTable::num(r.scene.grains.layers), CsvTable::num(r.scene.piston.frequency),
                                 CsvTable::num(r.scene.piston_speed()), std::to_string(r.scene.disk_count()),
                                 r.complete ? "1" : "0"};
    for (auto& n : names) {
      const Estimate e = r.get(n);
      row.push_back(CsvTable::num(e.value)), row.push_back(CsvTable::num(e.stderr_));
    }
    for (auto n : {"injected", "dissipated"}) {
      auto it = r.power.find(n);
      const Estimate e = it == r.power.end() ? Estimate{} : it->second;
      row.push_back(CsvTable::num(e.value)), row.push_back(CsvTable::num(e.stderr_));
    }
    row.push_back(CsvTable::num(r.cost.wall_s));
    t.row(row);
  }
  t.write(path);
}

void write_fits_csv(const std::vector<ExponentFit>& fits, const std::string& path) {
  CsvTable t({"level", "layers", "observable", "theta", "theta_stderr", "max_log_residual", "is_power_law", "points"});
  for (auto& f : fits)
    t.row({f.level, CsvTable::num(f.layers), f.observable, CsvTable::num(f.fit.theta), CsvTable::num(f.fit.theta_stderr),
           CsvTable::num(f.fit.max_log_residual), f.fit.is_power_law ? "1" : "0", std::to_string(f.fit.points)});
  t.write(path);
}

ScanFigures draw_scan_figures(const std::map<std::string, Result>& results, const std::vector<ExponentFit>& fits,
                              const std::string& stem, const std::string& title) {
  ScanFigures out;
  std::set<std::string> levels;
  for (auto& [k, r] : results) levels.insert(r.level);
  for (const std::string& level : levels) {
    // P(n) at each f: one data block per f (gnuplot "index").
    std::map<double, std::vector<const Result*>> by_f;
    for (auto& [k, r] : results)
      if (r.level == level) by_f[r.scene.piston.frequency].push_back(&r);
    std::string data;
    std::string plots;
    int block = 0;
    for (auto& [f, list] : by_f) {
      std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->scene.grains.layers < b->scene.grains.layers; });
      data += fmt::format("# f = {:g} Hz: n P P_stderr complete\n", f);
      for (auto* r : list) {
        const Estimate p = r->get(obs::pressure);
        data += fmt::format("{} {} {} {}\n", CsvTable::num(r->scene.grains.layers), CsvTable::num(p.value),
                            CsvTable::num(p.stderr_), r->complete ? 1 : 0);
      }
      data += "\n\n";
      plots += fmt::format("{}{} index {} using 1:2:3 with yerrorlines title {}", block ? ", " : "plot ",
                           gp_quote(stem + "_" + level + "_P.dat"), block, gp_quote(fmt::format("{:g} Hz", f)));
      ++block;
    }
    if (block > 0) {
      write_text_file_atomic(stem + "_" + level + "_P.dat", data);
      const std::string cmds = fmt::format(
          "set title {} noenhanced\nset xlabel 'layers n'\nset ylabel 'P (N/m)'\nset key outside right\nset grid\n{}\n",
          gp_quote(title + " (" + level + ")"), plots);
      out.rendered &= render_figure(stem + "_" + level + "_P", cmds);
      out.files.push_back(stem + "_" + level + "_P.png");
    }
    // theta(n): one block per observable, only points with a power law.
    std::string tdata, tplots;
    int tb = 0, theta_rows = 0;
    const std::vector<std::pair<std::string, std::string>> shown{{"T_total", "T"}, {"N_c", "N_c"}, {"dI", "ΔI"}, {"P", "P"}};
    for (auto& [name, label] : shown) {
      tdata += fmt::format("# {}: n theta theta_stderr\n", name);
      int rows = 0;
      for (auto& f : fits)
        if (f.level == level && f.observable == name && f.fit.is_power_law)
          tdata += fmt::format("{} {} {}\n", CsvTable::num(f.layers), CsvTable::num(f.fit.theta),
                               CsvTable::num(f.fit.theta_stderr)), ++rows;
      theta_rows += rows;
      if (rows == 0) tdata += "NaN NaN NaN\n";
      tdata += "\n\n";
      tplots += fmt::format("{}{} index {} using 1:2:3 with yerrorlines title {}", tb ? ", " : "plot ",
                            gp_quote(stem + "_" + level + "_theta.dat"), tb, gp_quote(label));
      ++tb;
    }
    write_text_file_atomic(stem + "_" + level + "_theta.dat", tdata);
    // No theta at all (one frequency per n, or no power law anywhere): nothing to draw, and
    // gnuplot would fail on the empty range (a one-n scan left an empty PNG).
    if (theta_rows == 0) continue;
    const std::string tcmds = fmt::format(
        "set title {} noenhanced\nset xlabel 'layers n'\nset ylabel 'θ'\nset yrange [-0.5:3]\nset grid\n"
        "set key outside right\n{}\n", gp_quote("θ(n): X ∝ V^θ, " + title + " (" + level + ")"), tplots);
    out.rendered &= render_figure(stem + "_" + level + "_theta", tcmds);
    out.files.push_back(stem + "_" + level + "_theta.png");
  }
  return out;
}

}  // namespace vgas::compare
