#include "particles/invariants.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "core/scene/errors.hpp"

namespace vgas::particles {

void check_invariants(const InvariantInput& in, double& max_overlap, Result& out) {
  const EngineConstants& c = in.c;
  const DisksAt& at = in.at;
  const CellGrid& grid = in.grid;
  double worst_overlap = 0, worst_outside = 0;
  const double zp = in.piston_z;
  const int nc = grid.columns();
  for (int i = 0; i < c.N; ++i) {
    const Disk& a = in.disks[i];
    const double x = at.x[i], z = at.z[i];
    worst_outside = std::max({worst_outside, (zp + c.radius - z) / c.d, (z - (c.z_lid - c.radius)) / c.d});
    if (in.lists) {
      const double s = in.shell;
      worst_outside = std::max({worst_outside, (std::abs(x - in.anchors[i].x) - s) / c.d - 1e-9,
                                (std::abs(z - in.anchors[i].z) - s) / c.d - 1e-9});
    } else {
      worst_outside = std::max({worst_outside, (grid.column_left(a.column) - x) / c.d - 1e-9,
                                (x - grid.column_left(a.column + 1)) / c.d - 1e-9});
    }
    for (int r = std::max(0, a.row - 1); r <= std::min(grid.rows() - 1, a.row + 1); ++r)
      for (int col = a.column - 1; col <= a.column + 1; ++col) {
        const int cc = (col + nc) % nc;
        for (int j = grid.first(grid.cell(cc, r)); j >= 0; j = grid.next(j)) {
          if (j <= i) continue;
          double rx = x - at.x[j];
          rx -= c.L * std::round(rx / c.L);
          const double rz = z - at.z[j];
          const double dist = std::sqrt(rx * rx + rz * rz);
          worst_overlap = std::max(worst_overlap, (c.d - dist) / c.d);
        }
      }
  }
  max_overlap = std::max(max_overlap, worst_overlap);
  out.diagnostics["max_overlap_over_d"] = max_overlap;
  out.diagnostics["max_outside_over_d"] = std::max(worst_outside, 0.0);
  if (max_overlap > 1e-9 || worst_outside > 1e-9)
    throw RuntimeFailure(fmt::format(
        "particles: invariant broken at t = {:.9g} s: largest overlap {:.3g} d (ever seen), largest excursion "
        "outside the box {:.3g} d (allowed: 1e-9 d)",
        at.t, max_overlap, worst_outside));
}

}  // namespace vgas::particles
