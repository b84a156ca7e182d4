#pragma once
// The hydro level as compare/ and app/ see it (core/level_descriptor.hpp; registered in
// compare/levels.cpp).
#include "core/level_descriptor.hpp"

namespace vgas::hydro {

const LevelDescriptor& level();

}  // namespace vgas::hydro
