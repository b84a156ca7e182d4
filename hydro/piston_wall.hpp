#pragma once
// The vibrating bottom wall of the steady model, time averaged over the drive (docs/physics.md §4.5). The gas at the wall is a Maxwellian of density n_w and temperature T_w [choice: the
// contact value chi n_w is not used]; the wall's restitution law is the scene's wall_law().
#include <optional>

#include "core/model/piston.hpp"
#include "core/model/restitution.hpp"
#include "core/scene/scene.hpp"
#include "hydro/boundary.hpp"
#include "hydro/effective_restitution.hpp"
#include "hydro/log_table.hpp"

namespace vgas::hydro {

// Per unit density (n_w = 1): the piston's cycle-averaged work on the gas and its inelastic loss,
//   work = (m/2) int_0^inf 2 w^2 (1 + r(w)) A1(w) dw,  loss = (m/2) int_0^inf w^3 (1 - r(w)^2) A0(w) dw,
// with A_k(w) = < u^k f(u - w) > over the piston velocity u (triangle wave: uniform on [-V, V];
// sine wave: arcsine on [-V, V]). <Pi> = work - loss is the (1/2V) int Pi(u) du of docs/physics.md §4.5.
struct PistonPowerPerDensity {
  double work = 0, loss = 0;
  double net() const { return work - loss; }
};
// V = the waveform's maximum speed; the waveform's velocity over a cycle sets the kernels.
PistonPowerPerDensity piston_power_per_density(const RestitutionLaw& wall_law, const PistonMotion& piston,
                                               double mass, double T);  // adaptive (the reference)
// The same by fixed Gauss–Legendre panels between the breaks (for the table); gl_table is a
// gsl_integration_glfixed_table*.
PistonPowerPerDensity piston_power_gauss_legendre(const RestitutionLaw& wall_law, const PistonMotion& piston,
                                                  double mass, double T, const void* gl_table);

// Power into the gas <Pi>(n_w, T_w), tabulated in ln T.
class PistonWall {
 public:
  PistonWall(const RestitutionLaw& wall_law, const PistonMotion& piston, double mass);
  // The scene's piston: its waveform and the walls' law.
  static PistonWall for_scene(const Scene& scene) {
    return PistonWall(scene.wall_law(), scene.piston_motion(), scene.grains.mass);
  }
  PistonPowerPerDensity per_density(double T) const;
  double max_speed() const { return V_; }

  // The steady model's wall (hydro/boundary.hpp): <Pi> is the edge row's boundary term.
  double power_into_gas(double n, double T) const { return n * per_density(T).net(); }
  WallPower power_split(double n, double T) const {
    const auto pd = per_density(T);
    return {n * pd.work, n * pd.loss};
  }
  std::optional<double> fixed_temperature() const { return std::nullopt; }

 private:
  double mass_, V_;
  LogTable work_, loss_;  // normalised by m (sigma + V)^3, sigma = sqrt(T/m)
};

}  // namespace vgas::hydro
