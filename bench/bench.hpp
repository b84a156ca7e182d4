#pragma once
// `vgas bench LEVEL`: benchmarks that print figures and never fail a build (DESIGN.md).
#include <optional>
#include <string>

namespace vgas::bench {

struct BenchOptions {
  std::string level;                // particles, dsmc, hydro
  std::optional<std::string> json;  // rows as JSON
  bool quick = false;               // fewer and shorter rows (smoke test)
};

int run_particles(const BenchOptions&);
int run_dsmc(const BenchOptions&);
int run_hydro(const BenchOptions&);

}  // namespace vgas::bench
