#include "compare/level_comparison.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <mutex>

#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/interrupt.hpp"
#include "compare/job_batches.hpp"
#include "compare/knudsen_map.hpp"
#include "compare/levels.hpp"
#include "compare/profile_distance.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/units.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {
namespace {

const std::vector<std::string>& compared = obs::common();

// Profiles, and 8 phase bins for the comparison through the cycle, unless the scene sets them.
Scene with_profiles(const Scene& s) {
  if (s.measure.profiles && s.measure.profiles->phase_bins > 0) return s;
  std::vector<std::string> overrides = s.overrides;
  if (!s.measure.profiles) overrides.push_back("measure.profiles.bins=60");
  overrides.push_back("measure.profiles.phase_bins=8");
  return parse_scene(s.source_text, s.source_file, overrides, scene_sections());
}

}  // namespace

LevelComparison compare_results(const Scene& scene, std::map<std::string, Result> results) {
  LevelComparison c;
  c.scene = scene;
  c.results = std::move(results);
  // The reference: a level of the exact dynamics when it ran (the registry's first), else the first by name.
  for (const auto& l : registered_levels())
    if (l.exact_dynamics && c.results.count(l.name)) {
      c.reference = l.name;
      break;
    }
  if (c.reference.empty() && !c.results.empty()) c.reference = c.results.begin()->first;
  if (c.reference.empty()) return c;
  const Result& ref = c.results.at(c.reference);
  for (auto& [level, r] : c.results) {
    if (level == c.reference || r.profiles.empty() || ref.profiles.empty()) continue;
    for (const char* field : {"n", "T"}) {
      auto a = ref.profiles[0].field.find(field);
      auto b = r.profiles[0].field.find(field);
      if (a == ref.profiles[0].field.end() || b == r.profiles[0].field.end()) continue;
      c.profile_distance[level][field] = profile_distance(ref.profiles[0].z, a->second, r.profiles[0].z, b->second);
    }
  }
  return c;
}

LevelComparison compare_levels(const Scene& scene_in, const std::vector<std::string>& levels, int threads, bool quiet,
                               const std::function<bool()>& cancelled) {
  const Scene scene = with_profiles(scene_in);
  std::map<std::string, Result> results;
  std::map<std::string, std::string> failures;
  std::mutex m;
  auto run_one = [&](const std::string& level) {
    try {
      if (cancelled && cancelled()) {
        std::lock_guard lock(m);
        failures[level] = "not run: interrupted before it started";
        return;
      }
      Progress progress = Progress::for_stderr(quiet, level);
      RunControl control;
      control.cancelled = cancelled;
      Result r = solver_for(level)(scene, control, progress);
      if (cancelled && cancelled()) flag_interrupted(r);
      std::lock_guard lock(m);
      results[level] = std::move(r);
    } catch (const std::exception& e) {
      std::lock_guard lock(m);
      failures[level] = e.what();
    }
  };
  std::vector<std::function<void()>> jobs;
  for (const auto& level : levels) jobs.emplace_back([&run_one, level] { run_one(level); });
  run_in_batches(jobs, threads);
  LevelComparison c = compare_results(scene, std::move(results));
  c.failures = failures;
  return c;
}

void write_comparison_file(const LevelComparison& c, const std::string& path) {
  h5::write_file_atomic(path, [&](hid_t file) {
    h5::write_attr(file, "kind", std::string("compare"));
    for (auto& [level, r] : c.results) {
      auto g = h5::create_group(file, level);
      write_result(g.id(), r);
    }
  });
}

LevelComparison read_comparison_file(const std::string& path) {
  if (output_file_kind(path) != "compare")
    throw InputError(path, "", "is not a vgas comparison; allowed: the compare.h5 written by vgas compare");
  auto file = h5::open_file_readonly(path);
  std::map<std::string, Result> results;
  for (const auto& level : h5::children(file.id())) {
    auto g = h5::open_group(file.id(), level);
    results[level] = read_result(g.id(), scene_sections());
  }
  const Scene scene = results.empty() ? Scene{} : results.begin()->second.scene;
  return compare_results(scene, std::move(results));
}

void write_comparison_table(const LevelComparison& c, const std::string& path) {
  CsvTable t({"level", "observable", "value", "stderr", "reference", "relative_difference", "difference_in_stderr"});
  const Result* ref = c.results.count(c.reference) ? &c.results.at(c.reference) : nullptr;
  for (auto& [level, r] : c.results)
    for (auto& name : compared) {
      const Estimate e = r.get(name);
      const Estimate f = ref ? ref->get(name) : Estimate{};
      const double rel = (e.value - f.value) / f.value;
      const double sig = (e.value - f.value) / std::hypot(std::isfinite(e.stderr_) ? e.stderr_ : 0.0,
                                                          std::isfinite(f.stderr_) ? f.stderr_ : 0.0);
      t.row({level, name, CsvTable::num(e.value), CsvTable::num(e.stderr_), c.reference, CsvTable::num(rel), CsvTable::num(sig)});
    }
  t.write(path);
}

