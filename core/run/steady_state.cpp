#include "core/run/steady_state.hpp"

#include <cmath>

namespace vgas {
namespace {

// Constant r = 1 is elastic; a law that depends on v is taken to dissipate (r(v) of the paper does
// above v0: r = r0 (v/v0)^(-1/4) < 1).
bool elastic(const RestitutionLaw& law) { return law.constant() && law(1.0) == 1.0; }

}  // namespace

bool scene_dissipates(const Scene& scene) {
  if (!elastic(scene.restitution) || !elastic(scene.wall_law())) return true;
  return scene.rotation && std::abs(scene.rotation->tangential) < 1.0;
}

std::optional<std::string> no_steady_state(const Scene& scene) {
  if (scene.piston.stroke == 0.0 || scene_dissipates(scene)) return std::nullopt;
  return std::string("nothing dissipates energy (elastic disks and walls") + (scene.rotation ? ", |r_t| = 1" : "") +
         ") while the piston moves: the bed heats without bound and has no steady state; allowed: r < 1 for the "
         "disks or the walls, |rotation.tangential| < 1, or piston.stroke = 0";
}

void flag_if_no_steady_state(const Scene& scene, Result& result) {
  const auto why = no_steady_state(scene);
  if (!why) return;
  result.complete = false;
  const std::string text = "not a steady state: " + *why +
                           " (the averages are of a heating transient and grow with the run's length)";
  std::string& stopped = result.messages["stopped"];
  stopped = stopped.empty() ? text : stopped + "; " + text;
}

}  // namespace vgas
