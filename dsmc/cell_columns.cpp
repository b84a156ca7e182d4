#include "dsmc/cell_columns.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/scene_io.hpp"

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

namespace {

// The automatic columns' width bound: about 5 d each [choice], at least 1.
int columns_by_width(const Scene& s) { return std::max(1, static_cast<int>(s.box.width / (5.0 * s.grains.diameter))); }

}  // namespace

CellColumns cell_columns(const Scene& s) {
  const Settings& knobs = settings(s);
  if (knobs.cells_x > 0) return {knobs.cells_x, fmt::format("{} column{} (dsmc.cells_x)", knobs.cells_x, knobs.cells_x == 1 ? "" : "s")};
  if (!s.measure.clustering) return {1, "rows over the whole width (1D; dsmc.cells_x = 0, clustering off)"};
  const int by_width = columns_by_width(s);
  const int most = most_columns(knobs, s.disk_count());
  const int count = std::min(by_width, most);
  // Measuring clustering changes the dynamics: it needs partners drawn near each other across x.
  return {count, fmt::format("{} column{}, chosen because measure.clustering asks for horizontal structure "
                             "(~5 d wide, at most N_sim / (8 min_per_cell) = {}); pin with dsmc.cells_x",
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

bool one_column_clustering(const Scene& s) { return s.measure.clustering && cell_columns(s).count == 1; }

// The sim_per_real that gives two columns at the scene's min_per_cell (most_columns >= 2).
double sim_per_real_for_two_columns(const Scene& s) {
  return 2.0 * fewest_rows * settings(s).min_per_cell / s.disk_count();
}

}  // namespace

std::string one_column_contrast_warning(const Scene& s) {
  if (!one_column_clustering(s)) return "";
  const Settings& knobs = settings(s);
  const bool pinned = knobs.cells_x > 0;
  const std::string cause = pinned ? "dsmc.cells_x = 1"
                                   : fmt::format("N_sim / (8 min_per_cell) = {} / {} < 2",
                                                 simulated_disks(knobs, s.disk_count()), fewest_rows * knobs.min_per_cell);
  const std::string remedy =
      pinned                     ? "set dsmc.cells_x = 0 (automatic) or above 1"
      : columns_by_width(s) < 2  ? "pin dsmc.cells_x >= 2 within N_sim / (8 min_per_cell) (the box is narrower than two 5 d wide columns)"
                                 : fmt::format("raise dsmc.sim_per_real to >= {:.3g} or lower dsmc.min_per_cell",
                                               sim_per_real_for_two_columns(s));
  return fmt::format("one DSMC cell column ({}): no horizontal structure can form, so the clustering contrast is that "
                     "of diffusing disks, correlated over tens of cycles; for columns {}",
                     cause, remedy);
}

}  // namespace vgas::dsmc
