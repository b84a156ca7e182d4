#pragma once
// The grid in the normalised mass coordinate s = M / M_total in [0, 1] (docs/physics.md §5). Graded
// symmetrically towards both walls (the hot dilute layer at the piston, the cold dense layer under
// the lid) by a tanh map whose largest-to-smallest cell ratio is `grading` (1 = uniform).
#include <vector>

namespace vgas::hydro {

struct MassGrid {
  std::vector<double> s;  // nodes, s[0] = 0, s[K] = 1
  static MassGrid graded(int cells, double grading);
  int cells() const { return static_cast<int>(s.size()) - 1; }
};

}  // namespace vgas::hydro
