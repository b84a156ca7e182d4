#pragma once
// The cost model behind `vgas paper --plan` (docs/paper.md, "Planning a run"): CPU seconds of one
// point, from a measured table (data/paper_cost.toml, written by scripts/measure-paper-cost).
// Particles and DSMC: CPU s per disk per cycle, a function of the scene, n and f; the continuum
// level: CPU s per periodic solve (it does not run cycles). Between the measured (n, f) the
// logarithm of the cost is interpolated bilinearly in (ln n, f) (GSL); outside them it is held at
// the nearest edge.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/scene.hpp"

namespace vgas::compare {

struct CostTable {
  std::vector<double> layers, frequencies;  // ascending, two or more each
  std::vector<std::vector<double>> cpu;     // cpu[i][j] at layers[i], frequencies[j]; > 0
};

class PaperCostModel {
 public:
  // Reads the table; InputError naming the file and key when it is malformed.
  static PaperCostModel load(const std::string& path);
  // The CPU seconds of one point of `level` on `scene`, whose base is the scene file `scene_file`
  // (e.g. "fig2b.toml"); a scene file without its own table uses fig2b.toml's.
  double point_cpu(const std::string& scene_file, const std::string& level, const Scene& scene) const;
  const std::string& measured() const { return measured_; }  // when and how the table was measured

 private:
  std::map<std::pair<std::string, std::string>, CostTable> tables_;  // (scene file, level)
  std::string measured_;
};

// VGAS_DATA/paper_cost.toml, or the source tree's data/paper_cost.toml.
std::string cost_model_path();

// Bilinear interpolation of ln(cpu) in (ln n, f), held at the edges (exposed for its unit test).
double interpolate_cost(const CostTable& t, double layers, double frequency);

}  // namespace vgas::compare
