#include "compare/closure_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/levels.hpp"
#include "core/io/result_io.hpp"
#include "core/run/balance.hpp"

namespace vgas::compare {
namespace {

std::string estimate_text(const Estimate& e) {
  if (!std::isfinite(e.value)) return "—";
  return std::isfinite(e.stderr_) ? fmt::format("{:.3g} ± {:.2g}", e.value, e.stderr_) : fmt::format("{:.3g}", e.value);
}

// P over the bed's weight per length, N m g / L: the lid's share of the weight.
Estimate lid_share(const Result& r) {
  const double weight = weight_per_length(r.scene);
  const Estimate P = r.get(obs::pressure);
  if (!(weight > 0)) return {};
  return Estimate{P.value / weight, P.stderr_ / weight};
}

std::string window_text(double lo, double hi) { return fmt::format("[{:.3g}, {:.3g})", lo, hi); }

const TermInfo& info_of(const std::string& name) {
  for (const auto& t : closure_terms())
    if (name == t.name) return t;
  for (const auto& t : wall_terms())
    if (name == t.name) return t;
  throw std::invalid_argument("no closure term " + name);
}

// The windows a figure shows: the cycle average and four windows a quarter of a cycle apart.
std::vector<std::size_t> shown_sets(const ClosureTest& t) {
  std::vector<std::size_t> sets{0};
  const std::size_t P = t.sets.size() - 1;
  if (P <= 1) return sets;
  for (std::size_t k = 0; k < 4 && k < P; ++k) sets.push_back(1 + k * P / std::min<std::size_t>(4, P));
  return sets;
}

void markdown_balances(std::string& md, const ClosureTest& t) {
  md += "| balance | residuals | mean square of residual / error | largest |residual| / error |\n|---|---|---|---|\n";
  for (auto [name, b] : {std::pair{"mass", &t.mass}, std::pair{"z-momentum", &t.momentum}, std::pair{"energy", &t.energy}})
    md += fmt::format("| {} | {} | {:.3f} | {:.2f} |\n", name, b->tests, b->mean_square, b->largest);
  md += "\n";
}

void markdown_terms(std::string& md, const ClosureTest& t) {
  md += "| term | measured | closure | integrated ratio | bins' ratio: 10% / median / 90% | farthest bin | where: z (mm) "
        "or h above the piston's contact, phase |\n|---|---|---|---|---|---|---|\n";
  for (const auto& v : term_verdicts(t)) {
    const TermInfo& info = info_of(v.term);
    const std::string name = std::string(v.piston_frame ? "piston layer: " : "") + v.term;
    if (info.signed_term) {
      md += fmt::format("| {} | {} | {} | rms difference / rms measured: {:.3g}; best constant scale of the closure: {:.3g} "
                        "| — | — | — |\n", name, info.measured, info.closure, v.integrated.value, v.best_scale);
      continue;
    }
    md += fmt::format("| {} | {} | {} | {} | {:.3g} / {:.3g} / {:.3g} | {} | {}{:.1f}, {} |\n", name, info.measured,
                      info.closure, estimate_text(v.integrated), v.p10, v.median, v.p90, estimate_text(v.worst),
                      v.piston_frame ? "h = " : "", 1e3 * v.worst_z, window_text(v.worst_phase_lo, v.worst_phase_hi));
  }
  md += "\n";
}

void markdown_walls(std::string& md, const ClosureTest& t) {
  md += "Summed over the windows (each window's closure at its own fields: what the cycle-resolved model sees), "
        "and at the cycle average's fields (which mixes phases with and without gas at the wall):\n\n"
        "| wall term | windows summed: measured | closure | ratio | cycle-averaged fields: closure | ratio "
        "| farthest window: ratio | phase |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& info : wall_terms()) {
    const WallTerm& avg = t.sets[0].walls.at(info.name);
    Estimate worst;
    std::size_t where = 0;
    for (std::size_t k = 1; k < t.sets.size(); ++k) {
      const Estimate& r = t.sets[k].walls.at(info.name).ratio;
      if (!(r.value > 0) || !(r.stderr_ < 0.25 * r.value)) continue;
      if (!worst.known() || std::abs(std::log(r.value)) > std::abs(std::log(worst.value))) worst = r, where = k;
    }
    const WallTerm sum = windows_summed(t, info.name);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", info.name, estimate_text(sum.measured),
                      estimate_text(sum.closure), estimate_text(sum.ratio), estimate_text(avg.closure),
                      estimate_text(avg.ratio), estimate_text(worst),
                      where ? window_text(t.sets[where].phase_lo, t.sets[where].phase_hi) : "—");
  }
  md += "\n";
}

