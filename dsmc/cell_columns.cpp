#include "dsmc/cell_columns.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/run/profile_grid.hpp"
#include "core/scene/scene_error.hpp"

namespace vgas::dsmc {

namespace {

// Fewer rows than this smear the bed's density over the box (dsmc/cell_columns.hpp) [choice].
constexpr int fewest_rows = 8;

}  // namespace

int simulated_disks(const Settings& knobs, int real_disks) {
  return std::max(1, static_cast<int>(std::min(std::round(knobs.sim_per_real * real_disks), 2e9)));
}

int most_columns(const Settings& knobs, int real_disks) {
  return std::max(1, simulated_disks(knobs, real_disks) / (fewest_rows * knobs.min_per_cell));
}

bool leaves_enough_rows(const Settings& knobs, int real_disks, int columns) {
  return columns <= most_columns(knobs, real_disks);
}

CellColumns cell_columns(const Scene& s) {
  const Settings& knobs = settings(s);
  if (knobs.cells_x > 0) return {knobs.cells_x, fmt::format("{} column{} (dsmc.cells_x)", knobs.cells_x, knobs.cells_x == 1 ? "" : "s")};
  if (!s.measure.clustering) return {1, "rows over the whole width (1D; dsmc.cells_x = 0, clustering off)"};
  const int most = most_columns(knobs, s.disk_count());
  // Measuring clustering changes the dynamics: it needs partners drawn near each other across x, in
  // cells as narrow as the measure's columns (core clustering_columns) where the rows allow it.
  const int count = std::min(clustering_columns(s.box.width, s.grains.diameter), most);
  return {count, fmt::format("{} column{}, chosen because measure.clustering asks for horizontal structure "
                             "(the clustering measure's ~5 d columns, at most N_sim / (8 min_per_cell) = {}); pin with "
                             "dsmc.cells_x",
                             count, count == 1 ? "" : "s", most)};
}

void refuse_too_few_rows(const Scene& s) {
  const Settings& knobs = settings(s);
  if (leaves_enough_rows(knobs, s.disk_count(), knobs.cells_x)) return;
  const int most = most_columns(knobs, s.disk_count());
  throw_scene_error(s, "dsmc.cells_x",
                    fmt::format("{} columns leave fewer than 8 rows of min_per_cell = {} simulated disks per column "
                                "({} simulated disks); allowed: 0 <= cells_x <= N_sim / (8 min_per_cell) = {}, or "
                                "raise dsmc.sim_per_real or lower dsmc.min_per_cell",
                                knobs.cells_x, knobs.min_per_cell, simulated_disks(knobs, s.disk_count()), most));
}

namespace {

// The sim_per_real that gives `columns` columns at the scene's min_per_cell (most_columns >= columns).
double sim_per_real_for(const Scene& s, int columns) {
  return double(columns) * fewest_rows * settings(s).min_per_cell / s.disk_count();
}

// What resolves `needed` columns: more simulated disks (or fewer per cell) when the rows would not
// allow them, and the count itself (or the automatic one) when the scene pins fewer.
std::string resolving_settings(const Scene& s, int needed) {
  const Settings& knobs = settings(s);
  std::string out;
  if (!leaves_enough_rows(knobs, s.disk_count(), needed)) {
    out = fmt::format("raise dsmc.sim_per_real to >= {:.3g}", sim_per_real_for(s, needed));
    if (const int fewer = simulated_disks(knobs, s.disk_count()) / (fewest_rows * needed); fewer >= fewest_per_cell)
      out += fmt::format(" or lower dsmc.min_per_cell to <= {}", fewer);
  }
  if (knobs.cells_x > 0)
    out += fmt::format("{}set dsmc.cells_x = {} (or 0, automatic)", out.empty() ? "" : ", and ", needed);
  return out;
}

}  // namespace

std::string unresolved_contrast_warning(const Scene& s) {
  if (!s.measure.clustering) return "";
  const int measure = clustering_columns(s.box.width, s.grains.diameter);
  const CellColumns cells = cell_columns(s);
  if (cells.count >= measure) return "";
  const Settings& knobs = settings(s);
  const std::string cause =
      knobs.cells_x > 0 ? fmt::format("dsmc.cells_x = {}", knobs.cells_x)
                        : fmt::format("N_sim / (8 min_per_cell) = {} / {}", simulated_disks(knobs, s.disk_count()),
                                      fewest_rows * knobs.min_per_cell);
  const double d = s.grains.diameter;
  const std::string effect =
      cells.count == 1 ? "no horizontal structure can form, so the clustering contrast is that of diffusing disks, "
                         "correlated over tens of cycles"
                       : "density inside a cell has no restoring force and no cluster can be narrower than a cell, so "
                         "the clustering contrast is biased (either way) and its stated error low";
  return fmt::format("{} DSMC cell column{} ({}), {:.3g} d wide, against the clustering measure's {} columns of {:.3g} d: {}; "
                     "to resolve the measure {}",
                     cells.count, cells.count == 1 ? "" : "s", cause, s.box.width / cells.count / d, measure,
                     s.box.width / measure / d, effect, resolving_settings(s, measure));
}

}  // namespace vgas::dsmc
