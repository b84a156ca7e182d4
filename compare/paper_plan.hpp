#pragma once
// What `vgas paper` runs: one scan per scene of the paper (shared between the figures that use
// the same scene, e.g. Fig. 2b and Fig. 4d), the snapshots of Fig. 3 and the checks of Sec. 3.3,
// at quick or full resolution.
#include <algorithm>
#include <string>
#include <vector>

#include "compare/commands.hpp"

namespace vgas::compare {

struct PaperScan {
  std::string id;          // file stem under data/, e.g. "gravity_rv"
  std::string scene_file;  // data/scenes/<...>.toml
  std::vector<std::string> overrides;
  std::vector<double> layers, frequencies;
  std::vector<std::string> levels;
  std::vector<std::string> figures;  // which figures use it ("2b", "4d", "3", "checks", ...)

  // What it is drawn as, from its figures: the snapshots and phase profiles of Fig. 3, the
  // robustness checks of Sec. 3.3 (claims only), or else a sweep drawn as P(n), theta(n).
  bool is_snapshot_scan() const { return uses("3"); }
  bool is_check_scan() const { return uses("checks"); }
  bool uses(const std::string& figure) const {
    return std::find(figures.begin(), figures.end(), figure) != figures.end();
  }
};

struct PaperPlan {
  std::vector<PaperScan> scans;
  std::vector<std::string> run_overrides;  // cycles, transient for the resolution
};

PaperPlan paper_plan(const PaperOptions& options);
// Each scan's base scene: its scene file with the plan's run overrides, then its own.
std::vector<Scene> paper_base_scenes(const PaperPlan& plan);
std::string scenes_directory();  // VGAS_DATA/scenes, or the source tree's data/scenes

}  // namespace vgas::compare
