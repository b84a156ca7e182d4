#pragma once
// The particles level as compare/ and app/ see it (core/run/level_descriptor.hpp; registered in
// compare/levels.cpp).
#include "core/run/level_descriptor.hpp"

namespace vgas::particles {

const LevelDescriptor& level();

}  // namespace vgas::particles
