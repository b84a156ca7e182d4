#include "dsmc/box_samples.hpp"

#include <utility>

namespace vgas::dsmc {

BoxSamples::BoxSamples(const Scene& scene, double weight)
    : motion_(scene.piston_motion()),
      weight_(weight),
      mass_(scene.grains.mass),
      g_(scene.gravity_g()),
      spin_inertia_(scene.rotation ? scene.rotation->inertia * scene.grains.mass * (0.5 * scene.grains.diameter) * (0.5 * scene.grains.diameter) : 0.0),
      frames_(scene.measure.movie_frames),
      snapshot_phase_(scene.measure.snapshots ? scene.measure.snapshots->phase : 0.0),
      cadence_(scene.measure.snapshots ? scene.measure.snapshots->count : 0, scene.run.cycles) {}

void BoxSamples::series(const ParticleArrays& at, double t) {
  double kx = 0, kz = 0;
  for (std::size_t i = 0; i < at.size(); ++i) kx += mass_ * at.vx[i] * at.vx[i], kz += mass_ * at.vz[i] * at.vz[i];
  const double n = static_cast<double>(at.size());
  series_.t.push_back(t);
  series_.value["T_total"].push_back(0.5 * (kx + kz) / n);
  series_.value["T_x"].push_back(kx / n);
  series_.value["T_z"].push_back(kz / n);
  series_.value["E"].push_back(weight_ * stored_energy(at, mass_, g_, spin_inertia_));
}

// The phases are reported as asked, as at the particle level (piston_phase(t) of a time on the
// phase can round to 1 - 1e-16).
void BoxSamples::phase(const ParticleArrays& at, double t, int measured) {
  if (cadence_.due(measured, static_cast<int>(snapshots_.size()))) snapshots_.push_back(snapshot(at, t, snapshot_phase_));
}

void BoxSamples::movie_frame(const ParticleArrays& at, double t) {
  movie_.push_back(snapshot(at, t, static_cast<double>(movie_.size()) / frames_));
}

Snapshot BoxSamples::snapshot(const ParticleArrays& at, double t, double phase) const {
  Snapshot s;
  s.time = t;
  s.phase = phase;
  s.piston_z = piston_position(motion_, t);
  s.x = at.x;
  s.z = at.z;
  return s;
}

void BoxSamples::finish(Result& out) {
  out.snapshots = std::move(snapshots_);
  out.movie = std::move(movie_);
  out.time_series = std::move(series_);
}

}  // namespace vgas::dsmc
