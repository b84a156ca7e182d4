#pragma once
// The scene sections a level's own tests read scenes with: each test executable of a level links
// that level alone (tests/CMakeLists.txt), not compare's registry of all levels
// (compare::scene_sections()), so it passes its level's section to the scene loader itself.
#include "core/scene/scene_section.hpp"
#include "dsmc/settings.hpp"
#include "hydro/settings.hpp"
#include "particles/settings.hpp"

namespace vgas_test {

inline vgas::SceneSections dsmc_only() { return {vgas::dsmc::settings_section()}; }
inline vgas::SceneSections hydro_only() { return {vgas::hydro::settings_section()}; }
inline vgas::SceneSections particles_only() { return {vgas::particles::settings_section()}; }

}  // namespace vgas_test
