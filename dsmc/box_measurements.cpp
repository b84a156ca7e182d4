#include "dsmc/box_measurements.hpp"

#include <algorithm>
#include <cmath>

namespace vgas::dsmc {

namespace {
ProfileAccumulator make_profiles(const Scene& s) {
  const double z_lo = -0.5 * s.piston.stroke;
  // T_bed needs a z grid even when no profiles are asked: a coarse internal one [choice, docs/dsmc.md].
  if (s.measure.profiles)
    return ProfileAccumulator(z_lo, s.lid_height(), s.measure.profiles->bins, s.box.width, s.grains.mass,
                              s.measure.profiles->phase_bins);
  return ProfileAccumulator(z_lo, s.lid_height(), 30, s.box.width, s.grains.mass, 0);
}
}  // namespace

BoxMeasurements::BoxMeasurements(const Scene& scene, double weight, int sim_disks)
    : scene_(scene),
      weight_(weight),
      sim_disks_(sim_disks),
      user_profiles_(scene.measure.profiles.has_value()),
      profiles_(make_profiles(scene)) {}

void BoxMeasurements::add_cycle(const CycleTotals& c) {
  const double W = weight_;
  lid_impulse_.add(W * c.walls.lid_impulse);
  lid_hits_.add(W * c.walls.lid_hits);
  piston_impulse_.add(W * c.walls.piston_impulse);
  piston_work_.add(W * c.walls.piston_work);
  loss_disks_.add(W * c.disk_loss);
  loss_lid_.add(W * c.walls.lid_loss);
  loss_piston_.add(W * c.walls.piston_loss);
  kinetic_integral_.add(W * c.kinetic_integral);
  momentum_change_.add(W * c.momentum_change);
  energy_change_.add(W * c.energy_change);
  duration_.add(c.duration);
}

Estimate BoxMeasurements::pressure() const {
  const int b = scene_.run.batches;
  return scaled(ratio_of_means(lid_impulse_.batch_means(b), duration_.batch_means(b)), 1.0 / scene_.box.width);
}

void BoxMeasurements::sample_profiles(const ParticleArrays& p, double phase, double weight_time) {
  const double w = weight_ * weight_time;
  for (std::size_t i = 0; i < p.size(); ++i) profiles_.add(p.z[i], p.vx[i], p.vz[i], w, phase);
  profiles_.add_time(weight_time, phase);
}

void BoxMeasurements::sample_clustering(const ParticleArrays& p) {
  // Columns about five diameters wide, as at the particle level [choice, docs/dsmc.md].
  const double L = scene_.box.width, d = scene_.grains.diameter;
  const int columns = std::max(4, static_cast<int>(L / (5.0 * d)));
  const Clustering c = clustering_measure(p.x, L, columns);
  cluster_contrast_.add(c.contrast);
  cluster_quarter_.add(c.densest_quarter_fraction);
}

void BoxMeasurements::fill(Result& out) const {
  const int b = scene_.run.batches;
  const double L = scene_.box.width;
  const int N = scene_.disk_count();
  if (cycles() == 0) return;
  auto rate = [&](const CycleSeries& s) { return ratio_of_means(s.batch_means(b), duration_.batch_means(b)); };
  out.observables[obs::pressure] = pressure();
  out.observables[obs::lid_rate] = rate(lid_hits_);
  out.observables[obs::lid_impulse] = ratio_of_means(lid_impulse_.batch_means(b), lid_hits_.batch_means(b));
  out.observables[obs::T_total] = scaled(rate(kinetic_integral_), 1.0 / N);
  out.observables[obs::piston_force] = scaled(rate(piston_impulse_), 1.0 / L);
  out.observables[obs::T_bed] = profiles_.bed_temperature();
  if (user_profiles_) out.profiles = profiles_.result();
  if (cluster_contrast_.size() > 0) {
    out.observables["clustering_contrast"] = cluster_contrast_.mean(b);
    out.observables["densest_quarter_fraction"] = cluster_quarter_.mean(b);
  }

  const Estimate injected = rate(piston_work_);
  const Estimate ld = rate(loss_disks_), ll = rate(loss_lid_), lp = rate(loss_piston_);
  CycleSeries total_loss;
  for (std::size_t i = 0; i < cycles(); ++i)
    total_loss.add(loss_disks_.values()[i] + loss_lid_.values()[i] + loss_piston_.values()[i]);
  const Estimate dissipated = rate(total_loss);
  out.power[power::injected] = injected;
  out.power[power::disks] = ld;
  out.power[power::lid] = ll;
  out.power[power::piston] = lp;
  out.power[power::dissipated] = dissipated;

  // Balances (PHYSICS.md §3): F_piston = P + N m g / L and injected = dissipated, within errors
  // (statistical: the stored energy and momentum change little over the measured cycles).
  const double weight_per_length = N * scene_.grains.mass * scene_.gravity_g() / L;
  CycleSeries mom, en;
  double sum_mom = 0, sum_mom_scale = 0, sum_en = 0, sum_en_scale = 0;
  const double g = scene_.gravity_g(), M = N * scene_.grains.mass;
  for (std::size_t i = 0; i < cycles(); ++i) {
    const double dt = duration_.values()[i];
    mom.add(piston_impulse_.values()[i] - lid_impulse_.values()[i] - M * g * dt);
    en.add(piston_work_.values()[i] - total_loss.values()[i]);
    // Exact identities per cycle: momentum and energy changes equal what the walls, gravity and
    // collisions put in (round-off and the rare wall rides apart).
    sum_mom += mom.values()[i] - momentum_change_.values()[i];
    sum_mom_scale += std::abs(piston_impulse_.values()[i]) + std::abs(lid_impulse_.values()[i]) + M * g * dt;
    sum_en += en.values()[i] - energy_change_.values()[i];
    sum_en_scale += std::abs(piston_work_.values()[i]) + std::abs(total_loss.values()[i]);
  }
  const Estimate mom_imb = scaled(rate(mom), 1.0 / L);
  const Estimate en_imb = rate(en);
  const double F = out.observables[obs::piston_force].value;
  auto& dg = out.diagnostics;
  dg["momentum_imbalance"] = mom_imb.value;
  dg["momentum_imbalance_stderr"] = mom_imb.stderr_;
  dg["momentum_imbalance_relative"] = mom_imb.value / (std::abs(F) > 0 ? std::abs(F) : 1.0);
  dg["momentum_imbalance_relative_stderr"] = mom_imb.stderr_ / (std::abs(F) > 0 ? std::abs(F) : 1.0);
  dg["weight_per_length"] = weight_per_length;
  const double scale = std::abs(injected.value) > 0 ? std::abs(injected.value) : std::abs(dissipated.value);
  dg["energy_imbalance"] = en_imb.value;
  dg["energy_imbalance_stderr"] = en_imb.stderr_;
  dg["energy_imbalance_relative"] = scale > 0 ? en_imb.value / scale : 0.0;
  dg["energy_imbalance_relative_stderr"] = scale > 0 ? en_imb.stderr_ / scale : 0.0;
  dg["momentum_identity_residual"] = sum_mom_scale > 0 ? sum_mom / sum_mom_scale : 0.0;
  dg["energy_identity_residual"] = sum_en_scale > 0 ? sum_en / sum_en_scale : 0.0;
  double total_time = 0, stored = 0;
  for (std::size_t i = 0; i < cycles(); ++i) total_time += duration_.values()[i], stored += energy_change_.values()[i];
  dg["stored_energy_rate"] = total_time > 0 ? stored / total_time : 0.0;
  dg["measured_time"] = total_time;
  (void)sim_disks_;
}

}  // namespace vgas::dsmc
