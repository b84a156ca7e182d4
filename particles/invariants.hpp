#pragma once
// The end-of-run physics invariants (docs/architecture.md "Errors"): no overlap, nobody outside the
// box, and each disk inside its own cell (cells) or its own shell (lists), on which the pair search
// relies. Compiled once; the engine hands over every disk brought to the same time.
#include <vector>

#include "core/run/result.hpp"
#include "particles/cell_grid.hpp"
#include "particles/disk_state.hpp"

namespace vgas::particles {

struct InvariantInput {
  const DisksAt& at;                  // all disks at the check's time at.t
  const std::vector<Disk>& disks;     // their cells (or anchor cells)
  const CellGrid& grid;               // the cells that hold them (or their anchors)
  const std::vector<Anchor>& anchors; // lists only (empty with cells)
  double shell;                       // lists only: the shell's half-side
  bool lists;
  double piston_z;                    // the piston's surface at at.t
  const EngineConstants& c;
};

// Writes max_overlap_over_d (the largest ever seen: `max_overlap` is raised to this check's) and
// max_outside_over_d to out.diagnostics; throws RuntimeFailure when either exceeds 1e-9 d.
void check_invariants(const InvariantInput& in, double& max_overlap, Result& out);

}  // namespace vgas::particles
