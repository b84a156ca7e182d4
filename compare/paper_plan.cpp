#include "compare/paper_plan.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "compare/levels.hpp"
#include "compare/paper_scan_ids.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas::compare {

std::string scenes_directory() {
  if (const char* env = std::getenv("VGAS_DATA")) return std::string(env) + "/scenes";
  return std::string(VGAS_SOURCE_DIR) + "/data/scenes";
}

std::vector<Scene> paper_base_scenes(const PaperPlan& plan) {
  std::vector<Scene> bases;
  for (const PaperScan& s : plan.scans) {
    std::vector<std::string> overrides = plan.run_overrides;
    overrides.insert(overrides.end(), s.overrides.begin(), s.overrides.end());
    bases.push_back(load_scene(scenes_directory() + "/" + s.scene_file, overrides, scene_sections()));
  }
  return bases;
}

namespace {

// The (n, f) grids of a resolution. Quick: 5 frequencies (V = 1 ... 3 m/s) and 6 bed sizes;
// full: the paper's grid.
struct PaperGrids {
  bool full = false;
  std::vector<double> f, n, n_checks;
};

PaperGrids paper_grids(bool full) {
  PaperGrids g;
  g.full = full;
  g.f = full ? std::vector<double>{10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30} : std::vector<double>{10, 15, 20, 25, 30};
  g.n = full ? std::vector<double>{0.25, 0.5, 0.75, 1, 1.5, 2, 2.5, 3, 4, 5, 6}
             : std::vector<double>{0.25, 0.5, 1, 2, 3, 4};  // two beds below n = 1 (3.1.linear)
  g.n_checks = full ? std::vector<double>{0.5, 1, 1.5, 2, 3, 4} : std::vector<double>{0.5, 1, 2, 3};
  return g;
}

// Those of `wanted` that --levels asked for, in the order of `wanted`.
std::vector<std::string> levels_among(const std::vector<std::string>& wanted, const std::vector<std::string>& asked) {
  std::vector<std::string> out;
  for (auto& l : wanted)
    if (std::find(asked.begin(), asked.end(), l) != asked.end()) out.push_back(l);
  return out;
}

// Sec. 3.1: the maximum of P(n) under stronger gravity, and the resonance with g x 2.25 at f x 1.5
// (the same sqrt(g/h)/f). The resonance scans stop short of DSMC: at n = 6 a DSMC point costs
// 65-140 particle points (docs/paper.md, "The DSMC level in dense beds").
void add_section_3_1_scans(PaperPlan& plan, const PaperGrids& g, const std::vector<std::string>& levels) {
  std::vector<double> below_resonance, f_scaled;
  for (double n : g.n)
    if (n < 4) below_resonance.push_back(n);
  for (double f : g.f) f_scaled.push_back(1.5 * f);
  plan.scans.push_back({scan_id::gravity_rv_g19_6, "fig2b.toml", {"gravity.g=19.6"}, below_resonance, g.f, levels, {"3.1"}});
  // The conclusion (r = 0.95 gets no maximum near n = 1) under the same stronger gravity.
  plan.scans.push_back({scan_id::gravity_r095_g19_6, "fig2c.toml", {"gravity.g=19.6"}, below_resonance, g.f, levels, {"3.1"}});
  const std::vector<double> thick = g.full ? std::vector<double>{4, 5, 6} : std::vector<double>{4, 6};
  const auto lv = levels_among({"particles", "hydro"}, levels);
  if (!g.full) plan.scans.push_back({scan_id::resonance_g9_8, "fig2b.toml", {}, thick, g.f, lv, {"3.1"}});
  plan.scans.push_back({scan_id::resonance_g22_05, "fig2b.toml", {"gravity.g=22.05"}, thick, f_scaled, lv, {"3.1"}});
}

// The robustness checks (Sec. 3.3 and the conclusion), on the particle level only.
void add_check_scans(PaperPlan& plan, const PaperGrids& g, const std::vector<std::string>& levels) {
  const auto lv = levels_among({"particles"}, levels);
  // The free height: r(v)'s maximum near n = 1 resolved finely enough to place it between grid
  // points (3.3.gap_trend); r = 0.95 far enough in n to hold its maximum (3.3.gap_r095).
  const std::vector<double> n_gap = g.full ? std::vector<double>{0.25, 0.5, 0.75, 1, 1.25, 1.5, 2, 2.5, 3, 4}
                                           : std::vector<double>{0.5, 1, 1.5, 2, 3};
  const std::vector<double> n_gap_r095 = g.full ? std::vector<double>{0.5, 1, 1.5, 2, 3, 4, 5, 6, 8}
                                                : std::vector<double>{1, 2, 3, 4, 6};
  for (const char* gap : {"0.005", "0.015", "0.05"})
    plan.scans.push_back({std::string(scan_id::check_gap) + gap, "fig2b.toml", {std::string("box.gap=") + gap}, n_gap, {20}, lv, {"checks"}});
  for (const char* gap : {"0.005", "0.015", "0.05"})
    plan.scans.push_back({std::string(scan_id::check_gap_r095) + gap, "fig2c.toml", {std::string("box.gap=") + gap}, n_gap_r095, {20},
                          lv, {"checks"}});
  // |r_t| = 0.95: a tangential loss no larger than the normal one at r = 0.95 (3.3.rotation_near_one).
  for (const char* rt : {"-1", "-0.95", "0", "0.95"})
    plan.scans.push_back({std::string(scan_id::check_rt) + rt, "fig2c.toml", {std::string("rotation.tangential=") + rt},
                          g.n_checks, {20}, lv, {"checks"}});
  // The box width for both laws: 3.3.width (r(v), n = 1, 2) and conclusion.robust (the shapes).
  for (const char* width : {"0.1", "0.2", "0.4"}) {
    plan.scans.push_back({std::string(scan_id::check_width) + width, "fig2b.toml", {std::string("box.width=") + width}, g.n_checks,
                          {20}, lv, {"checks"}});
    plan.scans.push_back({std::string(scan_id::check_width_r095) + width, "fig2c.toml", {std::string("box.width=") + width},
                          g.n_checks, {20}, lv, {"checks"}});
  }
  // f x 10 from 20 Hz, 25 mm: at the same V (A / 10) and at the same Gamma (A / 100).
  plan.scans.push_back({scan_id::check_f20, "fig2b.toml", {}, {1, 2}, {20}, lv, {"checks"}});
  plan.scans.push_back({scan_id::check_f200_A2_5mm, "fig2b.toml", {"piston.stroke=0.0025"}, {1, 2}, {200}, lv, {"checks"}});
  plan.scans.push_back({scan_id::check_f200_A0_25mm, "fig2b.toml", {"piston.stroke=0.00025"}, {1, 2}, {200}, lv, {"checks"}});
}

void refuse_unknown_figures(const std::vector<std::string>& figures) {
  for (auto& f : figures)
    if (!(f == "1" || f == "2b" || f == "2c" || f == "2d" || f == "3" || f == "3.1" || f == "4a" || f == "4b" || f == "4c" ||
          f == "4d" || f == "checks"))
      throw InputError("paper", "--figure", "\"" + f + "\"; allowed: 1, 2b, 2c, 2d, 3, 3.1, 4a, 4b, 4c, 4d, checks");
}

}  // namespace

