#include "hydro/closure_terms.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include "core/model/kinetic.hpp"
#include "hydro/constitutive.hpp"
#include "hydro/drifting_wall.hpp"
#include "hydro/lid_wall.hpp"
#include "hydro/settings.hpp"

namespace vgas::hydro {

namespace {

// What the closures share, kept alive by the functions that read it.
struct Model {
  GranularGas gas;
  LidWall piston, lid;
  Model(const Scene& s)
      : gas(s.grains.mass, s.grains.diameter, s.restitution, settings(s).sonine),
        piston(LidWall::for_scene(s, gas)),
        lid(LidWall::for_scene(s, gas)) {}
};

ClosureValues bulk(const Model& model, const LocalState& at) {
  const GranularGas& gas = model.gas;
  const double m = gas.mass(), d = gas.diameter();
  ClosureValues v;
  if (!(at.n > 0) || !(at.T > 0)) return v;
  const LocalTransport tr = gas.transport(at.n, at.T);
  const GranularGas::Viscosities visc = gas.viscosities(tr, at.T);
  v.pressure = gas.pressure(at.n, at.T);
  v.kinetic_pressure = at.n * at.T;
  v.stress_zz = v.pressure - (visc.eta + visc.gamma) * at.du_dz;
  v.stress_xx = v.pressure + (visc.eta - visc.gamma) * at.du_dz;
  v.heat_flux = -tr.kappa * at.dT_dz - tr.mu * at.dn_dz;
  v.cooling = tr.zeta * at.n * at.T;
  // Collisions per area and time of a Maxwellian Enskog gas: (1/2) n (2 n chi d <|g|>), <|g|> = sqrt(pi T/m).
  v.pair_rate = at.n * at.n * tr.chi * d * std::sqrt(std::numbers::pi * at.T / m);
  v.loss_per_pair = v.cooling / v.pair_rate;
  const double s = std::sqrt(2.0 * at.T / m), c = std::sqrt(std::numbers::pi / 2.0);
  v.g1 = c * s, v.g2 = 2.0 * s * s, v.g3 = 3.0 * c * s * s * s;
  return v;
}

}  // namespace

ContinuumClosures continuum_closures(const Scene& scene) {
  auto model = std::make_shared<const Model>(scene);
  ContinuumClosures c;
  c.model = "cycle";
  c.bulk = [model](const LocalState& at) { return bulk(*model, at); };
  c.piston = [model](double n, double T) { return WallValues{model->piston.loss(n, T), model->piston.collision_rate(n, T)}; };
  c.lid = [model](double n, double T) { return WallValues{model->lid.loss(n, T), model->lid.collision_rate(n, T)}; };
  const RestitutionLaw wall_law = scene.wall_law();
  const double m = scene.grains.mass;
  auto drifting = [wall_law, m](double n, double T, double u) {
    const DriftingWallFlux f = drifting_wall_flux(wall_law, m, n, T, u);
    return WallValues{f.loss, f.rate};
  };
  c.piston_drifting = drifting;
  c.lid_drifting = drifting;
  c.loss_per_pair_at = [model](double T) {
    // zeta n T / rate = eps(T) T for any density (the chi and n cancel); the Sonine factor stays.
    LocalState at;
    at.n = 1.0 / (model->gas.diameter() * model->gas.diameter()) * 1e-3, at.T = T;
    return bulk(*model, at).loss_per_pair;
  };
  return c;
}

}  // namespace vgas::hydro
