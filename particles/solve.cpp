#include "particles/solve.hpp"

#include "particles/engine_entry.hpp"

namespace vgas::particles {

Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  return run_selected_engine(scene, control, progress);
}

}  // namespace vgas::particles
