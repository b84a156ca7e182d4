#include "particles/samplers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>


namespace vgas::particles {

Samplers::Samplers(const Scene& scene, const EngineConstants& constants)
    : scene_(scene),
      c_(constants),
      bed_weight_(RunSchedule::bed_samples(scene).spacing),
      profile_weight_(RunSchedule::profile_samples(scene).spacing),
      cadence_(scene.measure.snapshots ? scene.measure.snapshots->count : 0, scene.run.cycles),
      bed_(bed_temperature_grid(particle_bed_grid, -0.5 * scene.piston.stroke, c_.z_lid, c_.L, c_.mass)) {
  const double z_lo = -0.5 * scene.piston.stroke;
  if (scene.measure.profiles)
    profiles_.emplace(z_lo, c_.z_lid, scene.measure.profiles->bins, c_.L, c_.mass, scene.measure.profiles->phase_bins);
  // The closure grid spans the heights a centre can reach, so that no bin is partly inaccessible
  // (a bin astride the contact height would read the density at the wall too low).
  if (const auto& cs = scene.measure.closure)
    closure_.emplace(ClosureGrid{.z_lo = z_lo + c_.radius,
                                 .z_hi = c_.z_lid - c_.radius,
                                 .bins = cs->bins,
                                 .phase_windows = cs->phase_bins,
                                 .near_piston_bins = cs->near_piston_bins,
                                 .width = c_.L,
                                 .mass = c_.mass,
                                 .diameter = c_.d,
                                 .g = c_.g});
}

Samplers::GridSample Samplers::bed_sample(double t) {
  // T_bed's phase bins each hold one sampling phase, their centre, the same every cycle, so that each
  // (z, phase) bin's mean velocity is the mean flow at that phase, not an average over the bin's width
  // (which keeps part of the coherent oscillation: docs/validation/2026-12-23-tbed-phase-bins.md).
  return GridSample{bed_, bed_weight_, scene_.piston_phase(t)};
}

Samplers::GridSample Samplers::profile_sample(double t) {
  return GridSample{*profiles_, profile_weight_, scene_.piston_phase(t)};
}

void Samplers::sample_series(const DisksAt& at, const std::vector<double>& spin) {
  const double m = c_.mass;
  double kx = 0, kz = 0, energy = 0, rot = 0;
  for (int i = 0; i < c_.N; ++i) {
    const double vz = at.vz[i];
    kx += m * at.vx[i] * at.vx[i];
    kz += m * vz * vz;
    if (c_.gravity) energy += m * c_.g * at.z[i];
    if (c_.rough) rot += 0.5 * m * c_.q * c_.radius * c_.radius * spin[i] * spin[i];
  }
  energy += 0.5 * (kx + kz) + rot;
  series_.t.push_back(at.t);
  series_.value["T_total"].push_back(0.5 * (kx + kz) / c_.N);
  series_.value["T_x"].push_back(kx / c_.N);
  series_.value["T_z"].push_back(kz / c_.N);
  series_.value["E"].push_back(energy);
  if (c_.rough) series_.value["T_rot"].push_back(rot / c_.N);
}

Snapshot Samplers::snapshot(const DisksAt& at, double phase, double piston_z) const {
  Snapshot s;
  s.time = at.t;
  s.phase = phase;
  s.piston_z = piston_z;
  for (int i = 0, n = at.size(); i < n; ++i) {
    double x = std::fmod(at.x[i], c_.L);
    if (x < 0) x += c_.L;
    s.x.push_back(x);
    s.z.push_back(at.z[i]);
  }
  return s;
}

void Samplers::sample_phase(const DisksAt& at, double piston_z, int measured) {
  // The schedule puts snapshots at the asked phase; report it as asked (piston_phase(t) of an
  // exact multiple of the period can round to 1 - 1e-16).
  if (cadence_.due(measured, static_cast<int>(snapshots_.size())))
    snapshots_.push_back(snapshot(at, scene_.measure.snapshots->phase, piston_z));
  if (scene_.measure.clustering) {
    const Clustering c = clustering_measure(at.x, c_.L, clustering_columns(c_.L, c_.d));
    cluster_contrast_cycle_.push_back(c.contrast);
    cluster_quarter_cycle_.push_back(c.densest_quarter_fraction);
  }
}

void Samplers::take_movie_frame(const DisksAt& at, double piston_z) {
  movie_.push_back(snapshot(at, static_cast<double>(movie_.size()) / scene_.measure.movie_frames, piston_z));
}

void Samplers::end_cycle(bool measuring) {
  if (measuring) {
    for (std::size_t k = 0; k < cluster_contrast_cycle_.size(); ++k) {
      cluster_contrast_.add(cluster_contrast_cycle_[k]);
      cluster_quarter_.add(cluster_quarter_cycle_[k]);
    }
    bed_.next_batch();
    if (profiles_) profiles_->next_batch();
  }
  cluster_contrast_cycle_.clear();
  cluster_quarter_cycle_.clear();
}

void Samplers::finish(Result& out, bool measured) {
  if (measured) {
    // A run that stopped within a block of cycles keeps its last samples.
    bed_.next_batch();
    out.observables[obs::T_bed] = bed_.bed_temperature();
    if (profiles_) profiles_->next_batch(), out.profiles = profiles_->result();
  }
  if (cluster_contrast_.size() > 0) {
    out.observables[obs::clustering_contrast] = clustering_contrast();
    out.observables["densest_quarter_fraction"] = cluster_quarter_.mean();
  }
  if (closure_) closure_->finish(out.closure);
  out.snapshots = std::move(snapshots_);
  out.movie = std::move(movie_);
  out.time_series = std::move(series_);
}

}  // namespace vgas::particles
