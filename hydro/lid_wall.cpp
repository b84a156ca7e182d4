#include "hydro/lid_wall.hpp"

#include <cmath>
#include <numbers>

namespace vgas::hydro {
namespace {
constexpr double sqrt2pi = 2.5066282746310002;
}  // namespace

LidWall::LidWall(const RestitutionLaw& wall_law, double mass) : mass_(mass), law_(wall_law, mass, ImpactScale::wall) {}
LidWall::LidWall(const EffectiveRestitution& disk_law, double mass) : mass_(mass), law_(disk_law, ImpactScale::wall) {}

LidWall LidWall::for_scene(const Scene& scene, const GranularGas& gas) {
  const double m = scene.grains.mass;
  return scene.wall_restitution ? LidWall(*scene.wall_restitution, m) : LidWall(gas.restitution(), m);
}

double LidWall::loss(double n, double T) const {
  return n * T * std::sqrt(T / (2.0 * std::numbers::pi * mass_)) * law_.inelasticity(T);
}
double LidWall::impulse_per_collision(double T) const {
  return mass_ * std::sqrt(T / mass_) * std::sqrt(std::numbers::pi / 2.0) * law_.pressure_factor(T);
}
double LidWall::collision_rate(double n, double T) const { return n * std::sqrt(T / mass_) / sqrt2pi; }

}  // namespace vgas::hydro
