#include "core/scene/scene_error.hpp"

namespace vgas {

bool overridden(const std::vector<std::string>& overrides, const std::string& key) {
  for (auto& o : overrides) {
    const std::string k = o.substr(0, o.find('='));
    const auto a = k.find_first_not_of(" \t"), b = k.find_last_not_of(" \t");
    if (a == std::string::npos) continue;
    const std::string given = k.substr(a, b - a + 1);
    if (given == key || given.rfind(key + ".", 0) == 0) return true;
  }
  return false;
}

void throw_scene_error(const Scene& scene, const std::string& key, const std::string& problem) {
  throw InputError(overridden(scene.overrides, key) ? "--set" : scene.source_file, key, problem);
}

}  // namespace vgas
