#pragma once
// The lid at rest (docs/physics.md §4.5): loss D = (m/2) int_0^inf w^3 f(w)(1 - r(w)^2) dw
// = n T sqrt(T/(2 pi m)) eps_wall(T), and the mean impulse per collision
// Delta I = m sigma sqrt(pi/2) (1 + e_p,wall(T)). The cycle-resolved model uses it for both walls,
// each in its own frame (hydro/cycle_model.hpp).
#include <optional>

#include "core/model/restitution.hpp"
#include "core/scene/scene.hpp"
#include "hydro/boundary.hpp"
#include "hydro/constitutive.hpp"
#include "hydro/effective_restitution.hpp"

namespace vgas::hydro {

class LidWall {
 public:
  LidWall(const RestitutionLaw& wall_law, double mass);
  // A lid obeying the disks' law: shares their tables.
  LidWall(const EffectiveRestitution& disk_law, double mass);
  // The scene's wall (both models' lid, and the cycle-resolved model's piston): the disks' law and
  // tables unless [wall_restitution] gives the walls another law.
  static LidWall for_scene(const Scene& scene, const GranularGas& gas);
  double loss(double n, double T) const;
  double impulse_per_collision(double T) const;
  double collision_rate(double n, double T) const;  // per unit length, n sigma / sqrt(2 pi)

  // The steady model's wall (hydro/boundary.hpp): the loss D leaves the gas through the face.
  double power_into_gas(double n, double T) const { return -loss(n, T); }
  WallPower power_split(double n, double T) const { return {0.0, loss(n, T)}; }
  std::optional<double> fixed_temperature() const { return std::nullopt; }
  double mean_impulse(double T, double) const { return impulse_per_collision(T); }

 private:
  double mass_;
  EffectiveRestitution law_;
};

}  // namespace vgas::hydro
