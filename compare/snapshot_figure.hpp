#pragma once
// A snapshot drawn to scale: disks, the piston, the lid and the periodic edges (the paper's Fig. 3).
#include <string>

#include "core/result.hpp"

namespace vgas::compare {

// Writes STEM.dat and renders STEM.png / STEM.svg. Returns false when gnuplot failed.
bool draw_snapshot(const Snapshot& snapshot, const Scene& scene, const std::string& stem, const std::string& title);
// n(z) and T(z) of one result (all phase sets in one panel each).
bool draw_profiles(const Result& result, const std::string& stem);

}  // namespace vgas::compare