nlohmann::json estimate_json(const Estimate& e) {
  return {{"value", std::isfinite(e.value) ? nlohmann::json(e.value) : nlohmann::json(nullptr)},
          {"stderr", std::isfinite(e.stderr_) ? nlohmann::json(e.stderr_) : nlohmann::json(nullptr)}};
}

void write_estimates(hid_t group, const std::string& name, const std::vector<Estimate>& v) {
  std::vector<double> value, err;
  for (const auto& e : v) value.push_back(e.value), err.push_back(e.stderr_);
  h5::write_vector(group, name, value);
  h5::write_vector(group, name + "_stderr", err);
}

// Per-window profiles of one term: the measured term with its errors and its closure, each level; on
// the lab grid (z) or the grid that moves with the piston (height above its contact height).
bool draw_term(const Scene& scene, const ClosureTests& tests, const TermInfo& info, bool piston_frame,
               const std::string& stem) {
  std::string data;
  const ClosureTest& first = tests.begin()->second;
  const auto sets = shown_sets(first);
  int block = 0;
  std::map<std::string, int> first_block;
  for (const auto& [level, t] : tests) {
    first_block[level] = block;
    for (std::size_t k : sets) {
      const ClosureSetTest& s = t.sets.at(k);
      const TermProfile& p = (piston_frame ? s.piston_terms : s.terms).at(info.name);
      const std::vector<double>& position = piston_frame ? s.height : s.z;
      data += fmt::format("# {} phase {}: {} measured stderr closure\n", level, window_text(s.phase_lo, s.phase_hi),
                          piston_frame ? "height" : "z");
      for (std::size_t b = 0; b < position.size(); ++b)
        data += fmt::format("{} {} {} {}\n", CsvTable::num(position[b]), CsvTable::num(p.measured[b].value),
                            CsvTable::num(p.measured[b].stderr_), CsvTable::num(p.closure[b].value));
      data += "\n\n";
      ++block;
    }
  }
  write_text_file_atomic(stem + ".dat", data);
  const std::string file = gp_quote(stem + ".dat");
  const int panels = static_cast<int>(sets.size());
  // A window where no level measured the term (no gas in the piston layer then) gets an empty panel:
  // gnuplot refuses to plot a block without a finite point.
  auto has_data = [&](int k) {
    for (const auto& [level, t] : tests) {
      const ClosureSetTest& s = t.sets.at(sets[k]);
      const TermProfile& p = (piston_frame ? s.piston_terms : s.terms).at(info.name);
      for (std::size_t b = 0; b < p.measured.size(); ++b)
        if (std::isfinite(p.measured[b].value) && std::isfinite(p.closure[b].value)) return true;
    }
    return false;
  };
  std::string cmds = fmt::format(
      "set termoption noenhanced\n"
      "set multiplot layout 1,{} title {}\nset grid\nset key bottom right\nset ylabel {}\nset xlabel {}\n", panels,
      gp_quote(fmt::format("{}{}: measured (points) and its closure (line); n = {:g}, f = {:g} Hz",
                           piston_frame ? "piston layer, " : "", info.name, scene.grains.layers, scene.piston.frequency)),
      gp_quote(piston_frame ? "height above the piston's contact height (m)" : "z (m)"), gp_quote(info.measured));
  const char* colours[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd"};
  for (int k = 0; k < panels; ++k) {
    const ClosureSetTest& s = first.sets.at(sets[k]);
    cmds += fmt::format("set title {}\nplot ", gp_quote(sets[k] == 0 ? std::string("cycle average")
                                                                        : "phase " + window_text(s.phase_lo, s.phase_hi)));
    if (!has_data(k)) {
      cmds += "[0:1][0:1] 1/0 notitle\n";  // explicit ranges: gnuplot accepts an all-undefined function then
      continue;
    }
    int l = 0;
    for (const auto& [level, t] : tests) {
      const int index = first_block[level] + k;
      const char* colour = colours[l % 4];
      cmds += fmt::format("{}{} index {} using 2:1:3 with xerrorbars pt 7 ps 0.5 lc rgb '{}' title {}, "
                          "{} index {} using 4:1 with lines lw 2 lc rgb '{}' title {}",
                          l ? ", " : "", file, index, colour, gp_quote(level + " measured"), file, index, colour,
                          gp_quote(level + " closure"));
      ++l;
    }
    cmds += "\n";
  }
  return render_figure(stem, cmds, 330 * panels, 520);
}

// The ratio measured / closure over phase and height, for one level.
bool draw_term_map(const std::string& level, const ClosureTest& t, const TermInfo& info, const std::string& stem) {
  if (t.sets.size() < 3) return true;
  std::string data;
  for (std::size_t k = 1; k < t.sets.size(); ++k) {
    const ClosureSetTest& s = t.sets[k];
    const TermProfile& p = s.terms.at(info.name);
    for (std::size_t b = 0; b < s.z.size(); ++b) {
      double r = p.ratio[b].value;
      if (s.swept[b] || !(r > 0) || !(p.ratio[b].stderr_ < 0.5 * r)) r = std::nan("");
      data += fmt::format("{} {} {}\n", CsvTable::num(0.5 * (s.phase_lo + s.phase_hi)), CsvTable::num(s.z[b]),
                          CsvTable::num(r));
    }
    data += "\n";
  }
  write_text_file_atomic(stem + ".dat", data);
  const std::string cmds = fmt::format(
      "set termoption noenhanced\n"
      "set title {}\n"
      "set xlabel 'piston phase (0 = lowest)'\nset ylabel 'z (m)'\nset logscale cb\nset cbrange [0.25:4]\n"
      "set palette defined (0 '#2166ac', 0.5 '#f7f7f7', 1 '#b2182b')\nset cbtics (0.25, 0.5, 1, 2, 4)\n"
      "plot {} using 1:2:3 with image notitle\n",
      gp_quote(fmt::format("{}: measured / closure ({}); white: no disks, the piston's sweep, or error over 50%",
                           info.name, level)),
      gp_quote(stem + ".dat"));
  return render_figure(stem, cmds, 800, 600);
}

// The walls' loss and contacts through the cycle: measured, the closure at rest relative to the wall
// (line), drifting toward it (dashed), and at rest with the normal spread T_z for T (dotted).
bool draw_walls(const ClosureTests& tests, const std::string& stem) {
  const std::vector<std::string> panels{"piston_loss", "piston_rate", "lid_loss", "lid_rate"};
  std::string data;
  int block = 0;
  std::map<std::string, int> first_block;
  for (const auto& [level, t] : tests) {
    first_block[level] = block;
    for (const auto& name : panels) {
      data += fmt::format("# {} {}: phase measured stderr closure drifting at_rest_with_T_z\n", level, name);
      for (std::size_t k = 1; k < t.sets.size(); ++k) {
        const WallTerm& w = t.sets[k].walls.at(name);
        const WallTerm& d = t.sets[k].walls.at(name + "_drifting");
        const WallTerm& z = t.sets[k].walls.at(name + "_normal_at_rest");
        data += fmt::format("{} {} {} {} {} {}\n", CsvTable::num(0.5 * (t.sets[k].phase_lo + t.sets[k].phase_hi)),
                            CsvTable::num(w.measured.value), CsvTable::num(w.measured.stderr_), CsvTable::num(w.closure.value),
                            CsvTable::num(d.closure.value), CsvTable::num(z.closure.value));
      }
      data += "\n\n";
      ++block;
    }
  }
  write_text_file_atomic(stem + ".dat", data);
  const std::string file = gp_quote(stem + ".dat");
  std::string cmds = "set termoption noenhanced\n"
                     "set multiplot layout 2,2 title 'walls through the cycle: measured (points), the closure at rest "
                     "(line), drifting toward the wall (dashed), at rest with T_z for T (dotted)'\n"
                     "set grid\nset key top right\nset xlabel 'piston phase (0 = lowest)'\n";
  const char* colours[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd"};
  for (std::size_t w = 0; w < panels.size(); ++w) {
    cmds += fmt::format("set title {}\nset ylabel {}\nplot ", gp_quote(panels[w]),
                        gp_quote(panels[w].find("loss") != std::string::npos ? "W/m" : "1/(m s)"));
    int l = 0;
    for (const auto& [level, t] : tests) {
      const int index = first_block[level] + static_cast<int>(w);
      cmds += fmt::format("{}{} index {} using 1:2:3 with yerrorbars pt 7 ps 0.6 lc rgb '{}' title {}, "
                          "{} index {} using 1:4 with lines lw 2 lc rgb '{}' title {}, "
                          "{} index {} using 1:5 with lines lw 2 dt 2 lc rgb '{}' title {}, "
                          "{} index {} using 1:6 with lines lw 2 dt 3 lc rgb '{}' title {}",
                          l ? ", " : "", file, index, colours[l % 4], gp_quote(level + " measured"), file, index,
                          colours[l % 4], gp_quote(level + " at rest"), file, index, colours[l % 4],
                          gp_quote(level + " drifting"), file, index, colours[l % 4], gp_quote(level + " at rest, T_z"));
      ++l;
    }
    cmds += "\n";
  }
  return render_figure(stem, cmds, 1100, 750);
}

}  // namespace

std::string closure_markdown(const Scene& scene, const ClosureTests& tests, const std::map<std::string, Result>& results) {
  std::string md = fmt::format("# Closure test on {}\n\n", scene.source_file);
  md += fmt::format("N = {}, n = {:g}, f = {:g} Hz, V = {:.3g} m/s, restitution {}. Each term is measured at the "
                    "counting level and its closure evaluated at the measured fields (docs/closure.md).\n\n",
                    scene.disk_count(), scene.grains.layers, scene.piston.frequency, scene.piston_speed(),
                    scene.restitution.describe());
  md += "| level | P (N/m) | lid's share of the weight | T_bed (J) | piston force (N/m) |\n|---|---|---|---|---|\n";
  for (const auto& [level, r] : results)
    md += fmt::format("| {} | {} | {} | {} | {} |\n", level, estimate_text(r.get(obs::pressure)),
                      estimate_text(lid_share(r)), estimate_text(r.get(obs::T_bed)), estimate_text(r.get(obs::piston_force)));
  md += "\n";
  for (const auto& [level, t] : tests) {
    md += fmt::format("## {} against the continuum model `{}` ({} windows of the piston phase)\n\n", level, t.model,
                      t.sets.size() > 1 ? t.sets.size() - 1 : 1);
    md += "Balances at the grid's nodes over every window (1 when the measured fields obey them):\n\n";
    markdown_balances(md, t);
    md += "Bulk terms over every window, on the lab grid in the heights holding 90% of the disks outside the piston's "
          "sweep, and on the grid that moves with the piston (its layer): the integrated ratio (sum of measured / sum "
          "of closure), the mass-weighted quantiles of the bins' ratio, and the bin farthest from 1 (measured to 25%). "
          "A term that crosses zero is read as rms(closure - measured) / rms(measured).\n\n";
    markdown_terms(md, t);
    md += fmt::format("Anisotropy sum n T_z / sum n T_x: {:.3g} in the central bins, {:.3g} in the piston layer (a "
                      "Navier–Stokes model carries T = (T_x + T_z)/2 only).\n\n",
                      t.bulk_anisotropy, t.layer_anisotropy);
    markdown_walls(md, t);
  }
  return md;
}

nlohmann::json closure_json(const Scene& scene, const ClosureTests& tests, const std::map<std::string, Result>& results) {
  nlohmann::json j;
  for (const auto& [level, r] : results)
    j["observables"][level] = {{"P", estimate_json(r.get(obs::pressure))}, {"lid_share", estimate_json(lid_share(r))},
                               {"T_bed", estimate_json(r.get(obs::T_bed))}, {"piston_force", estimate_json(r.get(obs::piston_force))},
                               {"complete", r.complete}};
  j["scene"] = {{"source", scene.source_file}, {"N", scene.disk_count()}, {"layers", scene.grains.layers},
                {"frequency", scene.piston.frequency}, {"V", scene.piston_speed()},
                {"restitution", scene.restitution.describe()}};
  for (const auto& [level, t] : tests) {
    nlohmann::json l;
    l["model"] = t.model;
    l["anisotropy"] = {{"bulk", t.bulk_anisotropy}, {"piston_layer", t.layer_anisotropy}};
    for (auto [name, b] : {std::pair{"mass", &t.mass}, std::pair{"momentum", &t.momentum}, std::pair{"energy", &t.energy}})
      l["balances"][name] = {{"tests", b->tests}, {"mean_square", b->mean_square}, {"largest", b->largest}};
    auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    for (const auto& v : term_verdicts(t))
      l[v.piston_frame ? "piston_layer_terms" : "terms"][v.term] = {
          {"integrated", estimate_json(v.integrated)}, {"best_scale", number(v.best_scale)},
          {"p10", number(v.p10)},     {"median", number(v.median)},
          {"p90", number(v.p90)},                      {"worst", estimate_json(v.worst)}, {"worst_z", v.worst_z},
          {"worst_phase", {v.worst_phase_lo, v.worst_phase_hi}}};
    for (const auto& info : wall_terms()) {
      const WallTerm sum = windows_summed(t, info.name);
      l["walls_summed"][info.name] = {{"measured", estimate_json(sum.measured)}, {"closure", estimate_json(sum.closure)},
                                      {"ratio", estimate_json(sum.ratio)}};
    }
    for (std::size_t k = 0; k < t.sets.size(); ++k)
      for (const auto& [name, w] : t.sets[k].walls)
        l["walls"][name].push_back({{"phase", {t.sets[k].phase_lo, t.sets[k].phase_hi}},
                                    {"measured", estimate_json(w.measured)},
                                    {"closure", estimate_json(w.closure)},
                                    {"ratio", estimate_json(w.ratio)}});
    j["levels"][level] = l;
  }
  return j;
}

void write_closure_terms(hid_t file, const ClosureTests& tests) {
  auto root = h5::create_group(file, "terms");
  for (const auto& [level, t] : tests) {
    auto lg = h5::create_group(root.id(), level);
    h5::write_attr(lg.id(), "model", t.model);
    for (std::size_t k = 0; k < t.sets.size(); ++k) {
      const ClosureSetTest& s = t.sets[k];
      auto sg = h5::create_group(lg.id(), std::to_string(k));
      h5::write_attr(sg.id(), "phase_lo", s.phase_lo);
      h5::write_attr(sg.id(), "phase_hi", s.phase_hi);
      h5::write_vector(sg.id(), "z", s.z);
      for (const auto& [name, p] : s.terms) {
        auto tg = h5::create_group(sg.id(), name);
        write_estimates(tg.id(), "measured", p.measured);
        write_estimates(tg.id(), "closure", p.closure);
        write_estimates(tg.id(), "ratio", p.ratio);
      }
      for (const auto& [name, w] : s.walls) {
        auto wg = h5::create_group(sg.id(), name);
        write_estimates(wg.id(), "measured", {w.measured});
        write_estimates(wg.id(), "closure", {w.closure});
        write_estimates(wg.id(), "ratio", {w.ratio});
      }
    }
  }
}

bool draw_closure_figures(const Scene& scene, const ClosureTests& tests, const std::string& stem) {
  if (tests.empty()) return true;
  // One map per level: <term>_map for the level that solves the exact dynamics (the first level
  // when none does), <term>_map_<level> for each other.
  std::string primary = tests.begin()->first;
  for (const auto& [level, t] : tests)
    if (const LevelDescriptor* d = find_level(level); d && d->exact_dynamics) primary = level;
  bool ok = true;
  for (const auto& info : closure_terms()) {
    ok = draw_term(scene, tests, info, false, stem + "_" + info.name) && ok;
    ok = draw_term(scene, tests, info, true, stem + "_" + info.name + "_piston") && ok;
    if (info.signed_term) continue;  // no ratio to map: a term that crosses zero is read by its difference
    for (const auto& [level, t] : tests)
      ok = draw_term_map(level, t, info, stem + "_" + info.name + "_map" + (level == primary ? "" : "_" + level)) && ok;
  }
  return draw_walls(tests, stem + "_walls") && ok;
}

}  // namespace vgas::compare
