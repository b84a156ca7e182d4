#include "compare/paper_overlays.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <tuple>

#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/levels.hpp"
#include "compare/paper_curves.hpp"
#include "core/io/result_io.hpp"

namespace vgas::compare {
namespace {

// One line style per level, the same in every overlay.
std::string level_style(const std::string& level) {
  const LevelDescriptor* l = find_level(level);
  return l ? l->plot_style : "lw 2";
}

std::vector<std::string> scan_levels(const ScanData& s) {
  std::set<std::string> set;
  for (auto& [k, r] : s.points) set.insert(r.level);
  // The report's order: the registry's (the exact level first), then any other level by name.
  std::vector<std::string> out;
  for (auto& l : registered_levels())
    if (set.count(l.name)) out.push_back(l.name);
  for (auto& l : set)
    if (!find_level(l)) out.push_back(l);
  return out;
}

std::string layout(std::size_t panels) {
  const std::size_t cols = panels <= 1 ? 1 : panels <= 4 ? 2 : panels <= 9 ? 3 : 4;
  const std::size_t rows = (panels + cols - 1) / cols;
  return fmt::format("set multiplot layout {},{} title {{title}} noenhanced\n", rows, cols);  // scan ids hold '_' 
}

// Renders a multiplot; the title replaces {title} in `head`.
bool render_panels(const std::string& stem, std::string head, const std::string& title, const std::string& body, std::size_t panels) {
  head.replace(head.find("{title}"), 7, gp_quote(title));
  const int w = panels <= 1 ? 900 : 1400, h = panels <= 2 ? 650 : panels <= 6 ? 900 : 1200;
  return render_figure(stem, head + body + "unset multiplot\n", w, h);
}

}  // namespace

std::string draw_pressure_overlay(const ScanData& scan, const std::string& stem, const std::string& title) {
  const auto levels = scan_levels(scan);
  std::set<double> fs;
  for (auto& l : levels)
    for (double f : frequencies(scan, l)) fs.insert(f);
  if (levels.size() < 2 || fs.empty()) return "";
  // One data block per (f, level), in that order; gnuplot index = f_index * levels + level_index.
  std::string data, body;
  int block = 0;
  for (double f : fs) {
    body += fmt::format("set title '{:g} Hz'\nset xlabel 'layers n'\nset ylabel 'P (N/m)'\nset grid\nset key top left\nplot ", f);
    for (std::size_t i = 0; i < levels.size(); ++i) {
      data += fmt::format("# f = {:g} Hz, {}: n P P_stderr\n", f, levels[i]);
      for (auto& [n, p] : layer_curve(scan, levels[i], f))
        data += fmt::format("{} {} {}\n", CsvTable::num(n), CsvTable::num(p.value), CsvTable::num(error_or_zero(p)));
      data += "nan nan nan\n\n\n";  // keeps a level without this f from stopping gnuplot
      body += fmt::format("{}{} index {} using 1:2:3 with yerrorlines {} title {}", i ? ", " : "", gp_quote(stem + "_levels_P.dat"),
                          block++, level_style(levels[i]), gp_quote(levels[i]));
    }
    body += "\n";
  }
  write_text_file_atomic(stem + "_levels_P.dat", data);
  if (!render_panels(stem + "_levels_P", layout(fs.size()), title + ": P(n), the levels overlaid", body, fs.size())) return "";
  return stem + "_levels_P.png";
}

std::string draw_exponent_overlay(const ScanData& scan, const std::string& stem, const std::string& title) {
  const auto levels = scan_levels(scan);
  int fitted_levels = 0;
  for (auto& l : levels) fitted_levels += !fitted_layers(scan, l).empty();
  if (fitted_levels < 2) return "";
  const std::vector<std::pair<std::string, std::string>> observables{
      {"T_total", "θ_T"}, {"N_c", "θ_{N_c}"}, {"dI", "θ_{ΔI}"}, {"P", "θ_P"}};
  // Every panel spans every fitted n: a panel with one point, or none (no level's fit of that
  // observable is a power law), otherwise has an empty x range and stops gnuplot.
  std::set<double> all_n;
  for (auto& l : levels)
    for (double n : fitted_layers(scan, l)) all_n.insert(n);
  const double pad = all_n.size() > 1 ? 0.05 * (*all_n.rbegin() - *all_n.begin()) : 0.5;
  const std::string xrange = fmt::format("set xrange [{:g}:{:g}]\n", *all_n.begin() - pad, *all_n.rbegin() + pad);
  std::string data, body;
  int block = 0;
  for (auto& [obs, label] : observables) {
    std::string plot;
    int points = 0;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      data += fmt::format("# {}, {}: n theta theta_stderr (power-law fits only)\n", obs, levels[i]);
      for (double n : fitted_layers(scan, levels[i]))
        if (const ExponentFit* f = find_fit(scan, levels[i], n, obs); f && f->fit.is_power_law) {
          data += fmt::format("{} {} {}\n", CsvTable::num(n), CsvTable::num(f->fit.theta), CsvTable::num(f->fit.theta_stderr));
          ++points;
        }
      // A block with no points would stop gnuplot; a NaN row keeps the block and draws nothing.
      data += "nan nan nan\n\n\n";
      plot += fmt::format("{}{} index {} using 1:2:3 with yerrorlines {} title {}", i ? ", " : "",
                          gp_quote(stem + "_levels_theta.dat"), block++, level_style(levels[i]), gp_quote(levels[i]));
    }
    body += fmt::format("set title {0}\nset xlabel 'layers n'\nset ylabel {0}\nset grid\nset key top right\n{1}", gp_quote(label), xrange);
    if (points > 0)
      body += "set yrange [*:*]\nunset label 1\nplot " + plot + "\n";
    else
      body += "set yrange [-1:1]\nset label 1 'no power-law fit at any n' at graph 0.5, 0.5 center\nplot NaN notitle\n";
  }
  write_text_file_atomic(stem + "_levels_theta.dat", data);
  if (!render_panels(stem + "_levels_theta", layout(observables.size()), title + ": θ(n), the levels overlaid", body,
                     observables.size()))
    return "";
  return stem + "_levels_theta.png";
}

