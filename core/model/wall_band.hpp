#pragma once
// Heights a disk's centre may take beside a wall (core/run/walls.hpp): the piston bounds them from
// below, the lid from above; the box's band is the intersection of its walls'.
#include <algorithm>
#include <limits>

namespace vgas::walls {

struct Band {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();

  Band intersect(const Band& b) const { return {std::max(lo, b.lo), std::min(hi, b.hi)}; }
};

}  // namespace vgas::walls
