#pragma once
// The random numbers of one DSMC run (DESIGN.md, "Randomness"): one std::mt19937_64 stream seeded
// from the scene's seed, so the same seed gives the same run. Thin helpers turn its 64-bit words
// into the few variates the method needs without the overhead of <random>'s distributions.
#include <array>
#include <cstdint>
#include <random>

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
  // The same distribution as unit_vector(), from a buffer refilled in batches: the rejection test
  // becomes a branch-free compaction (a rejected try is overwritten by the next), so the collision
  // loop does not pay a mispredicted branch per rejection (about one try in five).
  void unit_vector_batched(double& cx, double& cz) {
    if (next_unit_ == unit_batch) refill_unit_vectors();
    cx = unit_x_[next_unit_], cz = unit_z_[next_unit_];
    ++next_unit_;
  }
  // A raw 64-bit word: its two 32-bit halves serve as two independent indices (index_from).
  std::uint64_t word() { return engine_(); }
  // 32 random bits: the two halves of one word in turn (half the engine calls of word()).
  std::uint32_t bits32() {
    if (has_half_) {
      has_half_ = false;
      return half_;
    }
    const std::uint64_t w = engine_();
    half_ = static_cast<std::uint32_t>(w >> 32), has_half_ = true;
    return static_cast<std::uint32_t>(w);
  }
  // Uniform integer in [0, n) from 32 random bits (non-uniformity n / 2^32, negligible).
  static std::uint32_t index_from(std::uint32_t bits, std::uint32_t n) {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(bits) * n) >> 32);
  }
  double normal() { return gauss_(engine_); }
  std::mt19937_64& engine() { return engine_; }

 private:
  void refill_unit_vectors() {
    // Each try writes slot n; n only advances on acceptance, and at most once per try, so the
    // writes stay inside the buffer.
    int n = 0;
    while (n < unit_batch) {
      for (int t = n; t < unit_batch; ++t) {
        const std::uint64_t w = engine_();
        const double a = static_cast<double>(w >> 32) * 0x1.0p-31 - 1.0;
        const double b = static_cast<double>(w & 0xffffffffu) * 0x1.0p-31 - 1.0;
        const double s = a * a + b * b;
        const double inv = 1.0 / s;  // inf or huge when s ~ 0: such a try is not kept
        unit_x_[n] = (a * a - b * b) * inv;
        unit_z_[n] = 2.0 * a * b * inv;
        n += static_cast<int>((s < 1.0) & (s > 1e-12));
      }
    }
    next_unit_ = 0;
  }

  static constexpr int unit_batch = 256;
  std::mt19937_64 engine_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  std::array<double, unit_batch> unit_x_{}, unit_z_{};
  int next_unit_ = unit_batch;
  std::uint32_t half_ = 0;
  bool has_half_ = false;
};

}  // namespace vgas::dsmc
