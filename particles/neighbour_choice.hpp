#pragma once
// Which neighbour structure a scene runs with ([particles] neighbours; docs/particles.md,
// "Neighbour structures"): the scene's word, or for "auto" the structure measured faster there.
#include "core/scene.hpp"

namespace vgas::particles {

// [choice, docs/particles.md] lists from a mean area fraction of kListsFromAreaFraction up (the
// measured crossover of the elastic gas in a square box); cells below, and for every vibrated bed.
inline constexpr double kListsFromAreaFraction = 0.5;

inline bool use_neighbour_lists(const Scene& scene) {
  switch (scene.particles.neighbours) {
    case ParticlesSpec::Neighbours::cells: return false;
    case ParticlesSpec::Neighbours::lists: return true;
    case ParticlesSpec::Neighbours::automatic: break;
  }
  return scene.area_fraction() >= kListsFromAreaFraction;
}

}  // namespace vgas::particles
