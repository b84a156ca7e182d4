#pragma once
// Reading a Scene from TOML (toml++) with validation, and describing it (docs/architecture.md, "Scenes: simulate only what is asked for").
// Every rejection is an InputError naming the file, the line, the key and the allowed range.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/scene/scene_key.hpp"
#include "core/scene/scene_section.hpp"

namespace vgas {

// `overrides` are "section.key=value" strings (the CLI's --set), applied on top of the file and
// validated like it; value is TOML (a number, "string", true, { inline = 1 }) or a bare word.
// `levels` are the levels' own sections the scene may hold, each read by its level's reader
// (core/scene/scene_section.hpp); the app and compare pass the registered ones (compare::scene_sections()).
// With none, a level's section is refused as unknown and the Scene holds no level settings (each
// level's accessor then gives its defaults): core/'s own tests read scenes so.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {}, const SceneSections& levels = {});
// `laws` are the restitution laws a scene may name (a test extends the built-in list).
Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {}, const SceneSections& levels = {},
                  const LawCatalog& laws = builtin_law_catalog());

// Every key a scene may hold with the given levels' sections and laws (each law's parameters under
// [restitution] and [wall_restitution]), with its default and allowed range as the loader reads
// them: the readers run on no table in listing mode. docs/scenes.md's key table is tested against it.
std::vector<SceneKey> scene_keys(const SceneSections& levels = {}, const LawCatalog& laws = builtin_law_catalog());

// The default demo scene (data/scenes/default.toml, embedded at build time).
Scene default_scene(const std::vector<std::string>& overrides = {}, const SceneSections& levels = {});
const std::string& default_scene_text();

// The parsed values, one object per section, in SI units (for JSON and HDF5 attributes).
nlohmann::json scene_to_json(const Scene& scene);
// Derived quantities and the effects the scene turns on, for `vgas check`, with the lines of the
// given levels' sections.
std::string describe_scene(const Scene& scene, const SceneSections& levels = {});

}  // namespace vgas
