#pragma once
// The list of `vgas bench NAME` programs (one per level, and LAMMPS against vgas): the CLI's allowed
// names, its help and its dispatch are read from here. A new benchmark is a file in bench/ and one
// line in bench/benches.cpp.
#include <string>
#include <vector>

#include "bench/bench.hpp"

namespace vgas::bench {

struct Benchmark {
  std::string name;         // `vgas bench NAME`
  std::string what;         // one line for the help
  bool takes_scene = false;  // reads a scene (positional, --set, --out): only the LAMMPS comparison
  int (*run)(const BenchOptions&) = nullptr;
};

const std::vector<Benchmark>& benchmarks();
const Benchmark* find_benchmark(const std::string& name);  // null when unknown
std::vector<std::string> benchmark_names();

}  // namespace vgas::bench
