#pragma once
// The columns of the DSMC cells and why (docs/dsmc.md, "2D cells"; docs/accuracy.md, "The DSMC cell
// geometry"): one rule shared by the level (dsmc/vibrated_box.cpp), its refusal of an explicit count
// that leaves too few rows (before a run and in `vgas check`), `vgas check`'s description, and the
// ladders of `vgas accuracy` (dsmc/level.cpp).
#include <string>

#include "core/scene/scene.hpp"
#include "dsmc/settings.hpp"

namespace vgas::dsmc {

// round(sim_per_real N), at least 1 (the level refuses more than 5e7 itself).
int simulated_disks(const Settings& knobs, int real_disks);

// The most columns that leave at least 8 rows' worth of disks: a row holds min_per_cell simulated
// disks per column, so N_sim / (8 min_per_cell), at least 1. Beyond it the rows smear the bed's
// density over the box: 20 columns at the default scene's 800 simulated disks put P 75% high.
int most_columns(const Settings& knobs, int real_disks);

// Whether `columns` columns leave those 8 rows (columns <= most_columns): the rule of
// refuse_too_few_rows, which `vgas accuracy`'s DSMC ladders keep to (dsmc/level.cpp).
bool leaves_enough_rows(const Settings& knobs, int real_disks, int columns);

struct CellColumns {
  int count = 1;
  std::string why;  // for `vgas check`
};

// dsmc.cells_x when given; else, when the scene asks for horizontal structure (measure.clustering),
// the clustering measure's columns (core clustering_columns, about 5 d), at most most_columns
// [choice]; else 1 (rows over the whole width).
CellColumns cell_columns(const Scene& scene);

// InputError naming dsmc.cells_x (and the file or --set) when it exceeds most_columns. Refused before
// a run, not when a scene is read: a result file holding such a scene stays readable.
void refuse_too_few_rows(const Scene& scene);

// Cells wider than the clustering measure's columns (core/run/profile_grid.hpp, about 5 d) while
// measure.clustering (docs/accuracy.md, "Cells as narrow as the measure's columns"). Partners are
// drawn uniformly in a cell and its collision rate is its mean density's, so density structure
// inside a cell has no restoring force and a cluster cannot be narrower than a cell. Measured (the
// contrast of the real bed): default scene, 5 columns against the measure's 20, 1.017 against 1.001
// and spread / stated error 1.18 against 1.05 over 96 seeds; Fig. 3b, 7 columns against 20, 1.31
// against 2.64 (particles 2.30) with P 13% low against 1% high. On one column no horizontal
// structure forms at all. What the result says ("" when the cells resolve the measure or the scene
// does not measure clustering), with the settings that resolve it.
std::string unresolved_contrast_warning(const Scene& scene);

}  // namespace vgas::dsmc
