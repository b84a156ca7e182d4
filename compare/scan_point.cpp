#include "compare/scan_point.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"

namespace vgas::compare {

// "{}" is the shortest text that reads back as the same double: exact, so grid values closer than
// 6 significant digits (what "{:g}" kept) no longer collide into one stored point, and the keys of
// ordinary values ("n=1.5,f=20") are unchanged, so older scan files still resume.
std::string ScanPoint::key() const { return fmt::format("{}/n={},f={}", level, layers, frequency); }

std::uint64_t point_seed(std::uint64_t base_seed, double layers, double frequency) {
  // SplitMix64 finaliser over the base seed and the bit patterns of (n, f).
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(base_seed);
  h = mix(h ^ std::bit_cast<std::uint64_t>(layers));
  h = mix(h ^ std::bit_cast<std::uint64_t>(frequency));
  return h & 0x7fffffffULL;  // scene seeds are non-negative 31-bit integers
}

Scene ScanPoint::scene(const Scene& base) const {
  std::vector<std::string> overrides = base.overrides;
  overrides.push_back(fmt::format("grains.layers={:.17g}", layers));
  overrides.push_back(fmt::format("piston.frequency={:.17g}", frequency));
  overrides.push_back(fmt::format("run.seed={}", point_seed(base.run.seed, layers, frequency)));
  return parse_scene(base.source_text, base.source_file, overrides, scene_sections());
}

}  // namespace vgas::compare
