#include "core/scene/scene.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/model/kinetic.hpp"

namespace vgas {

int Scene::disk_count() const {
  return static_cast<int>(std::lround(grains.layers * box.width / grains.diameter));
}
double Scene::bed_height() const { return grains.layers * grains.diameter; }
double Scene::lid_gap() const { return box.height ? *box.height : bed_height() + box.gap; }
double Scene::lid_height() const { return 0.5 * piston.stroke + lid_gap(); }

PistonMotion Scene::piston_motion() const {
  return make_piston(piston.waveform, piston.stroke, piston.frequency);
}

double Scene::piston_speed() const { return piston_max_speed(piston_motion()); }

double Scene::reduced_acceleration() const {
  const double amax = piston_max_acceleration(piston_motion());
  const double g = gravity_g();
  return g > 0 ? amax / g : std::numeric_limits<double>::infinity();
}

double Scene::area_fraction() const {
  const double d = grains.diameter;
  return disk_count() * std::numbers::pi * d * d / 4.0 / (box.width * lid_height());
}

double Scene::knudsen_estimate() const {
  const double d = grains.diameter;
  const double number_density = disk_count() / (box.width * lid_height());
  const double nu = area_fraction();
  const double mean_free_path = enskog_mean_free_path(number_density, d, pair_correlation(nu));
  return mean_free_path / lid_height();
}

double Scene::piston_phase(double t) const {
  const double tau = period();
  const double shift = piston_lowest_time(piston_motion());  // the waveform's phase convention
  double u = std::fmod(t - shift, tau) / tau;
  if (u < 0) u += 1.0;
  if (u >= 1.0) u = 0.0;
  return u;
}

double Scene::movie_frame_time(int k) const {
  const double start = run.transient + piston_lowest_phase(piston_motion());
  return (start + static_cast<double>(k) / measure.movie_frames) * period();
}

}  // namespace vgas
