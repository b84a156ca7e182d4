#pragma once
// One point of a scan: a level at (n, f) on a base scene.
#include <cstdint>
#include <string>

#include "core/scene/scene.hpp"

namespace vgas::compare {

struct ScanPoint {
  std::string level;
  double layers = 1;
  double frequency = 20;

  // A stable name, e.g. "particles/n=1.5,f=20": the point's group in the scan file.
  std::string key() const;
  // The base scene with this point's layers, frequency and its own seed. The seed depends only on
  // the base seed and (n, f), never on the thread or the order of execution, so the levels see the
  // same seed at the same point and a scan is reproducible whatever the thread count.
  Scene scene(const Scene& base) const;
};

std::uint64_t point_seed(std::uint64_t base_seed, double layers, double frequency);

}  // namespace vgas::compare
