#include "core/steady_state.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/errors.hpp"

namespace vgas {
namespace {

// Constant r = 1 is elastic; r(v) always dissipates above v0 (r = r0 (v/v0)^(-1/4) < 1).
bool elastic(const RestitutionLaw& law) {
  const auto* constant = std::get_if<ConstantRestitution>(&law);
  return constant && constant->r == 1.0;
}

}  // namespace

bool scene_dissipates(const Scene& scene) {
  if (!elastic(scene.restitution) || !elastic(scene.wall_law())) return true;
  return scene.rotation && std::abs(scene.rotation->tangential) < 1.0;
}

void require_steady_state_possible(const Scene& scene, const char* level) {
  if (scene.piston.stroke == 0.0 || scene_dissipates(scene)) return;
  throw InputError(scene.source_file, "restitution",
                   fmt::format("nothing dissipates energy (elastic disks and walls{}) while the piston moves: the bed "
                               "heats without bound and the {} level has no steady state to measure; allowed: r < 1 "
                               "for the disks or the walls, |rotation.tangential| < 1, or piston.stroke = 0",
                               scene.rotation ? ", |r_t| = 1" : "", level));
}

}  // namespace vgas
