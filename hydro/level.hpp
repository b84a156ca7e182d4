#pragma once
// The hydro level as compare/ and app/ see it (core/run/level_descriptor.hpp; registered in
// compare/levels.cpp).
#include "core/run/level_descriptor.hpp"

namespace vgas::hydro {

// The level's name in scenes, Results and the registry: a Result whose level is another one is no
// warm start for this one.
inline constexpr const char* level_name = "hydro";

const LevelDescriptor& level();

}  // namespace vgas::hydro
