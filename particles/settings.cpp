#include "particles/settings.hpp"

#include "core/scene/table_reader.hpp"
#include "particles/neighbour_choice.hpp"

namespace vgas::particles {

namespace {

constexpr const char* section = "particles";

Settings read(TableReader& t) {
  Settings s;
  const std::string n = t.word("neighbours", "auto", {"auto", "cells", "lists"});
  if (n == "lists" && !neighbour_lists_built) t.fail("neighbours", nullptr, lists_not_built_message());
  s.neighbours = n == "cells"   ? Settings::Neighbours::cells
                 : n == "lists" ? Settings::Neighbours::lists
                                : Settings::Neighbours::automatic;
  t.reject_unknown({"neighbours"});
  return s;
}

}  // namespace

const Settings& settings(const Scene& scene) { return scene.level_sections.value_or_default<Settings>(section); }
Settings& settings(Scene& scene) { return scene.level_sections.value<Settings>(section); }

SceneSection settings_section() {
  return {section, [](TableReader& t, const Scene&) { return std::any(read(t)); }, nullptr};
}

}  // namespace vgas::particles
