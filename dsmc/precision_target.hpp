#pragma once
// What a DSMC run may not be stopped on (run.rel_error_of), and why: the clustering contrast. Its
// stated error at the lengths a target stops at is too low, measured over 96 seeds of the default
// physics (docs/accuracy.md, "The clustering contrast: where its slow correlations come from"):
// runs stopped at 2% on it scatter 1.58 x their stated errors, fixed 40-cycle runs 1.17 x (5 cell
// columns) and 1.32 x (one column, where the contrast is that of diffusing disks). The particle
// level takes the target.
#include "core/scene.hpp"

namespace vgas::dsmc {

// InputError naming run.rel_error_of (and the file or --set) when run.rel_error targets the
// clustering contrast; before a run and in `vgas check`.
void refuse_untrusted_targets(const Scene& scene);

}  // namespace vgas::dsmc
