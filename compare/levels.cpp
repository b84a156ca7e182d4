#include "compare/levels.hpp"

#include <sstream>

#include "core/run/non_finite.hpp"
#include "core/scene/errors.hpp"
#include "dsmc/level.hpp"
#include "hydro/level.hpp"
#include "particles/level.hpp"

namespace vgas::compare {

// The one registration list: one line per level.
const LevelRegistry& registered_levels() {
  static const LevelRegistry levels{
      particles::level(),
      dsmc::level(),
      hydro::level(),
  };
  return levels;
}

const LevelDescriptor* find_level(const std::string& name, const LevelRegistry& levels) {
  for (const auto& l : levels)
    if (l.name == name) return &l;
  return nullptr;
}

const LevelDescriptor& level_named(const std::string& name, const LevelRegistry& levels) {
  if (const LevelDescriptor* l = find_level(name, levels)) return *l;
  throw InputError("--level", "level", "\"" + name + "\" is not a level; allowed: " + level_names_text(levels));
}

const LevelDescriptor* closure_level(const LevelRegistry& levels) {
  for (const auto& d : levels)
    if (d.continuum_closures) return &d;
  return nullptr;
}

std::vector<std::string> level_names(const LevelRegistry& levels) {
  std::vector<std::string> names;
  for (const auto& l : levels) names.push_back(l.name);
  return names;
}

std::string level_names_text(const LevelRegistry& levels) {
  std::string out;
  for (const auto& l : levels) out += (out.empty() ? "" : ", ") + l.name;
  return out;
}

SceneSections scene_sections(const LevelRegistry& levels) {
  SceneSections out;
  for (const auto& l : levels)
    if (!l.scene_section.name.empty()) out.push_back(l.scene_section);
  return out;
}

SolveFunction solver_for(const std::string& level) {
  // Every run the CLI makes goes through here: a non-finite observable or error is flagged once,
  // whatever the level (core/run/non_finite.hpp).
  return [solve = level_named(level).solve](const Scene& scene, const RunControl& control, Progress& progress) {
    Result r = solve(scene, control, progress);
    flag_non_finite(r);
    return r;
  };
}

std::vector<std::string> parse_level_list(const std::string& text, const LevelRegistry& levels) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    level_named(item, levels);  // validates the name
    out.push_back(item);
  }
  if (out.empty())
    throw InputError("--levels", "levels", "empty; allowed: a comma-separated list of " + level_names_text(levels));
  return out;
}

}  // namespace vgas::compare
