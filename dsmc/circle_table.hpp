#pragma once
// The unit vector at the angle 2 pi (b + 1/2) / 2^32 of 32 random bits b, branch-free and without a
// rejection loop or a division (the collision loop's direction s, docs/physics.md §6): a table of 256
// directions at the centres of equal arcs, rotated by the remaining angle |delta| <= pi/256 whose
// cosine and sine come from their Taylor series (truncation below 1e-19, far below rounding).
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace vgas::dsmc {

class CircleTable {
 public:
  CircleTable() {
    for (int k = 0; k < arcs; ++k) {
      const double a = 2.0 * std::numbers::pi * (k + 0.5) / arcs;
      cos_[k] = std::cos(a), sin_[k] = std::sin(a);
    }
  }

  void unit_vector(std::uint32_t bits, double& cx, double& cz) const {
    const int k = static_cast<int>(bits >> 24);
    // delta = 2 pi ((bits mod 2^24) + 1/2) / 2^32 - pi / 256, in (-pi/256, pi/256)
    const double d = (static_cast<double>(bits & 0xffffffu) + 0.5) * step - half_arc;
    const double d2 = d * d;
    const double c = 1.0 - d2 * (0.5 - d2 * (1.0 / 24 - d2 * (1.0 / 720)));  // error < d^8/8! ~ 1e-20
    const double s = d * (1.0 - d2 * (1.0 / 6 - d2 * (1.0 / 120)));         // error < d^7/7! ~ 1e-17
    cx = cos_[k] * c - sin_[k] * s;
    cz = sin_[k] * c + cos_[k] * s;
  }

 private:
  static constexpr int arcs = 256;
  static constexpr double step = 2.0 * std::numbers::pi * 0x1.0p-32;
  static constexpr double half_arc = std::numbers::pi / arcs;
  std::array<double, arcs> cos_{}, sin_{};
};

}  // namespace vgas::dsmc
