#include "dsmc/solve.hpp"

#include "core/steady_state.hpp"
#include "dsmc/vibrated_box.hpp"

namespace vgas::dsmc {

// Single-threaded per run (RunControl::threads is not used): the result depends only on the
// scene's seed; scans parallelise over points.
Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  require_steady_state_possible(scene, "DSMC");
  VibratedBox box(scene, control, progress);
  return box.run();
}

}  // namespace vgas::dsmc
