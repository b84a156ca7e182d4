#pragma once
// A snapshot drawn to scale: disks, the piston, the lid and the periodic edges (the paper's Fig. 3).
// The pieces are shared with the movie (compare/movie_figure.hpp), which draws each frame the same way.
#include <string>
#include <utility>

#include "core/run/result.hpp"

namespace vgas::compare {

// Writes STEM.dat and renders STEM.png / STEM.svg. Returns false when gnuplot failed.
bool draw_snapshot(const Snapshot& snapshot, const Scene& scene, const std::string& stem, const std::string& title);
// n(z) and T(z) of one result (all phase sets in one panel each).
bool draw_profiles(const Result& result, const std::string& stem);

// The disks of one snapshot as "x z radius" rows; a disk near a periodic edge again across it.
std::string snapshot_rows(const Snapshot& snapshot, const Scene& scene);
// gnuplot commands drawing one snapshot whose rows are in `data_file` (block `block` of a file of
// several blocks, or the whole file for -1), the piston at the snapshot's position.
std::string snapshot_commands(const Snapshot& snapshot, const Scene& scene, const std::string& data_file,
                              const std::string& title, int block = -1);
// Picture size (pixels) `width` wide that keeps the box to scale, room for the labels.
std::pair<int, int> snapshot_picture_size(const Scene& scene, int width);

}  // namespace vgas::compare
