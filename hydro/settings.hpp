#pragma once
// The [hydro] section of a scene: the continuum level's knobs (docs/physics.md §5, §5b; docs/hydro.md).
// Read and range-checked in hydro/settings.cpp, declared through the level's descriptor (hydro/level.cpp).
#include "core/scene/scene.hpp"
#include "core/scene/scene_section.hpp"

namespace vgas::hydro {

struct Settings {
  // steady: time-averaged (§5); cycle: the moving piston resolved, the periodic state (§5b);
  // anisotropic: the cycle model with T_z and T_x apart (hydro/cycle_model.hpp, docs/hydro.md);
  // automatic: cycle unless the drive can be averaged (resolves_cycle below).
  enum class Model { steady, cycle, anisotropic, automatic } model = Model::automatic;
  int cells = 200;
  double grading = 1.0;       // ratio of the largest to the smallest mass cell
  double tolerance = 1e-10;   // scaled residual tolerance of Newton
  bool sonine = false;        // keep the a2 correction in the cooling rate
  enum class Bottom { mean, lowest } bottom = Bottom::mean;  // time-averaged piston position
  double time_tolerance = 1e-6;      // cycle model: relative tolerance of the time integration
  double periodic_tolerance = 1e-4;  // cycle model: relative change of the cycle observables per cycle
  // The temperature the walls of the Navier–Stokes cycle model see (docs/hydro.md, "The walls' normal
  // temperature"): normal: the normal velocities' spread T_z its stress implies,
  // n (T_z - T_x)/2 = -eta_k du/dz (eta_k the kinetic part of eta); isotropic: T (the earlier model, for comparison). The anisotropic model
  // carries T_z itself.
  enum class WallTemperature { normal, isotropic } wall_temperature = WallTemperature::normal;
  // Each closure of the cycle-resolved model times a constant, for sensitivity studies: which
  // term's error moves P how much (docs/closure-tables.md, "How much of the P error each term explains").
  // All 1 by default, and then the model is bit for bit the one without them.
  struct ClosureScale {
    double pressure = 1, viscosity = 1, heat_flux = 1, cooling = 1, piston_loss = 1, lid_loss = 1;
  } closure_scale;
};

// The scene's [hydro] settings; the defaults when it holds none (a Scene built in code).
const Settings& settings(const Scene& scene);
// The same, to change a knob (tests, benchmarks); the defaults are stored first when absent.
Settings& settings(Scene& scene);

// Whether the continuum level resolves the cycle ([hydro] model, "auto": when the stroke is not
// small against the free space above the bed, A > 0.2 (h - h0) [choice], docs/hydro.md).
bool resolves_cycle(const Scene& scene);
// Whether the cycle-resolved model carries T_z and T_x apart ([hydro] model = "anisotropic").
bool anisotropic(const Scene& scene);

// The section's name, reader and `vgas check` line, for the level's descriptor.
SceneSection settings_section();

}  // namespace vgas::hydro
