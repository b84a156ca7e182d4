#pragma once
// Errors about a scene's values, blamed on the place the value came from: a --set override or the
// scene's file (docs/errors.md).
#include <string>
#include <vector>

#include "core/scene/errors.hpp"
#include "core/scene/scene.hpp"

namespace vgas {

// Whether `key` ("section.key", or a table such as "measure.profiles") was given a value, or one of
// its keys a value, by one of the --set overrides.
bool overridden(const std::vector<std::string>& overrides, const std::string& key);

// An InputError about a value of a loaded scene found after loading (e.g. a level's memory
// estimate): blamed on --set when an override gave `key` its value, else on the scene's file.
[[noreturn]] void throw_scene_error(const Scene& scene, const std::string& key, const std::string& problem);

}  // namespace vgas
