#include "dsmc/solve.hpp"

#include "core/run/steady_state.hpp"
#include "core/scene/level_laws.hpp"
#include "dsmc/cell_columns.hpp"
#include "dsmc/memory_estimate.hpp"
#include "dsmc/precision_target.hpp"
#include "dsmc/vibrated_box.hpp"

namespace vgas::dsmc {

void refuse_unusable_laws(const Scene& scene) { refuse_uncompiled_laws<BuiltinLaws>(scene, "DSMC"); }

// Single-threaded per run (RunControl::threads is not used): the result depends only on the
// scene's seed; scans parallelise over points.
Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  refuse_unusable_laws(scene);
  refuse_too_few_rows(scene);
  refuse_untrusted_targets(scene);
  refuse_if_too_large(scene);  // before anything is allocated
  VibratedBox box(scene, control, progress);
  Result r = box.run();
  flag_if_no_steady_state(scene, r);
  if (const std::string w = unresolved_contrast_warning(scene); !w.empty()) r.messages["clustering"] = w;
  return r;
}

}  // namespace vgas::dsmc
