#pragma once
// The [particles] section of a scene: the event-driven level's neighbour structure
// (docs/particles.md, "Neighbour structures"). Read in particles/settings.cpp, declared through the
// level's descriptor (particles/level.cpp).
#include "core/scene/scene.hpp"
#include "core/scene/scene_section.hpp"

namespace vgas::particles {

struct Settings {
  // cells: the lab-frame cell grid with cell-crossing events; lists: per-disk neighbour lists with
  // a displacement shell; automatic: chosen from the scene (particles/neighbour_choice.hpp).
  enum class Neighbours { automatic, cells, lists } neighbours = Neighbours::automatic;
};

// The scene's [particles] settings; the defaults when it holds none (a Scene built in code).
const Settings& settings(const Scene& scene);
// The same, to change a setting (tests, benchmarks); the defaults are stored first when absent.
Settings& settings(Scene& scene);

// The section's name and reader, for the level's descriptor.
SceneSection settings_section();

}  // namespace vgas::particles
