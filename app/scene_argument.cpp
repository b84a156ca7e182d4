#include "app/scene_argument.hpp"

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"

namespace vgas::cli {

void SceneArgument::add_to(CLI::App& command, bool required) {
  auto* opt = command.add_option("scene", path, "scene TOML file" + std::string(required ? "" : " (default: the embedded default scene)"));
  if (required) opt->required();
  command.add_option("--set", overrides, "override a scene value, e.g. --set piston.frequency=20")->type_name("KEY=VALUE");
}

Scene SceneArgument::load() const {
  const SceneSections sections = compare::scene_sections();
  return path.empty() ? default_scene(overrides, sections) : load_scene(path, overrides, sections);
}

}  // namespace vgas::cli
