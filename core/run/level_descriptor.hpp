#pragma once
// What compare/ and app/ know about a level, declared by the level itself (particles/level.hpp,
// dsmc/level.hpp, hydro/level.hpp) and registered in one list (compare/levels.cpp). A plain value
// of functions and flags: compare/ asks the descriptor, never the level's name.
#include <functional>
#include <string>
#include <vector>

#include "core/model/continuum_closures.hpp"
#include "core/run/accuracy_knob.hpp"
#include "core/run/memory_estimate.hpp"
#include "core/run/result.hpp"
#include "core/run/solver.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/scene_section.hpp"

namespace vgas {

// A Result's diagnostic, or 0 when the level did not record it (for the descriptors' rates).
inline double diagnostic_or_zero(const Result& r, const char* key) {
  const auto it = r.diagnostics.find(key);
  return it == r.diagnostics.end() ? 0.0 : it->second;
}

// A level's memory estimate and its refusal above the machine's memory, which the level's solve
// also applies before allocating (`vgas check` prints and applies them for every level).
using MemoryEstimateFunction = std::function<MemoryEstimate(const Scene&)>;
using MemoryRefusalFunction = std::function<void(const Scene&, double machine_bytes)>;

struct LevelDescriptor {
  std::string name;           // --level, --levels and Result::level
  std::string description;    // one line
  // Its own [section] of the scene: the name and the reader (<level>/settings.cpp); an empty name
  // when the level has no settings. The registry hands it to the scene loader (compare::scene_sections()).
  SceneSection scene_section;
  SolveFunction solve;
  MemoryEstimateFunction estimate_memory;
  MemoryRefusalFunction refuse_if_too_large;
  // InputError naming restitution.law or wall_restitution.law for a law the level is not compiled
  // for (`vgas check`; its solve applies it too); empty when the level takes every law.
  std::function<void(const Scene&)> refuse_unusable_laws;
  // The knobs that set the level's error on a scene, each a ladder through the scene's setting
  // (`vgas accuracy`).
  std::function<std::vector<Knob>(const Scene&)> accuracy_knobs;
  // Along a frequency sweep of a scan each point starts from the previous point's Result
  // (RunControl::previous), so the sweep runs in order of f on one worker.
  bool continues_along_scan = false;
  // Its results are noisy: it accepts a precision target (run.rel_error, `scan --theta-error`).
  bool stochastic = false;
  // It solves the exact dynamics: the reference of level comparisons and accuracy studies when run.
  bool exact_dynamics = false;
  std::string plot_style = "lw 2";  // gnuplot line style, the same in every overlay
  // Disk-disk collisions per second of simulated time, in real disks, from a Result's diagnostics
  // (0 when the run has none); empty when the level counts no collisions.
  std::function<double(const Result&)> pair_collision_rate;
  // A continuum level's constitutive relations for the scene, evaluated at measured fields by the
  // closure test (`vgas closure`); empty for a level that has none.
  std::function<ContinuumClosures(const Scene&)> continuum_closures;
  // It measures the closure test's coarse-grained fields when a scene asks ([measure] closure).
  bool measures_closure_fields = false;
};

}  // namespace vgas
