#pragma once
// `vgas bench LEVEL`: benchmarks that print figures and never fail a build (docs/architecture.md).
#include <optional>
#include <string>
#include <vector>

#include "core/run/solver.hpp"

namespace vgas::bench {

struct BenchOptions {
  std::string level;                // particles, dsmc, hydro, lammps
  std::optional<std::string> json;  // rows as JSON
  bool quick = false;               // fewer and shorter rows (smoke test)
  // bench particles only:
  std::string neighbours = "auto";  // [particles] neighbours of every row: auto, cells, lists
  std::vector<std::string> groups;  // the groups to run (empty: all)
  // bench lammps only:
  std::string scene;                   // the scene both codes run
  std::vector<std::string> overrides;  // --set
  int cycles = -1, transient = -1;     // LAMMPS's measured and discarded cycles (default: the scene's [run])
  std::string out_dir;                 // where the LAMMPS input, log and data go
  bool input_only = false;             // write the LAMMPS input, run nothing
};

// Ctrl-C or SIGTERM during a benchmark (issue 29): the row under way stops at its next check and
// is dropped (a row cut short measures nothing), no more start, the rows finished are printed and
// written (--json), and the benchmark returns 1. The run control of every row.
RunControl interruptible_run();

// CPU seconds of this process (every thread): the machine is shared, so rates per CPU second are the
// figures that mean something (wall seconds are reported beside them).
double process_cpu_seconds();

int run_particles(const BenchOptions&);
int run_dsmc(const BenchOptions&);
int run_hydro(const BenchOptions&);
int run_lammps(const BenchOptions&);

}  // namespace vgas::bench
