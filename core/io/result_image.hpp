#pragma once
// One Result as the bytes of an in-memory HDF5 file (the layout of a run file, docs/hdf5-layout.md),
// so that a Result can cross a process boundary (an MPI message, issue 16) and come back exactly
// as a scan file would store and read it.
#include <string>

#include "core/run/result.hpp"
#include "core/scene/scene_section.hpp"

namespace vgas {

std::string result_to_image(const Result& result);
// RuntimeFailure when `image` is not such a file.
// `levels`: the levels' sections its scene may hold (core/io/scene_io.hpp, parse_scene).
Result result_from_image(const std::string& image, const SceneSections& levels = {});

}  // namespace vgas
