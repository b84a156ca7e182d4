#include "dsmc/precision_target.hpp"

#include <algorithm>

#include "core/result.hpp"
#include "core/scene_io.hpp"

namespace vgas::dsmc {

void refuse_untrusted_targets(const Scene& s) {
  const auto& targets = s.run.rel_error_of;
  if (!s.run.rel_error || std::find(targets.begin(), targets.end(), obs::clustering_contrast) == targets.end()) return;
  throw_scene_error(s, "run.rel_error_of",
                    "clustering_contrast cannot be a DSMC precision target: runs stopped on it state errors 1.6 x below "
                    "their seed-to-seed spread (docs/accuracy.md); allowed at the DSMC level: P, N_c, dI, T_total, "
                    "piston_force, T_bed (the particle level takes clustering_contrast), or fixed run.cycles");
}

}  // namespace vgas::dsmc
