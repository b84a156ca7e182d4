#include "dsmc/periodic_box.hpp"

#include <cmath>
#include <numbers>

#include "core/model/kinetic.hpp"

namespace vgas::dsmc {
namespace {

std::vector<double> uniform_edges(double lo, double hi, int rows) {
  std::vector<double> e(rows + 1);
  for (int k = 0; k <= rows; ++k) e[k] = lo + (hi - lo) * k / rows;
  e[rows] = hi;
  return e;
}

PeriodicBox::AnyCollider make_collider(const PeriodicBoxSpec& s) {
  const RoughParams rough{s.rotation ? s.rotation->tangential : -1.0, s.rotation ? s.rotation->inertia : 0.5,
                          0.5 * s.diameter};
  return std::visit(
      [&](const auto& law) -> PeriodicBox::AnyCollider {
        using Law = std::decay_t<decltype(law)>;
        if (s.rotation) return EnskogCollider<Law, true>(s.diameter, s.mass, law, rough);
        return EnskogCollider<Law, false>(s.diameter, s.mass, law, rough);
      },
      BuiltinLaws::to_variant(s.law));
}

}  // namespace

PeriodicBox::PeriodicBox(const PeriodicBoxSpec& spec)
    : spec_(spec),
      density_(spec.area_fraction * 4.0 / (std::numbers::pi * spec.diameter * spec.diameter)),
      grid_(uniform_edges(0.0, spec.height, spec.rows), spec.columns, spec.width, spec.diameter, true),
      rng_(spec.seed),
      collider_(make_collider(spec)) {
  const int n = spec.sim_disks;
  p_.resize(n, spec.rotation.has_value());
  double mx = 0, mz = 0;
  for (int i = 0; i < n; ++i) {
    p_.x[i] = rng_.uniform() * spec.width;
    p_.z[i] = rng_.uniform() * spec.height;
    p_.vx[i] = spec.speed * rng_.normal();
    p_.vz[i] = spec.speed * rng_.normal();
    mx += p_.vx[i], mz += p_.vz[i];
  }
  for (int i = 0; i < n; ++i) p_.vx[i] -= mx / n, p_.vz[i] -= mz / n;  // at rest as a whole
  if (spec.rotation) {
    const double q = spec.rotation->inertia;
    const double spin_scale = spec.speed / (std::sqrt(q) * 0.5 * spec.diameter);  // equipartition
    for (int i = 0; i < n; ++i) p_.spin[i] = spin_scale * rng_.normal();
  }
}

double PeriodicBox::chi() const {
  return capped_pair_correlation(area_fraction_of(density_, spec_.diameter));
}

double PeriodicBox::momentum_x() const {
  double s = 0;
  for (double v : p_.vx) s += v;
  return s / p_.size();
}
double PeriodicBox::momentum_z() const {
  double s = 0;
  for (double v : p_.vz) s += v;
  return s / p_.size();
}

double PeriodicBox::temperature() const {
  const double ux = momentum_x(), uz = momentum_z();
  double s = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double a = p_.vx[i] - ux, b = p_.vz[i] - uz;
    s += a * a + b * b;
  }
  return 0.5 * spec_.mass * s / p_.size();
}

double PeriodicBox::sonine_a2() const {
  const double ux = momentum_x(), uz = momentum_z();
  double s2 = 0, s4 = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double a = p_.vx[i] - ux, b = p_.vz[i] - uz;
    const double c2 = a * a + b * b;
    s2 += c2, s4 += c2 * c2;
  }
  const double n = static_cast<double>(p_.size());
  const double m2 = s2 / n, m4 = s4 / n;
  return 0.5 * m4 / (m2 * m2) - 1.0;  // <c^4>/<c^2>^2 = ((d + 2)/d)(1 + a2) = 2 (1 + a2) at d = 2
}

double PeriodicBox::collision_frequency() const {
  return 2.0 * density_ * spec_.diameter * chi() * std::sqrt(std::numbers::pi * temperature() / spec_.mass);
}

void PeriodicBox::advance(double dt, int steps) {
  std::visit([&](auto& c) { run(c, dt, steps); }, collider_);
}

template <class Collider>
void PeriodicBox::run(Collider& collider, double dt, int steps) {
  constexpr bool spin = Collider::spin;
  const double L = spec_.width, H = spec_.height;
  const double weight = density_ * L * H / static_cast<double>(p_.size());  // real disks per simulated disk
  const double cell_area = grid_.column_width() * (H / grid_.rows());
  for (int s = 0; s < steps; ++s) {
    // Streaming with periodic wrap, fused into the sort's first pass.
    auto stream = [&](int i) {
      double x = p_.x[i] + p_.vx[i] * dt, z = p_.z[i] + p_.vz[i] * dt;
      if (x < 0 || x >= L) x -= L * std::floor(x / L);
      if (x >= L) x = 0;
      if (z < 0 || z >= H) z -= H * std::floor(z / H);
      if (z >= H) z = 0;
      p_.x[i] = x, p_.z[i] = z;
    };
    if (spec_.stream)
      sorter_.sort<spin, false>(p_, grid_, occ_, stream);
    else
      sorter_.sort<spin, false>(p_, grid_, occ_);
    cell_density_.resize(grid_.cells());
    for (int c = 0; c < grid_.cells(); ++c) cell_density_[c] = weight * occ_.count[c] / cell_area;
    collider.collide(p_, grid_, occ_, cell_density_, dt, rng_, tally_);
    time_ += dt;
    ++steps_;
  }
}

}  // namespace vgas::dsmc
