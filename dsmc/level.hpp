#pragma once
// The dsmc level as compare/ and app/ see it (core/level_descriptor.hpp; registered in
// compare/levels.cpp).
#include "core/level_descriptor.hpp"

namespace vgas::dsmc {

const LevelDescriptor& level();

}  // namespace vgas::dsmc
