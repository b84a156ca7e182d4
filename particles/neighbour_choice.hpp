#pragma once
// Which neighbour structure a scene runs with ([particles] neighbours; docs/particles.md,
// "Neighbour structures"): the scene's word, or for "auto" the structure measured faster there.
#include "core/scene/scene.hpp"
#include "particles/settings.hpp"

namespace vgas::particles {

// Whether this build has the neighbour-list engines (CMake option VGAS_NEIGHBOUR_LISTS, off by
// default: measured slower than cells everywhere, see below; particles/CMakeLists.txt).
inline constexpr bool neighbour_lists_built = VGAS_NEIGHBOUR_LISTS;
// Why "lists" is refused in a build without them, and how to get them (the error's text).
inline const char* lists_not_built_message() {
  return "\"lists\" is not in this build: the neighbour-list engines are built only with the CMake option "
         "VGAS_NEIGHBOUR_LISTS (cmake -S . -B build -DVGAS_NEIGHBOUR_LISTS=ON; docs/particles.md, \"Neighbour "
         "structures\"); allowed in this build: \"auto\", \"cells\"";
}

// "auto" is cells in every scene [choice, docs/particles.md "Neighbour structures"]: measured
// (interleaved, pair collisions per CPU second) the lists are 12-17% slower in the elastic gas at
// area fraction 0.6, within noise at 0.7 (+3% at N = 300, -1% at N = 10^4), slower below 0.6 and
// 3-4x slower in vibrated beds, whose dilute layers leave their shells at every flight. The
// switch stays (particles/neighbour_choice.cpp) so that a faster structure can take over where it
// is measured to be faster. "lists" in a build without them is refused when the scene is read
// (particles/settings.cpp); a Scene set to lists in code is refused here, naming the key.
bool use_neighbour_lists(const Scene& scene);

}  // namespace vgas::particles
