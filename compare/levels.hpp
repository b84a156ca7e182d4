#pragma once
// The registry of levels: compare/ is written once against the solver contract and asks a level's
// descriptor (core/run/level_descriptor.hpp) what it needs to know, never its name. Adding a level is
// its folder (with its `level()` descriptor) and one line in registered_levels().
#include <string>
#include <vector>

#include "core/run/level_descriptor.hpp"
#include "core/run/solver.hpp"
#include "core/scene/scene.hpp"

namespace vgas::compare {

using LevelRegistry = std::vector<LevelDescriptor>;

// The registered levels, in the order reports and overlays list them: particles, dsmc, hydro.
// Every lookup below reads this list unless given another (tests add stand-in levels that way).
const LevelRegistry& registered_levels();

// The level named `name`, or null.
const LevelDescriptor* find_level(const std::string& name, const LevelRegistry& levels = registered_levels());
// The level named `name`; InputError naming --level with the allowed names otherwise.
const LevelDescriptor& level_named(const std::string& name, const LevelRegistry& levels = registered_levels());

// The first level that declares continuum closures (the closure test's relations), or null.
const LevelDescriptor* closure_level(const LevelRegistry& levels = registered_levels());

std::vector<std::string> level_names(const LevelRegistry& levels = registered_levels());
// "particles, dsmc, hydro": the allowed names in an error message.
std::string level_names_text(const LevelRegistry& levels = registered_levels());

// The levels' own scene sections ([particles], [dsmc], [hydro]), for the scene loader: every scene
// the app and compare read (core/io/scene_io.hpp, core/io/result_io.hpp) is read with these.
SceneSections scene_sections(const LevelRegistry& levels = registered_levels());

// The registered level's functions (a SolverLookup, compare/scan.hpp); InputError for an unknown name.
SolveFunction solver_for(const std::string& level);
// InputError for an unknown or no name.
std::vector<std::string> parse_level_list(const std::string& comma_separated, const LevelRegistry& levels = registered_levels());

}  // namespace vgas::compare
