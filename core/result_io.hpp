#pragma once
// Results on disk (DESIGN.md, "Results and files"; layout in docs/hdf5-layout.md):
// HDF5 (one Result per group; a file holds one run, a scan holds one group per point) and a JSON
// summary for scripts. Files are written to a temporary name and renamed when complete.
#include <hdf5.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/result.hpp"

namespace vgas {

// Write / read one Result into / from an open HDF5 group.
void write_result(hid_t group, const Result& result);
Result read_result(hid_t group);

// A whole file holding one Result at its root. Atomic: written to PATH.tmp, then renamed.
void write_result_file(const std::string& path, const Result& result);
Result read_result_file(const std::string& path);

// The JSON summary: level, scene, observables {name: {value, stderr}}, power, diagnostics, cost,
// complete, messages; profiles when present (z and fields).
nlohmann::json result_to_json(const Result& result);
void write_json_file(const std::string& path, const nlohmann::json& j);  // atomic

// Write `text` to `path` atomically (temporary name, then rename).
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace vgas
