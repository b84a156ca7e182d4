#pragma once
// Which neighbour structure a scene runs with ([particles] neighbours; docs/particles.md,
// "Neighbour structures"): the scene's word, or for "auto" the structure measured faster there.
#include "core/scene.hpp"
#include "particles/settings.hpp"

namespace vgas::particles {

// "auto" is cells in every scene [choice, docs/particles.md "Neighbour structures"]: measured
// (interleaved, pair collisions per CPU second) the lists are 12-17% slower in the elastic gas at
// area fraction 0.6, within noise at 0.7 (+3% at N = 300, -1% at N = 10^4), slower below 0.6 and
// 3-4x slower in vibrated beds, whose dilute layers leave their shells at every flight. The
// switch stays here so that a faster structure can take over where it is measured to be faster.
inline bool use_neighbour_lists(const Scene& scene) {
  switch (settings(scene).neighbours) {
    case Settings::Neighbours::cells: return false;
    case Settings::Neighbours::lists: return true;
    case Settings::Neighbours::automatic: break;
  }
  return false;
}

}  // namespace vgas::particles
