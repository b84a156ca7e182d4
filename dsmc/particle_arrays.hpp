#pragma once
// The simulated disks as a structure of arrays (docs/physics.md §6): positions (x, z), velocities and,
// only when the scene has rotation, the spin. Each simulated disk stands for `weight` real disks.
#include <cstddef>
#include <vector>

namespace vgas::dsmc {

struct ParticleArrays {
  std::vector<double> x, z, vx, vz;
  std::vector<double> spin;  // empty for smooth disks

  std::size_t size() const { return x.size(); }
  bool has_spin() const { return !spin.empty(); }
  void resize(std::size_t n, bool with_spin) {
    x.resize(n), z.resize(n), vx.resize(n), vz.resize(n);
    spin.resize(with_spin ? n : 0);
  }
};

}  // namespace vgas::dsmc
