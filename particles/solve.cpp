#include "particles/solve.hpp"

#include "core/run/steady_state.hpp"
#include "core/scene/level_laws.hpp"
#include "particles/engine_entry.hpp"
#include "particles/memory_estimate.hpp"

namespace vgas::particles {

void refuse_unusable_laws(const Scene& scene) { refuse_uncompiled_laws<BuiltinLaws>(scene, "particle"); }

Result solve(const Scene& scene, const RunControl& control, Progress& progress) {
  refuse_unusable_laws(scene);
  refuse_if_too_large(scene);  // before anything is allocated
  Result r = run_selected_engine(scene, control, progress);
  flag_if_no_steady_state(scene, r);
  return r;
}

}  // namespace vgas::particles
