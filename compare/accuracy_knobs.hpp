#pragma once
// The knobs that set each level's error (issue 13), each with a ladder of settings from coarse to
// fine that contains the scene's own setting, so `vgas accuracy` turns one knob at a time from the
// scene's default. What a knob's error is:
//  - statistical: more of it only shrinks the noise (particle and DSMC cycles, DSMC simulated
//    disks per disk);
//  - transient: a systematic error of a state not yet steady (particle and DSMC transient cycles);
//  - discretisation: the level's approximation of its own equations (DSMC cell size and time step,
//    hydro cells and tolerances), with the order of the method where it is known;
//  - model: a choice between models of one level (hydro steady against cycle-resolved).
#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace vgas::compare {

enum class KnobKind { statistical, transient, discretisation, model };
const char* kind_name(KnobKind k);

struct Knob {
  std::string key;                  // the scene key, e.g. "dsmc.dt_per_collision"
  std::vector<std::string> values;  // coarse to fine; the last is the finest
  std::string scene_value;          // the scene's own setting (one of values)
  KnobKind kind = KnobKind::discretisation;
  // Error ~ h^order with h the knob's value (as a number) where the method's order is known.
  std::optional<double> order;
};

// The knobs of `level` for `scene`; InputError for an unknown level.
std::vector<Knob> accuracy_knobs(const std::string& level, const Scene& scene);

// --observables: a comma-separated subset of P, N_c, dI, T_total, T_bed, piston_force, profile
// (the distance of the density profile n(z)). InputError naming --observables otherwise.
std::vector<std::string> parse_accuracy_observables(const std::string& comma_separated);

}  // namespace vgas::compare