std::string draw_profile_overlay(const PaperScans& scans, const std::string& dir) {
  const std::string stem = dir + "/fig3_levels_profiles";
  std::string data, body;
  int block = 0, drawn = 0;
  for (auto [id, law] : {std::pair{scan_id::fig3a, "r(v)"}, std::pair{scan_id::fig3b, "r = 0.7"}}) {
    const ScanData* s = find_scan(scans, id);
    if (!s) continue;
    // T in µJ keeps the tick labels readable.
    for (auto [field, label, scale] : {std::tuple{"n", "n (1/m^2)", 1.0}, std::tuple{"T", "T (µJ)", 1e6}}) {
      std::string plots;
      for (const std::string& level : scan_levels(*s)) {
        const auto points = level_points(*s, level);
        if (points.empty() || points.front()->profiles.empty()) continue;
        // The first phase bin (piston near its lowest position, as in the snapshots).
        const ProfileSet* p = &points.front()->profiles.front();
        for (const ProfileSet& q : points.front()->profiles)
          if (q.phase_lo == 0 && q.phase_hi < 1) p = &q;
        auto it = p->field.find(field);
        if (it == p->field.end()) continue;
        data += fmt::format("# {} {} {}: z {} (phase {:g}-{:g})\n", id, level, field, field, p->phase_lo, p->phase_hi);
        for (std::size_t i = 0; i < p->z.size() && i < it->second.size(); ++i)
          data += fmt::format("{} {}\n", CsvTable::num(p->z[i]), std::isfinite(it->second[i]) ? CsvTable::num(it->second[i]) : "nan");
        data += "\n\n";
        plots += fmt::format("{}{} index {} using ($2*{:g}):1 with linespoints {} title {}", plots.empty() ? "plot " : ", ",
                             gp_quote(stem + ".dat"), block++, scale, level_style(level), gp_quote(level));
      }
      if (plots.empty()) continue;
      ++drawn;
      // The density peaks under the lid (top right): the key goes below it.
      body += fmt::format("set title {}\nset xlabel {}\nset ylabel 'z (m)'\nset grid\nset key {} right\n{}\n",
                          gp_quote(fmt::format("Fig. 3{}: {}, {}", std::string(id) == scan_id::fig3a ? "a" : "c", law, field)), gp_quote(label),
                          std::string(field) == "n" ? "bottom" : "top", plots);
    }
  }
  if (drawn == 0) return "";
  write_text_file_atomic(stem + ".dat", data);
  if (!render_panels(stem, layout(drawn), "Fig. 3 profiles, n = 3, f = 30 Hz, piston near its lowest position (first of 10 phase bins)",
                     body, drawn))
    return "";
  return stem + ".png";
}

}  // namespace vgas::compare
