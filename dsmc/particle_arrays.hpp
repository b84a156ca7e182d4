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

// The disks' stored energy (J, simulated-disk units): kinetic, potential over z = 0 and, with
// spin, rotational with moment of inertia `spin_inertia` (kg m^2).
inline double stored_energy(const ParticleArrays& p, double mass, double g, double spin_inertia) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * mass * (p.vx[i] * p.vx[i] + p.vz[i] * p.vz[i]) + mass * g * p.z[i];
  if (p.has_spin())
    for (double w : p.spin) e += 0.5 * spin_inertia * w * w;
  return e;
}

}  // namespace vgas::dsmc
