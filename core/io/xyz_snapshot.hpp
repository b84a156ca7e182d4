#pragma once
// Snapshots as extended XYZ (issue 16), the text format OVITO, VMD (with its plugins), ASE and
// others read: per frame the disk count, a comment line of key=value pairs (the cell, the
// columns, time, piston phase and position), then one line per disk. vgas's 2D (x, z) is
// written as (x, y = z, 0); the cell spans the box width and the piston's lowest position to the
// lid, periodic in x only.
#include <string>
#include <vector>

#include "core/run/result.hpp"

namespace vgas {

// All snapshots of `result`, one frame each (atomically written; InputError when it has none).
void write_xyz_file(const std::string& path, const Result& result);
std::string xyz_text(const Result& result);

// Reads the frames back (x, z per disk; time, phase and piston_z from the comment line).
std::vector<Snapshot> read_xyz_text(const std::string& text);

}  // namespace vgas
