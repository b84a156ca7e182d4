#include "particles/initial_state.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/scene/errors.hpp"

namespace vgas::particles {

double initial_speed(const Scene& s) {
  if (s.initial.speed) return *s.initial.speed;
  if (s.piston.stroke > 0) return 0.5 * s.piston_speed();
  return 0.1;
}

namespace {
struct Lattice {
  int columns = 0, rows = 0;
  double ax = 0, az = 0;
};
// A triangular lattice of spacing >= s over width L and `height` (centres), alternate rows shifted
// by ax/2 (periodic in x, so the shift is harmless at the seam).
Lattice lattice_for(double L, double height, double s) {
  Lattice l;
  l.columns = std::max(1, static_cast<int>(std::floor(L / s)));
  l.ax = L / l.columns;
  const double half = 0.5 * l.ax;
  l.az = l.ax >= 2 * s ? 0.0 : std::sqrt(std::max(s * s - half * half, 0.0));
  if (l.columns == 1) l.az = s;  // a single column: rows stacked directly
  l.az = std::max(l.az, 1e-300);
  l.rows = height < 0 ? 0 : static_cast<int>(std::floor(height / l.az)) + 1;
  return l;
}
}  // namespace

InitialDisks initial_disks(const Scene& s, std::mt19937_64& rng) {
  const int N = s.disk_count();
  const double d = s.grains.diameter, a = 0.5 * d, L = s.box.width;
  const double z_floor = piston_position(s.piston_motion(), 0.0) + a;  // lowest centre at t = 0
  const double z_ceiling = s.lid_height() - a;
  const double room = z_ceiling - z_floor;
  const double margin = 0.02 * d;  // spacing d + margin; jitter stays below margin / 2
  double spacing = d + margin;
  const double rows_room = room - margin;  // keeps the jittered top row below the lid
  Lattice lat = lattice_for(L, rows_room, spacing);
  if (s.initial.region == InitialSpec::Region::box) {
    // The widest spacing that still holds N sites: spread over the whole box.
    double hi = std::max(L, room) + d;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (spacing + hi);
      const Lattice t = lattice_for(L, rows_room, mid);
      if (static_cast<long long>(t.columns) * t.rows >= N) spacing = mid;
      else hi = mid;
    }
    lat = lattice_for(L, rows_room, spacing);
  }
  const long long sites = static_cast<long long>(lat.columns) * lat.rows;
  if (sites < N)
    throw InputError(s.source_file, "grains.layers",
                     fmt::format("{} disks do not fit without overlap below the lid (room for {}); "
                                 "allowed: fewer layers or a larger box.height",
                                 N, sites));
  std::vector<long long> chosen;
  if (s.initial.region == InitialSpec::Region::box) {
    std::vector<long long> all(sites);
    std::iota(all.begin(), all.end(), 0);
    std::shuffle(all.begin(), all.end(), rng);
    chosen.assign(all.begin(), all.begin() + N);
    std::sort(chosen.begin(), chosen.end());
  } else {
    // The bed: full rows from the piston up; the last row a random subset of its sites.
    const long long full = (N / lat.columns) * static_cast<long long>(lat.columns);
    for (long long k = 0; k < full; ++k) chosen.push_back(k);
    std::vector<long long> last(lat.columns);
    std::iota(last.begin(), last.end(), full);
    std::shuffle(last.begin(), last.end(), rng);
    for (long long k = 0; k < N - full; ++k) chosen.push_back(last[k]);
  }
  InitialDisks out;
  const double jitter = std::min(0.25 * (spacing - d), 0.25 * margin);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (long long k : chosen) {
    const long long row = k / lat.columns, col = k % lat.columns;
    double x = (col + 0.5 + 0.5 * (row % 2)) * lat.ax + u(rng);
    x = std::fmod(x, L);
    if (x < 0) x += L;
    double z = z_floor + 0.5 * margin + row * lat.az + u(rng);
    z = std::clamp(z, z_floor + 1e-6 * d, z_ceiling - 1e-6 * d);
    out.x.push_back(x);
    out.z.push_back(z);
  }
  const double speed = initial_speed(s);
  std::normal_distribution<double> gauss(0.0, speed);
  double mean_vx = 0;
  for (int i = 0; i < N; ++i) {
    out.vx.push_back(gauss(rng));
    out.vz.push_back(gauss(rng));
    mean_vx += out.vx.back() / N;
  }
  for (double& v : out.vx) v -= mean_vx;  // zero total x-momentum
  if (s.rotation) {
    // Equipartition with the translation: I w^2 = m speed^2, I = q m a^2.
    std::normal_distribution<double> spin(0.0, speed / (a * std::sqrt(s.rotation->inertia)));
    for (int i = 0; i < N; ++i) out.spin.push_back(spin(rng));
  } else {
    out.spin.assign(N, 0.0);
  }
  return out;
}

}  // namespace vgas::particles
