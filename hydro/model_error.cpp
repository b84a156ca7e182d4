#include "hydro/model_error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "hydro/settings.hpp"

namespace vgas::hydro {

namespace {

struct Regime {
  const char* law;  // "r0.9", "r0.7" (constant r), "rv" (r(v))
  int layers;
  double frequency;                                // Hz
  double P_particles, P_particles_stderr;  // N/m
  double P_cycle, P_cycle_isotropic_walls, P_anisotropic;  // N/m; NaN: no periodic state
};

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

// From docs/closure-tables.md (scripts/closure-study at 3e1a086 and e0f6e63: the particles' P with
// its error, the anisotropic model's P; NaN where its value there was the steady fallback) and docs/validation/2026-12-24-wall-normal-temperature.md
// (the cycle model's P with the walls at the normal temperature, its default, and at T), each model
// at its default 200 cells.
constexpr Regime regimes[] = {
    {"r0.9", 1, 15, 0.786, 0.004, 0.774, 0.788, 0.952},
    {"r0.9", 1, 30, 3.09, 0.01, 3.08, 3.13, 3.76},
    {"r0.9", 2, 15, 1.09, 0.003, 1.08, 1.09, 1.18},
    {"r0.9", 2, 30, 4.23, 0.01, 4.24, 4.25, 4.58},
    {"r0.9", 4, 15, 1.46, 0.003, 1.46, 1.47, 1.53},
    {"r0.9", 4, 30, 5.5, 0.01, 5.57, 5.57, 5.83},
    {"r0.9", 6, 15, 1.64, 0.003, 1.67, 1.68, 1.74},
    {"r0.9", 6, 30, 5.61, 0.02, 5.77, 5.79, 5.97},
    {"r0.7", 1, 15, 0.371, 0.002, 0.385, 0.402, 0.576},
    {"r0.7", 1, 30, 1.35, 0.008, 1.49, 1.53, 2.19},
    {"r0.7", 2, 15, 0.404, 0.003, 0.428, 0.449, 0.594},
    {"r0.7", 2, 30, 1.22, 0.01, 1.52, 1.58, 2.14},
    {"r0.7", 4, 15, 0.208, 0.008, 0.176, 0.193, 0.251},
    {"r0.7", 4, 30, 0.668, 0.01, 0.893, 0.943, nan_v},
    {"r0.7", 6, 15, 0.599, 0.04, nan_v, nan_v, nan_v},
    {"r0.7", 6, 30, 0.358, 0.006, 0.584, 0.622, nan_v},
    {"rv", 1, 15, 0.323, 0.001, 0.317, 0.34, 0.523},
    {"rv", 1, 30, 0.82, 0.008, 1.04, 1.11, 1.78},
    {"rv", 2, 15, 0.334, 0.002, 0.345, 0.368, 0.51},
    {"rv", 2, 30, 0.62, 0.005, 0.947, 1.02, 1.48},
    {"rv", 4, 15, 0.187, 0.0002, 0.205, 0.219, 0.282},
    {"rv", 4, 30, 0.388, 0.002, 0.639, 0.684, 0.823},
    {"rv", 6, 15, 0.384, 0.02, 0.381, nan_v, 0.166},
    {"rv", 6, 30, 0.2, 0.003, 0.415, 0.457, 0.6},
};

// [choice] A constant r of 0.8 or more is nearest the r = 0.9 scenes, below it the r = 0.7 ones;
// any velocity-dependent law is compared with r(v).
const char* law_of(const Scene& scene) {
  if (scene.restitution.constant()) return scene.restitution(1.0) >= 0.8 ? "r0.9" : "r0.7";
  return "rv";
}

std::string law_text(const std::string& law) {
  return law == "rv" ? "r(v)" : "r = " + law.substr(1);
}

}  // namespace

std::string measured_model_error(const Scene& scene) {
  if (!resolves_cycle(scene)) return "";
  const bool aniso = anisotropic(scene);
  const std::string law = law_of(scene);
  const Regime* best = nullptr;
  double distance = std::numeric_limits<double>::infinity();
  for (const Regime& r : regimes) {
    if (law != r.law) continue;
    // [choice] Nearest in layers, then in frequency (a layer counts as 10 Hz).
    const double d = std::abs(r.layers - scene.grains.layers) * 10 + std::abs(r.frequency - scene.piston.frequency);
    if (d < distance) distance = d, best = &r;
  }
  if (!best) return "";
  const bool isotropic_walls = settings(scene).wall_temperature == Settings::WallTemperature::isotropic;
  const double P = aniso ? best->P_anisotropic : isotropic_walls ? best->P_cycle_isotropic_walls : best->P_cycle;
  const std::string model = aniso ? "the anisotropic model"
                            : isotropic_walls ? "the cycle model with walls at T"
                                              : "the cycle model";
  if (!std::isfinite(P))
    return fmt::format("the stated error is the solver's; {} found no periodic state at the nearest studied regime "
                       "({}, n = {}, {:g} Hz; docs/hydro.md)", model, law_text(law), best->layers, best->frequency);
  return fmt::format("the stated error is the solver's; the model's, measured at the nearest studied regime ({}, n = {}, "
                     "{:g} Hz): P {:+.0f}% ({} {:.3g} N/m against the particles' {:.3g} +- {:.1g}; docs/hydro.md)",
                     law_text(law), best->layers, best->frequency, 100 * (P / best->P_particles - 1), model, P,
                     best->P_particles, best->P_particles_stderr);
}

}  // namespace vgas::hydro
