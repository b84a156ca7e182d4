#pragma once
// The random numbers of one DSMC run (docs/architecture.md, "Conventions"): one std::mt19937_64 stream seeded
// from the scene's seed, so the same seed gives the same run. Thin helpers turn its 64-bit words
// into the few variates the method needs without the overhead of <random>'s distributions.
#include <cstdint>
#include <random>

#include "dsmc/circle_table.hpp"

namespace vgas::dsmc {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform integer in [0, n), n >= 1 (n < 2^32; the product of a 53-bit uniform and n is < n).
  std::uint32_t index(std::uint32_t n) { return static_cast<std::uint32_t>(uniform() * n); }
  // A unit vector uniform on the circle without trigonometry (Marsaglia's rejection: a point
  // uniform in the unit disk, doubled in angle). One 64-bit word per try, 32 bits per coordinate.
  void unit_vector(double& cx, double& cz) {
    for (;;) {
      const std::uint64_t w = engine_();
      const double a = static_cast<double>(w >> 32) * 0x1.0p-31 - 1.0;
      const double b = static_cast<double>(w & 0xffffffffu) * 0x1.0p-31 - 1.0;
      const double s = a * a + b * b;
      if (s < 1.0 && s > 1e-12) {
        const double inv = 1.0 / s;
        cx = (a * a - b * b) * inv;
        cz = 2.0 * a * b * inv;
        return;
      }
    }
  }
  // A unit vector uniform on the circle from 32 random bits (one half of a word()), no rejection.
  void unit_vector_from(std::uint32_t bits, double& cx, double& cz) const { circle_.unit_vector(bits, cx, cz); }
  // A raw 64-bit word: its two 32-bit halves serve as two independent indices (index_from).
  std::uint64_t word() { return engine_(); }
  // Uniform integer in [0, n) from 32 random bits (non-uniformity n / 2^32, negligible).
  static std::uint32_t index_from(std::uint32_t bits, std::uint32_t n) {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(bits) * n) >> 32);
  }
  double normal() { return gauss_(engine_); }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  CircleTable circle_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace vgas::dsmc
