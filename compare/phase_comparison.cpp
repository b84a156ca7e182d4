#include "compare/phase_comparison.hpp"

#include <fmt/format.h>

#include <cmath>

#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "core/io/result_io.hpp"

namespace vgas::compare {
namespace {

// The phase sets of a result (profiles after the time average), when it has them.
std::vector<const ProfileSet*> phase_sets(const Result& r) {
  std::vector<const ProfileSet*> sets;
  for (std::size_t k = 1; k < r.profiles.size(); ++k) sets.push_back(&r.profiles[k]);
  return sets;
}

double field_at(const ProfileSet& p, const char* name, std::size_t b) {
  auto it = p.field.find(name);
  return it != p.field.end() && b < it->second.size() ? it->second[b] : std::nan("");
}

}  // namespace

PhaseComparison compare_phases(const LevelComparison& c) {
  PhaseComparison out;
  const Result* ref = c.results.count(c.reference) ? &c.results.at(c.reference) : nullptr;
  const auto ref_sets = ref ? phase_sets(*ref) : std::vector<const ProfileSet*>{};
  for (const auto& [level, r] : c.results) {
    const auto sets = phase_sets(r);
    if (sets.empty()) continue;
    if (out.phase.empty())
      for (const ProfileSet* p : sets) out.phase.push_back(0.5 * (p->phase_lo + p->phase_hi));
    if (sets.size() != out.phase.size()) continue;  // another phase grid: not comparable
    auto& zcm = out.z_cm[level];
    double T_sum = 0;
    int T_count = 0;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const ProfileSet& p = *sets[k];
      double N = 0, Nz = 0, NT = 0, NT_weight = 0;
      for (std::size_t b = 0; b < p.z.size(); ++b) {
        const double n = field_at(p, "n", b), T = field_at(p, "T", b);
        if (!(n > 0)) continue;
        N += n;
        Nz += n * p.z[b];
        if (std::isfinite(T)) NT += n * T, NT_weight += n;
      }
      zcm.push_back(N > 0 ? Nz / N : std::nan(""));
      if (NT_weight > 0) T_sum += NT / NT_weight, ++T_count;
    }
    out.thermal_T_bed[level] = T_count ? T_sum / T_count : std::nan("");
    if (level == c.reference || ref_sets.size() != sets.size()) continue;
    auto& dist = out.n_distance[level];
    for (std::size_t k = 0; k < sets.size(); ++k) {
      double diff = 0, norm = 0;
      for (std::size_t b = 0; b < sets[k]->z.size() && b < ref_sets[k]->z.size(); ++b) {
        const double a = field_at(*ref_sets[k], "n", b), x = field_at(*sets[k], "n", b);
        if (!std::isfinite(a) || !std::isfinite(x)) continue;
        diff += std::abs(x - a);
        norm += a;
      }
      dist.push_back(norm > 0 ? diff / norm : std::nan(""));
    }
  }
  return out;
}

std::string phase_markdown(const PhaseComparison& p, const LevelComparison& c) {
  if (p.phase.empty()) return "";
  std::string md = "## Through the cycle (phase bins of the piston; phase 0 = lowest position)\n\n";
  md += "| phase |";
  for (auto& [level, z] : p.z_cm) md += " z_cm " + level + " (mm) |";
  for (auto& [level, d] : p.n_distance) md += " D1[n] " + level + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < p.z_cm.size() + p.n_distance.size(); ++i) md += "---|";
  md += "\n";
  for (std::size_t k = 0; k < p.phase.size(); ++k) {
    md += fmt::format("| {:.3f} |", p.phase[k]);
    for (auto& [level, z] : p.z_cm) md += fmt::format(" {:.2f} |", 1e3 * z[k]);
    for (auto& [level, d] : p.n_distance) md += fmt::format(" {:.3f} |", d[k]);
    md += "\n";
  }
  md += "\nThermal T_bed (phase-resolved, about each phase bin's local mean velocity):";
  for (auto& [level, T] : p.thermal_T_bed) {
    md += fmt::format(" {} {:.4g} J", level, T);
    const Estimate plain = c.results.at(level).get(obs::T_bed);
    if (plain.known()) md += fmt::format(" (T_bed reported {:.4g})", plain.value);
    md += ";";
  }
  md += "\nD1[n] = sum |n - n_ref| / sum n_ref over z, reference " + c.reference + ".\n\n";
  return md;
}

bool draw_phase_profiles(const PhaseComparison& p, const LevelComparison& c, const std::string& stem) {
  if (p.phase.empty()) return true;
  std::string data;
  std::vector<std::string> levels;
  for (auto& [level, r] : c.results) {
    if (!p.z_cm.count(level)) continue;
    levels.push_back(level);
    for (std::size_t k = 1; k < r.profiles.size(); ++k) {
      const ProfileSet& s = r.profiles[k];
      data += fmt::format("# {} phase [{:g}, {:g}): z n\n", level, s.phase_lo, s.phase_hi);
      for (std::size_t b = 0; b < s.z.size(); ++b)
        data += fmt::format("{} {}\n", CsvTable::num(s.z[b]), CsvTable::num(field_at(s, "n", b)));
      data += "\n\n";
    }
  }
  // z_cm(phase) after the profile blocks.
  const std::size_t phases = p.phase.size(), zcm_block = levels.size() * phases;
  for (const auto& level : levels) {
    data += fmt::format("# {}: phase z_cm\n", level);
    for (std::size_t k = 0; k < phases; ++k)
      data += fmt::format("{} {}\n", CsvTable::num(p.phase[k]), CsvTable::num(p.z_cm.at(level)[k]));
    data += "\n\n";
  }
  write_text_file_atomic(stem + ".dat", data);
  const std::string file = gp_quote(stem + ".dat");
  const int columns = int(std::ceil(std::sqrt(double(phases + 1))));
  const int rows = int((phases + 1 + columns - 1) / columns);
  std::string cmds = fmt::format("set multiplot layout {},{} title 'n = {:g}, f = {:g} Hz: n(z) through the cycle'\n"
                                 "set grid\nset key bottom right\nset format x '%.0s%c'\nset ylabel 'z (m)'\n"
                                 "set xlabel 'n (1/m^2)'\n",
                                 rows, columns, c.scene.grains.layers, c.scene.piston.frequency);
  for (std::size_t k = 0; k < phases; ++k) {
    cmds += fmt::format("set title 'phase {:.3f}'\nplot ", p.phase[k]);
    for (std::size_t l = 0; l < levels.size(); ++l)
      cmds += fmt::format("{}{} index {} using 2:1 with lines lw 2 title {}", l ? ", " : "", file, l * phases + k,
                          gp_quote(levels[l]));
    cmds += "\n";
  }
  cmds += "set title 'centre of mass'\nset format x '%g'\nset key top left\nset xlabel 'piston phase'\n"
          "set ylabel 'z_{cm} (m)'\nplot ";
  for (std::size_t l = 0; l < levels.size(); ++l)
    cmds += fmt::format("{}{} index {} using 1:2 with linespoints title {}", l ? ", " : "", file, zcm_block + l,
                        gp_quote(levels[l]));
  cmds += "\nunset multiplot\n";
  return render_figure(stem, cmds, 400 * columns, 330 * rows);
}

}  // namespace vgas::compare
