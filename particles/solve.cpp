#include "particles/solve.hpp"

#include "core/steady_state.hpp"
#include "particles/engine_entry.hpp"
#include "particles/memory_estimate.hpp"

namespace vgas::particles {

Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  refuse_if_too_large(scene);  // before anything is allocated
  Result r = run_selected_engine(scene, control, progress);
  flag_if_no_steady_state(scene, r);
  return r;
}

}  // namespace vgas::particles
