#pragma once
// A knob that sets a level's error (issue 13), with a ladder of settings from coarse to fine that
// contains the scene's own setting, so `vgas accuracy` turns one knob at a time from the scene's
// default. Each level declares its knobs in its descriptor (core/run/level_descriptor.hpp). What a
// knob's error is:
//  - statistical: more of it only shrinks the noise (particle and DSMC cycles, DSMC simulated
//    disks per disk);
//  - transient: a systematic error of a state not yet steady (particle and DSMC transient cycles);
//  - discretisation: the level's approximation of its own equations (DSMC cell size, cell columns
//    and time step, hydro cells and tolerances), with the order of the method where it is known;
//  - model: a choice between models of one level (hydro steady against cycle-resolved).
#include <optional>
#include <string>
#include <vector>

namespace vgas {

enum class KnobKind { statistical, transient, discretisation, model };
const char* kind_name(KnobKind k);

struct Knob {
  std::string key;                  // the scene key, e.g. "dsmc.dt_per_collision"
  std::vector<std::string> values;  // coarse to fine; the last is the finest
  std::string scene_value;          // the scene's own setting (one of values)
  KnobKind kind = KnobKind::discretisation;
  // Error ~ h^order with h the knob's value (as a number) where the method's order is known.
  std::optional<double> order;
  // Scene settings "key=value" applied with every rung, so the ladder turns this knob alone where
  // another setting would otherwise follow it (the DSMC cell columns follow min_per_cell). They must
  // leave the scene's own rung as the scene is: its run is the level's default run, shared by all knobs.
  std::vector<std::string> held;
};

// The scene's value times each factor, as scene text, coarse to fine (`finer_is_larger`: cycles,
// cells, simulated disks), duplicates and values outside [lo, hi] dropped; the scene's value kept.
Knob ladder(std::string key, double value, std::vector<double> factors, bool finer_is_larger, KnobKind kind,
            double lo, double hi, bool integer, std::optional<double> order = std::nullopt);

}  // namespace vgas
