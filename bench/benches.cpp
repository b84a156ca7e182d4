#include "bench/benches.hpp"

namespace vgas::bench {

const std::vector<Benchmark>& benchmarks() {
  static const std::vector<Benchmark> list{
      {"particles", "the event-driven engine: layers, dense beds, scaling in N, effects, gas", false, run_particles},
      {"dsmc", "DSMC particle-steps per second at 1e4-1e6 simulated disks, standard and vibrated boxes; CPU s per cycle of the n = 6 bed against the particles", false, run_dsmc},
      {"hydro", "the continuum level: one steady and one cycle-resolved solve, a whole theta(n) scan with each model", false, run_hydro},
      {"lammps", "the same scene in LAMMPS and vgas (constant r, sine waveform)", true, run_lammps},
  };
  return list;
}

const Benchmark* find_benchmark(const std::string& name) {
  for (const Benchmark& b : benchmarks())
    if (b.name == name) return &b;
  return nullptr;
}

std::vector<std::string> benchmark_names() {
  std::vector<std::string> names;
  for (const Benchmark& b : benchmarks()) names.push_back(b.name);
  return names;
}

}  // namespace vgas::bench
