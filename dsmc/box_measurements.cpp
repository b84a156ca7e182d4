#include "dsmc/box_measurements.hpp"

#include <algorithm>
#include <cmath>

namespace vgas::dsmc {

namespace {
std::optional<ProfileAccumulator> make_profiles(const Scene& s) {
  if (!s.measure.profiles) return std::nullopt;
  return ProfileAccumulator(-0.5 * s.piston.stroke, s.lid_height(), s.measure.profiles->bins, s.box.width,
                            s.grains.mass, s.measure.profiles->phase_bins);
}
}  // namespace

BoxMeasurements::BoxMeasurements(const Scene& scene, double weight)
    : scene_(scene),
      weight_(weight),
      bed_(bed_temperature_grid(dsmc_bed_grid, -0.5 * scene.piston.stroke, scene.lid_height(), scene.box.width, scene.grains.mass)),
      profiles_(make_profiles(scene)) {
  if (profiles_)
    stress_.emplace(-0.5 * scene.piston.stroke, scene.lid_height(), scene.measure.profiles->bins, scene.box.width);
  // The grid spans the heights a centre can reach, as at the particle level (particles/samplers.cpp);
  // every sum is in simulated disks until finish() multiplies it by W.
  if (const auto& cs = scene.measure.closure) {
    const double radius = 0.5 * scene.grains.diameter;
    closure_.emplace(ClosureGrid{.z_lo = -0.5 * scene.piston.stroke + radius,
                                 .z_hi = scene.lid_height() - radius,
                                 .bins = cs->bins,
                                 .phase_windows = cs->phase_bins,
                                 .near_piston_bins = cs->near_piston_bins,
                                 .width = scene.box.width,
                                 .mass = scene.grains.mass,
                                 .diameter = scene.grains.diameter,
                                 .g = scene.gravity_g(),
                                 .weight = weight});
  }
}

void BoxMeasurements::closure_boundary(const ParticleArrays& p, int window, bool measuring) {
  closure_->begin_boundary(window, measuring);
  if (closure_->boundary_wanted())
    for (std::size_t i = 0; i < p.size(); ++i) closure_->boundary_disk(p.z[i], p.vx[i], p.vz[i]);
  closure_->end_boundary();
}

void BoxMeasurements::closure_sample(const ParticleArrays& p, double weight_time, double piston_z, double piston_v) {
  if (!closure_->open()) return;
  closure_->begin_sample(weight_time, piston_z, piston_v);
  for (std::size_t i = 0; i < p.size(); ++i) closure_->sample_disk(p.z[i], p.vx[i], p.vz[i]);
}

void BoxMeasurements::add_cycle(const CycleTotals& simulated) {
  ledger_.add(weighted(simulated, weight_));
  if (stress_) stress_->close_cycle(simulated.duration, weight_);
}

LedgerBox BoxMeasurements::ledger_box() const {
  return LedgerBox{scene_.box.width, scene_.disk_count(), scene_.grains.mass, scene_.gravity_g()};
}

Estimate BoxMeasurements::observable(const std::string& name) const {
  if (name == obs::T_bed) return bed_.bed_temperature();  // the closed blocks of cycles so far
  // Taken as a target only on cells that resolve it (dsmc/precision_target.hpp).
  if (name == obs::clustering_contrast) return cluster_contrast_.size() ? cluster_contrast_.mean() : Estimate{};
  return ledger_.observable(name, ledger_box());
}

void BoxMeasurements::sample_bed(const ParticleArrays& p, double phase, double weight_time) {
  const double w = weight_ * weight_time;
  for (std::size_t i = 0; i < p.size(); ++i) bed_.add(p.z[i], p.vx[i], p.vz[i], w, phase);
  bed_.add_time(weight_time, phase);
}

void BoxMeasurements::sample_profiles(const ParticleArrays& p, double phase, double weight_time) {
  if (!profiles_) return;
  const double w = weight_ * weight_time;
  for (std::size_t i = 0; i < p.size(); ++i) profiles_->add(p.z[i], p.vx[i], p.vz[i], w, phase);
  profiles_->add_time(weight_time, phase);
}

void BoxMeasurements::sample_clustering(const ParticleArrays& p) {
  const double L = scene_.box.width;
  const Clustering c = clustering_measure(p.x, L, clustering_columns(L, scene_.grains.diameter));
  // The real bed's contrast, not the simulated disks'. The densest quarter's fraction is the
  // simulated disks': its noise is N_sim's (docs/dsmc.md).
  const double simulated = double(p.size());
  cluster_contrast_.add(real_disk_contrast(c.contrast, simulated, weight_ * simulated));
  cluster_quarter_.add(c.densest_quarter_fraction);
}

void BoxMeasurements::fill(Result& out) const {
  if (cycles() == 0) return;
  const int b = scene_.run.batches;
  ledger_.fill(out, ledger_box(), b);
  out.observables[obs::T_bed] = bed_.bed_temperature();
  if (profiles_) {
    out.profiles = profiles_->result();
    stress_->fill(out.profiles.front());
  }
  if (closure_) closure_->finish(out.closure);
  if (cluster_contrast_.size() > 0) {
    out.observables[obs::clustering_contrast] = cluster_contrast_.mean();
    out.observables["densest_quarter_fraction"] = cluster_quarter_.mean();
  }
}

}  // namespace vgas::dsmc
