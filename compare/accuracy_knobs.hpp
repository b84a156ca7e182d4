#pragma once
// The knobs that set each level's error (issue 13): each level declares them in its descriptor
// (core/run/accuracy_knob.hpp for what a knob is; particles/level.cpp, dsmc/level.cpp, hydro/level.cpp
// for the ladders); `vgas accuracy` reads them through the registry (compare/levels.hpp).
#include <string>
#include <vector>

#include "compare/levels.hpp"
#include "core/run/accuracy_knob.hpp"
#include "core/scene/scene.hpp"

namespace vgas::compare {

// The knobs of `level` for `scene`, as its descriptor declares them; InputError for an unknown level
// or one that declares none.
std::vector<Knob> accuracy_knobs(const std::string& level, const Scene& scene, const LevelRegistry& levels = registered_levels());

// The settings the knob holds along its ladder, joined by `separator`: "" when none.
std::string held_text(const Knob& knob, const char* separator);
// The knob as a reader sees it: its key and, when it holds other settings, which
// ("dsmc.min_per_cell (dsmc.cells_x=40 held)").
std::string knob_title(const Knob& knob);

// --observables: a comma-separated subset of P, N_c, dI, T_total, T_bed, piston_force, profile
// (the distance of the density profile n(z)). InputError naming --observables otherwise.
std::vector<std::string> parse_accuracy_observables(const std::string& comma_separated);

}  // namespace vgas::compare