PaperPlan paper_plan(const PaperOptions& o) {
  const PaperGrids g = paper_grids(o.resolution == PaperOptions::Resolution::full);
  PaperPlan plan;
  plan.run_overrides = g.full ? std::vector<std::string>{"run.cycles=400", "run.transient=100"}
                              : std::vector<std::string>{"run.cycles=40", "run.transient=20", "run.batches=10"};
  const std::vector<std::string>& all = o.levels;
  auto want = [&](std::initializer_list<const char*> figs) {
    if (o.figures.empty()) return true;
    for (auto f : figs)
      if (std::find(o.figures.begin(), o.figures.end(), std::string(f)) != o.figures.end()) return true;
    return false;
  };
  if (want({"2b", "4d"})) plan.scans.push_back({scan_id::gravity_rv, "fig2b.toml", {}, g.n, g.f, all, {"2b", "4d"}});
  if (want({"2c", "4c"})) plan.scans.push_back({scan_id::gravity_r095, "fig2c.toml", {}, g.n, g.f, all, {"2c", "4c"}});
  if (want({"2d"})) plan.scans.push_back({scan_id::gravity_r070, "fig2d.toml", {"tc.time=1e-5"}, g.n, g.f, all, {"2d"}});
  // Without gravity the claims of Fig. 4b read the density profile (the clustered state).
  const std::vector<std::string> profiles{"measure.profiles=true", "measure.profiles.bins=30"};
  if (want({"4a"})) plan.scans.push_back({scan_id::nogravity_r095, "fig4a.toml", profiles, g.n, g.f, all, {"4a"}});
  if (want({"4b"})) plan.scans.push_back({scan_id::nogravity_rv, "fig4b.toml", profiles, g.n, g.f, all, {"4b"}});
  if (want({"3.1"})) add_section_3_1_scans(plan, g, all);
  if (want({"3"})) {
    // Fig. 3's profiles at the piston's lowest position: the first of 10 phase bins.
    const std::vector<std::string> phase_profiles{"measure.profiles=true", "measure.profiles.bins=30",
                                                  "measure.profiles.phase_bins=10"};
    plan.scans.push_back({scan_id::fig3a, "fig3a.toml", phase_profiles, {3}, {30}, all, {"3"}});
    plan.scans.push_back({scan_id::fig3b, "fig3b.toml", phase_profiles, {3}, {30}, all, {"3"}});
  }
  if (want({"checks"})) add_check_scans(plan, g, all);
  refuse_unknown_figures(o.figures);
  return plan;
}

}  // namespace vgas::compare
