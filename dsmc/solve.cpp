#include "dsmc/solve.hpp"

#include "dsmc/vibrated_box.hpp"

namespace vgas::dsmc {

// Single-threaded per run (RunControl::threads is not used): the result depends only on the
// scene's seed; scans parallelise over points.
Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  VibratedBox box(scene, control, progress);
  return box.run();
}

}  // namespace vgas::dsmc
