#include "particles/neighbour_choice.hpp"

#include "core/scene/scene_error.hpp"

namespace vgas::particles {

bool use_neighbour_lists(const Scene& scene) {
  switch (settings(scene).neighbours) {
    case Settings::Neighbours::cells: return false;
    case Settings::Neighbours::lists:
      if (!neighbour_lists_built) throw_scene_error(scene, "particles.neighbours", lists_not_built_message());
      return true;
    case Settings::Neighbours::automatic: break;
  }
  return false;
}

}  // namespace vgas::particles
