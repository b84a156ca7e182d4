#pragma once
// The dsmc level as compare/ and app/ see it (core/run/level_descriptor.hpp; registered in
// compare/levels.cpp).
#include "core/run/level_descriptor.hpp"

namespace vgas::dsmc {

const LevelDescriptor& level();

}  // namespace vgas::dsmc
