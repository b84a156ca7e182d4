#pragma once
// What `vgas closure` writes (docs/closure.md): the table of the terms and the balances, the figures
// (a figure per term: per-window profiles of the measured term and its closure, the levels
// overlaid; a map of the ratio over phase and height), and the evaluated terms for scripts.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "compare/closure_test.hpp"
#include "core/io/hdf5_util.hpp"

namespace vgas::compare {

using ClosureTests = std::map<std::string, ClosureTest>;  // by counting level

// `results`: every level run (the counting levels and the continuum model), for the observables.
std::string closure_markdown(const Scene& scene, const ClosureTests& tests, const std::map<std::string, Result>& results);
nlohmann::json closure_json(const Scene& scene, const ClosureTests& tests, const std::map<std::string, Result>& results);
// /terms/<level>/<set>/<term>/{measured, closure, ratio} (+ _stderr), /walls likewise.
void write_closure_terms(hid_t file, const ClosureTests& tests);
// STEM_<term>.png/.svg for every term and STEM_walls.png; false if gnuplot failed on any.
bool draw_closure_figures(const Scene& scene, const ClosureTests& tests, const std::string& stem);

}  // namespace vgas::compare
