#pragma once
// A level's own scene section, declared by the level (<level>/settings.cpp) through its descriptor
// (core/run/level_descriptor.hpp) and handed to the scene loader (core/io/scene_io.hpp) by the registry
// (compare/levels.hpp, scene_sections()): core/ reads the shared sections and leaves each level's
// section to the level's reader, and refuses a section nobody declared.
#include <any>
#include <functional>
#include <string>
#include <vector>

namespace vgas {

struct Scene;
class TableReader;

// One line of `vgas check` (describe_scene): a label and its text.
struct SceneLine {
  std::string label;
  std::string text;
};

struct SceneSection {
  std::string name;  // [name] in the scene file, and the prefix of its keys in errors and --set
  // Reads and range-checks the section (an absent section reads as an empty table: every key its
  // default) and returns the level's value for Scene::level_sections. `shared` holds the shared
  // sections as read, each key range-checked; their cross-checks (e.g. that the disks are countable)
  // run after the levels' readers. Errors go through the TableReader (file, line, "name.key",
  // allowed range); unknown keys via reject_unknown.
  std::function<std::any(TableReader& table, const Scene& shared)> read;
  // Its lines in `vgas check` (empty, or none, for a section that adds nothing there).
  std::function<std::vector<SceneLine>(const Scene&)> describe;
};

// The sections a scene may hold besides the shared ones.
using SceneSections = std::vector<SceneSection>;

}  // namespace vgas
