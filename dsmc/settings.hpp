#pragma once
// The [dsmc] section of a scene: the DSMC level's accuracy knobs (docs/physics.md §6, docs/dsmc.md).
// Read and range-checked in dsmc/settings.cpp, declared through the level's descriptor (dsmc/level.cpp).
#include "core/scene/scene.hpp"
#include "core/scene/scene_section.hpp"

namespace vgas::dsmc {

// The fewest simulated disks per cell dsmc.min_per_cell allows.
inline constexpr int fewest_per_cell = 2;

struct Settings {
  double sim_per_real = 4.0;        // N_sim / N (>= 1)
  double cell_per_mfp = 0.33;       // cell size / local mean free path where dense
  double dt_per_collision = 0.2;    // time step / local mean collision time
  int steps_per_period = 200;       // time step <= period / this
  int min_per_cell = 20;            // simulated disks per occupied cell, at least fewest_per_cell
  int cells_x = 0;                  // 0: 1D cells spanning the width; k > 0: k cells along x
};

// The scene's [dsmc] settings; the defaults when it holds none (a Scene built in code).
const Settings& settings(const Scene& scene);
// The same, to change a knob (tests, benchmarks); the defaults are stored first when absent.
Settings& settings(Scene& scene);

// The section's name and reader, for the level's descriptor.
SceneSection settings_section();

}  // namespace vgas::dsmc
