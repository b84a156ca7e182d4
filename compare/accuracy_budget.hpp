#pragma once
// Errors taken apart (issue 13), level-agnostic: for the runs of one knob's ladder, each run's
// statistical error (its own standard error), its change to the knob's finest setting
// (discretisation or transient, with the combined standard error of the difference, extrapolated
// by Richardson's rule where the order is known) and its deviation from a reference (the most
// precise particle run: for DSMC and hydro, the model error that remains). All relative to the
// value. The observable "profile" is the distance of the density profile n(z)
// (compare/profile_distance.hpp); it has no standard error of its own.
#include <optional>
#include <string>
#include <vector>

#include "compare/accuracy_knobs.hpp"
#include "core/run/result.hpp"

namespace vgas::compare {

struct KnobRun {
  std::string value;  // the knob's setting
  Result result;
};

struct RungError {
  double value = NAN;              // the observable (NaN for "profile")
  double own = NAN;                // stderr / |value|
  double to_finest = NAN;          // |value / finest - 1| (profile: distance to the finest run's n(z))
  double to_finest_sigma = NAN;    // the standard error of that difference, relative
  double to_reference = NAN;       // |value / reference - 1| (profile: distance to the reference's n(z))
  double to_reference_sigma = NAN;
};

RungError rung_error(const Result& run, const Result& finest, const Result* reference, const std::string& observable);

// Order of convergence seen on the three finest rungs of a numeric knob (h: the knob's value),
// Richardson's extrapolation with the knob's stated order, and whether the finest differences
// are above noise (2 combined standard errors).
struct Convergence {
  std::optional<double> observed_order;
  std::optional<double> extrapolated;  // the value at h -> 0 with the knob's order
  bool resolved = false;               // |f_2 - f_3| > 2 sigma
};
Convergence convergence(const Knob& knob, const std::vector<KnobRun>& runs, const std::string& observable);

// A level's error budget at the scene's default, for one observable (relative errors).
struct ErrorBudget {
  double statistical = NAN;     // the default run's own error
  double transient = NAN;       // |default - longest transient| when the level has that knob
  double discretisation = NAN;  // the largest change of a discretisation knob to its finest (or extrapolated) value
  std::string discretisation_knob;
  double model = NAN;           // |default / reference - 1| when it exceeds 2 combined errors, else 0
  std::string dominant() const;
};

// One level's part of the study: each of its knobs with its runs (coarse to fine; cut short when
// interrupted) and its run at the scene's settings, shared by its knobs (nullptr: not run).
struct LevelSweep {
  std::string level;
  std::vector<std::pair<Knob, std::vector<KnobRun>>> knobs;
  const Result* scene_default = nullptr;
};

// The level's error budget at the scene's default for one observable; `reference` nullptr (the
// level is the reference, or it was not run): no model error.
ErrorBudget error_budget(const LevelSweep& sweep, const Result* reference, const std::string& observable);

}  // namespace vgas::compare
