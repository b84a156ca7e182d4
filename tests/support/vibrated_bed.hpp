#pragma once
// The test fixture most physics tests start from: the paper's box at n = 2 layers, f = 20 Hz, with
// gravity (docs/physics.md §1 defaults otherwise). Tests add their law, run length and effects as more
// TOML sections or as --set overrides.
#include <string>

namespace vgas_test {

inline std::string vibrated_bed_toml() {
  return "[grains]\nlayers = 2\n[piston]\nfrequency = 20\n[gravity]\ng = 9.8\n";
}

}  // namespace vgas_test
