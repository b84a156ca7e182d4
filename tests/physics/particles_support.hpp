#pragma once
// Helpers shared by the particle engine's physics tests: run a scene given as TOML text, block
// means of a time series, and small GSL fits.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/io/scene_io.hpp"
#include "core/stats/batch_means.hpp"
#include "particles/solve.hpp"
#include "tests/support/level_sections.hpp"

namespace particles_test {

// Every physics test runs on each neighbour structure: ctest registers this executable once per
// structure with VGAS_TEST_NEIGHBOURS = cells or lists (tests/CMakeLists.txt).
inline std::vector<std::string> on_test_structure(std::vector<std::string> overrides) {
  if (const char* n = std::getenv("VGAS_TEST_NEIGHBOURS")) overrides.push_back(std::string("particles.neighbours=") + n);
  return overrides;
}

inline vgas::Result run_scene(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const vgas::Scene s = vgas::parse_scene(text, "test", on_test_structure(overrides), vgas_test::particles_only());
  vgas::Progress quiet;
  return vgas::particles::solve(s, vgas::RunControl{}, quiet);
}

// Mean and standard error of `values` from `blocks` block means (consecutive samples).
inline vgas::Estimate block_mean(const std::vector<double>& values, int blocks, std::size_t skip = 0) {
  std::vector<double> means;
  const std::size_t n = values.size() - skip;
  for (int b = 0; b < blocks; ++b) {
    const std::size_t lo = skip + b * n / blocks, hi = skip + (b + 1) * n / blocks;
    double s = 0;
    for (std::size_t i = lo; i < hi; ++i) s += values[i];
    means.push_back(s / double(hi - lo));
  }
  return vgas::mean_and_stderr(means);
}

// |a - b| in units of their combined standard error.
inline double separation(const vgas::Estimate& a, const vgas::Estimate& b) {
  return std::abs(a.value - b.value) / std::hypot(a.stderr_, b.stderr_);
}

}  // namespace particles_test