std::string comparison_markdown(const LevelComparison& c) {
  std::string md = fmt::format("# Levels compared on {}\n\n", c.scene.source_file);
  md += fmt::format("N = {}, n = {:g}, f = {:g} Hz, V = {:.3g} m/s; reference level: {}\n\n", c.scene.disk_count(),
                    c.scene.grains.layers, c.scene.piston.frequency, c.scene.piston_speed(), c.reference);
  md += "| observable |";
  for (auto& [level, r] : c.results) md += " " + level + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < c.results.size(); ++i) md += "---|";
  md += "\n";
  const Result* ref = c.results.count(c.reference) ? &c.results.at(c.reference) : nullptr;
  for (auto& name : compared) {
    const std::string unit = unit_of(name);
    md += "| " + name + (unit.empty() || unit == "1" ? "" : " (" + unit + ")") + " |";
    for (auto& [level, r] : c.results) {
      const Estimate e = r.get(name);
      std::string cell = e.known() ? fmt::format("{:.4g} ± {:.2g}", e.value, e.stderr_) : "—";
      if (ref && level != c.reference && e.known() && ref->get(name).known())
        cell += fmt::format(" ({:+.1f}%)", 100 * (e.value / ref->get(name).value - 1));
      md += " " + cell + " |";
    }
    md += "\n";
  }
  md += "| wall time (s) |";
  for (auto& [level, r] : c.results) md += fmt::format(" {:.3g} |", r.cost.wall_s);
  md += "\n\n";
  if (!c.profile_distance.empty()) {
    md += "Profile distances to the reference (D = ||a − b||₂ / mean of the norms; 0 = identical):\n\n";
    for (auto& [level, d] : c.profile_distance)
      for (auto& [field, v] : d) md += fmt::format("- {} {}(z): D = {:.3f}\n", level, field, v);
    md += "\n";
  }
  for (auto& [level, r] : c.results) {
    if (r.profiles.empty()) continue;
    const auto kn = knudsen_profile(r.profiles[0], c.scene);
    double kmax = 0;
    int above = 0, counted = 0;
    for (double k : kn)
      if (std::isfinite(k)) kmax = std::max(kmax, k), above += k > 0.1, ++counted;
    md += fmt::format("- Knudsen map from the {} profile: max Kn = {:.3g}; Kn > 0.1 in {} of {} occupied bins\n", level, kmax,
                      above, counted);
  }
  for (auto& [level, why] : c.failures) md += fmt::format("- {} did not run: {}\n", level, why);
  return md + "\n";
}

bool draw_comparison_profiles(const LevelComparison& c, const std::string& stem) {
  std::string data, nplot, tplot, kplot;
  int block = 0;
  for (auto& [level, r] : c.results) {
    if (r.profiles.empty()) continue;
    const ProfileSet& p = r.profiles[0];
    const auto kn = knudsen_profile(p, c.scene);
    data += fmt::format("# {}: z n T Kn\n", level);
    for (std::size_t i = 0; i < p.z.size(); ++i) {
      auto get = [&](const char* f) {
        auto it = p.field.find(f);
        return it != p.field.end() && i < it->second.size() ? it->second[i] : std::nan("");
      };
      data += fmt::format("{} {} {} {}\n", CsvTable::num(p.z[i]), CsvTable::num(get("n")), CsvTable::num(get("T")),
                          CsvTable::num(kn[i]));
    }
    data += "\n\n";
    const std::string sep = block ? ", " : "plot ";
    const std::string file = gp_quote(stem + ".dat");
    nplot += fmt::format("{}{} index {} using 2:1 with linespoints title {}", sep, file, block, gp_quote(level));
    tplot += fmt::format("{}{} index {} using ($3*1e6):1 with linespoints title {}", sep, file, block, gp_quote(level));
    kplot += fmt::format("{}{} index {} using 4:1 with linespoints title {}", sep, file, block, gp_quote(level));
    ++block;
  }
  if (!block) return true;
  write_text_file_atomic(stem + ".dat", data);
  // The band the piston sweeps (z from -A/2 to A/2): time averages there mix the piston's absence with the
  // gas, so its thin n and large Kn are no local state of a gas. T in µJ, so that its ticks do not collide.
  // The key below each panel: where the curves run depends on the bed (a dense layer at the lid or
  // at the piston), so no corner inside a panel is always empty.
  const double half = c.scene.piston.stroke / 2;
  const std::string swept =
      half > 0 ? fmt::format("set object 1 rect from graph 0, first {0:g} to graph 1, first {1:g} behind fc rgb '#ececec' fs solid noborder\n",
                             -half, half)
               : std::string();
  const std::string cmds = fmt::format(
      "set multiplot layout 1,3 title 'n = {:g}, f = {:g} Hz: time-averaged profiles of each level (grey: swept by the piston)'\n"
      "set grid\nset key outside bottom center horizontal\nset bmargin 6\n{}"
      "set ylabel 'z (m)'\nset xlabel 'n(z) (1/m^2)'\nset format x '%.0s%c'\n{}\nset format x '%g'\nset xlabel 'T(z) (µJ)'\n{}\n"
      "set xlabel 'local Knudsen number (dashed: Kn = 0.1)'\nset logscale x\nset xrange [0.01:*]\n"
      "set arrow from 0.1, graph 0 to 0.1, graph 1 nohead dt 2\n{}\n"
      "unset multiplot\n",
      c.scene.grains.layers, c.scene.piston.frequency, swept, nplot, tplot, kplot);
  return render_figure(stem, cmds, 1500, 600);
}

}  // namespace vgas::compare
