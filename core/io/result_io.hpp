#pragma once
// Results on disk (docs/architecture.md, "Results and files"; layout in docs/hdf5-layout.md):
// HDF5 (one Result per group; a file holds one run, a scan holds one group per point) and a JSON
// summary for scripts. Files are written to a temporary beside the target, checked, synced and
// renamed when complete (core/io/output_file.hpp): a failure leaves the old file untouched.
#include <hdf5.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/run/result.hpp"
#include "core/scene/scene_section.hpp"

namespace vgas {

// Write / read one Result into / from an open HDF5 group.
void write_result(hid_t group, const Result& result);
// `levels`: the levels' sections the stored scene may hold (core/io/scene_io.hpp, parse_scene).
Result read_result(hid_t group, const SceneSections& levels = {});

// A whole file holding one Result at its root. Atomic; RuntimeFailure naming `path` on failure.
void write_result_file(const std::string& path, const Result& result);
// InputError when `path` is not a vgas run result (missing, not HDF5, a scan file, ...).
Result read_result_file(const std::string& path, const SceneSections& levels = {});

// What an existing output path holds, so that a file of another kind is never replaced without
// --force: "" (nothing there, or an empty file), "run" (a vgas run result), "scan" / "compare" (their `kind`
// attribute), "hdf5" (an HDF5 file not written by vgas) or "other" (not an HDF5 file).
std::string output_file_kind(const std::string& path);

// The JSON summary: level, scene, observables {name: {value, stderr}}, power, diagnostics, cost,
// complete, messages; profiles when present (z and fields).
nlohmann::json result_to_json(const Result& result);
void write_json_file(const std::string& path, const nlohmann::json& j);  // atomic

// Write `text` to `path` atomically (temporary name, then rename).
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace vgas
