#pragma once
// The plain data the engine's parts share: a disk's lazily updated state, a list anchor, every disk
// brought to one time (what the cold paths read), and the box constants the cold paths need. None
// of it depends on the engine's effects, so the code that reads it is compiled once (samplers.cpp,
// invariants.cpp, result_assembly.cpp), not once per instantiation of Engine<E>.
#include <cstdint>
#include <vector>

namespace vgas::particles {

// A disk's state at its own last update time t (the engine brings it forward only when it changes).
struct Disk {
  double t, x, z, vx, vz;
  std::int32_t column, row;  // its cell (cells) or its anchor's cell (lists)
  std::uint32_t counter;     // bumped at every change of trajectory
};

// Neighbour lists only: where a disk's shell is centred, and which walls it can reach from inside it.
struct Anchor {
  double x, z;
  bool near_piston, near_lid;
};

// Every disk brought to one time: filled by Engine<E>::disks_at(t), the one place that knows the
// flight, so that the samplers and checks that read it need no flight policy. x is not wrapped
// into the box (as the disk carries it).
struct DisksAt {
  double t = 0;
  std::vector<double> x, z, vx, vz;
  int size() const { return static_cast<int>(x.size()); }
};

// The box and grain constants of a run as the engine holds them (the same doubles, so that the cold
// code computes bit for bit what the engine computed when it held these paths itself).
struct EngineConstants {
  int N;
  double L, d, radius, mass, z_lid, period;
  double g;      // 0 for straight flights
  bool gravity;  // E::Flight::has_gravity
  bool rough;    // E::rough: the spins exist
  double q;      // the inertia factor I / (m a^2) (rough disks only)
};

}  // namespace vgas::particles
