#pragma once
// What a DSMC run may not be stopped on (run.rel_error_of), and why: the clustering contrast on cells
// wider than the clustering measure's columns (dsmc/cell_columns.hpp). Measured over 96 seeds of the
// default physics (docs/accuracy.md, "Cells as narrow as the measure's columns"): runs stopped on it
// at the default 5 columns scatter 1.46 x their stated errors; on 20 columns (sim_per_real = 16, as
// narrow as the measure's) 1.10, inside the band the particle level's 1.18 is held to.
#include "core/scene/scene.hpp"

namespace vgas::dsmc {

// InputError naming run.rel_error_of (and the file or --set) when run.rel_error targets the
// clustering contrast on such cells, with the settings that resolve them; before a run and in
// `vgas check`.
void refuse_untrusted_targets(const Scene& scene);

}  // namespace vgas::dsmc
