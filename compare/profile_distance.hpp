#pragma once
// Distance between two profiles of the same field from two levels (docs/compare.md):
//   D(a, b) = || a - b ||_2 / ( (|| a ||_2 + || b ||_2) / 2 ),
// the L2 norms over z on the common part of both grids, b linearly interpolated (GSL) onto a's grid.
// Zero for identical profiles, symmetric up to the interpolation, at most 2. NaN bins are skipped.
#include <vector>

namespace vgas::compare {

double profile_distance(const std::vector<double>& z_a, const std::vector<double>& a, const std::vector<double>& z_b,
                        const std::vector<double>& b);

}  // namespace vgas::compare
