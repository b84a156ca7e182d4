#pragma once
// Sorting the disks by cell each step (docs/physics.md §6: collision partners are drawn per cell): a
// counting sort into a second set of arrays, then a swap, so that the disks of a cell are contiguous
// and the collision loop reads memory in order. Allocates only when the disk or cell count grows.
#include <vector>

#include "dsmc/cell_grid.hpp"
#include "dsmc/particle_arrays.hpp"

namespace vgas::dsmc {

// Where each cell's disks sit after the sort: [start[c], start[c] + count[c]).
struct CellOccupancy {
  std::vector<int> start, count;
};

// Translational kinetic sums gathered while the disks are moved (saves a pass over them).
struct VelocitySums {
  double vx2 = 0, vz2 = 0, vz = 0, vx = 0, spin2 = 0;
};

// Does nothing to a disk before it is sorted (the default of CellSorter::sort).
struct KeepInPlace {
  void operator()(int) const {}
};

class CellSorter {
 public:
  // Sorts `p` by cell of `grid`; fills `occ`; returns the velocity sums of all disks (zero unless
  // `Sums`). `move(i)` is applied to disk i just before its cell is found: streaming fused into
  // the sort's first pass saves a pass over the positions.
  template <bool Spin, bool Sums = true, class Move = KeepInPlace>
  VelocitySums sort(ParticleArrays& p, const CellGrid& grid, CellOccupancy& occ, Move move = {});

 private:
  std::vector<int> cell_;
  ParticleArrays scratch_;
};

template <bool Spin, bool Sums, class Move>
VelocitySums CellSorter::sort(ParticleArrays& p, const CellGrid& grid, CellOccupancy& occ, Move move) {
  const int n = static_cast<int>(p.size());
  const int cells = grid.cells();
  cell_.resize(n);
  occ.count.assign(cells, 0);
  occ.start.resize(cells + 1);
  for (int i = 0; i < n; ++i) {
    move(i);
    const int c = grid.cell_of_disk(p.x[i], p.z[i]);
    cell_[i] = c;
    ++occ.count[c];
  }
  int running = 0;
  for (int c = 0; c < cells; ++c) occ.start[c] = running, running += occ.count[c];
  occ.start[cells] = running;
  scratch_.resize(n, Spin);
  VelocitySums s;
  // The start array doubles as the insertion cursor, restored afterwards.
  for (int i = 0; i < n; ++i) {
    const int dst = occ.start[cell_[i]]++;
    const double vx = p.vx[i], vz = p.vz[i];
    scratch_.x[dst] = p.x[i];
    scratch_.z[dst] = p.z[i];
    scratch_.vx[dst] = vx;
    scratch_.vz[dst] = vz;
    if constexpr (Sums) s.vx2 += vx * vx, s.vz2 += vz * vz, s.vz += vz, s.vx += vx;
    if constexpr (Spin) {
      scratch_.spin[dst] = p.spin[i];
      if constexpr (Sums) s.spin2 += p.spin[i] * p.spin[i];
    }
  }
  for (int c = 0; c < cells; ++c) occ.start[c] -= occ.count[c];
  std::swap(p.x, scratch_.x);
  std::swap(p.z, scratch_.z);
  std::swap(p.vx, scratch_.vx);
  std::swap(p.vz, scratch_.vz);
  if constexpr (Spin) std::swap(p.spin, scratch_.spin);
  return s;
}

}  // namespace vgas::dsmc
