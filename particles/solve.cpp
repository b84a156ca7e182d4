#include "particles/solve.hpp"

#include "core/steady_state.hpp"
#include "particles/engine_entry.hpp"
#include "particles/memory_estimate.hpp"

namespace vgas::particles {

Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  require_steady_state_possible(scene, "particle");
  refuse_if_too_large(scene);  // before anything is allocated
  return run_selected_engine(scene, control, progress);
}

}  // namespace vgas::particles
