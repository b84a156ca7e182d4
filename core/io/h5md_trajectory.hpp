#pragma once
// A run's snapshots and movie frames as H5MD 1.1 (issue 34), the HDF5 convention for particle
// trajectories that MDAnalysis, VMD plug-ins and OVITO read; layout in docs/hdf5-layout.md ("H5MD").
// Beside extended XYZ (core/io/xyz_snapshot.hpp), which stays.
//
//   /h5md           +version = [1, 1]; author (+name), creator (+name = "vgas", +version);
//                   modules/units (+version = [1, 0], +system = "SI")
//   /particles/snapshots, /particles/movie   (each when the run has them)
//        box        +dimension = 2, +boundary = ["periodic", "none"]; edges = [L, z_lid - z_low]
//        position   step: Integer[k] (the sample's index: event-driven dynamics has no fixed time
//                   step), time: Float[k] (s), value: Float[k][N][2] (x, z in m)
//   /observables/snapshots/{piston_z, phase}, /observables/movie/{...}: one value per sample, step
//                   and time hard links to those of the positions
//   /parameters     +level, +scene_toml, +overrides, +diameter (m)
#include <string>

#include "core/run/result.hpp"

namespace vgas {

// Atomic (core/io/output_file.hpp). InputError naming `path` when the result has neither snapshots
// nor movie frames; RuntimeFailure when the frames of one kind hold different disk counts.
void write_h5md_file(const std::string& path, const Result& result, const std::string& author);

// The author H5MD asks for when none is given: the login name of the user running vgas, else "unknown".
std::string default_h5md_author();

}  // namespace vgas
