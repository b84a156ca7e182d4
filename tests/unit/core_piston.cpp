// Piston waveforms (docs/physics.md §1): stroke, mean position, maximum speed, a triangle-wave velocity,
// continuity at the switches, |a| = 16 A f^2, next_switch; the sine waveform likewise.
#include <catch2/catch.hpp>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/model/piston.hpp"

using namespace vgas;

namespace {

template <class P>
double integrate_position(const P& p, double a, double b, std::vector<double> breaks) {
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
  auto fn = [](double t, void* q) { return static_cast<const P*>(q)->position(t); };
  gsl_function F{fn, const_cast<void*>(static_cast<const void*>(&p))};
  breaks.insert(breaks.begin(), a);
  breaks.push_back(b);
  double result = 0, error = 0;
  gsl_integration_qagp(&F, breaks.data(), breaks.size(), 1e-14, 1e-12, 200, w, &result, &error);
  gsl_integration_workspace_free(w);
  return result;
}

const std::vector<std::pair<double, double>> strokes_and_frequencies = {
    {0.025, 10}, {0.025, 30}, {0.01, 5}, {0.05, 50}, {0.025, 22}, {0.001, 17}};

}  // namespace

TEST_CASE("parabolic piston: stroke A, lowest at t = 0, highest at t = tau/2", "[piston]") {
  for (auto [A, f] : strokes_and_frequencies) {
    const ParabolicPiston p{A, f};
    INFO("A = " << A << ", f = " << f);
    for (double start : {0.0, 0.37 / f, 1234.5 / f}) {
      double lo = 1e9, hi = -1e9;
      const int M = 20000;
      for (int i = 0; i <= M; ++i) {
        const double z = p.position(start + i * p.period() / M);
        lo = std::min(lo, z), hi = std::max(hi, z);
      }
      CHECK(hi - lo == Approx(A).epsilon(1e-6));  // the grid may miss the extrema by O(1/M^2)
      CHECK(lo >= -A / 2 * (1 + 1e-12));
      CHECK(hi <= A / 2 * (1 + 1e-12));
    }
    CHECK(p.position(0.0) == Approx(-A / 2).epsilon(1e-14));
    CHECK(p.position(0.5 / f) == Approx(A / 2).epsilon(1e-14));
    CHECK(p.position(7.0 / f) == Approx(-A / 2).epsilon(1e-9));
    CHECK(p.velocity(0.0) == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("parabolic piston: mean position over a cycle is 0 (GSL quadrature)", "[piston]") {
  for (auto [A, f] : strokes_and_frequencies) {
    const ParabolicPiston p{A, f};
    const double s = p.t0();
    for (double start : {0.0, 0.123 * p.period(), 10 * p.period()}) {
      // Break points at the switches inside [start, start + tau].
      std::vector<double> breaks;
      for (int k = -41; k < 100; k += 2)
        if (k * s > start && k * s < start + p.period()) breaks.push_back(k * s);
      const double mean = integrate_position(p, start, start + p.period(), breaks) / p.period();
      CHECK(std::abs(mean) < 1e-10 * A);
      // Each half: the lower parabola averages -A/3, the upper +A/3.
    }
    CHECK(integrate_position(p, -s, s, {}) / (2 * s) == Approx(-A / 3).epsilon(1e-12));
    CHECK(integrate_position(p, s, 3 * s, {}) / (2 * s) == Approx(A / 3).epsilon(1e-12));
  }
}

TEST_CASE("parabolic piston: V = max|v| = 4 A f and |a| = 16 A f^2", "[piston]") {
  for (auto [A, f] : strokes_and_frequencies) {
    const ParabolicPiston p{A, f};
    INFO("A = " << A << ", f = " << f);
    CHECK(p.max_speed() == Approx(4 * A * f).epsilon(1e-15));
    CHECK(p.max_acceleration() == Approx(16 * A * f * f).epsilon(1e-15));
    double vmax = 0;
    const int M = 40000;
    for (int i = 0; i < M; ++i) {
      const double t = (i + 0.5) * p.period() / M;
      vmax = std::max(vmax, std::abs(p.velocity(t)));
      CHECK(std::abs(p.acceleration(t)) == Approx(16 * A * f * f).epsilon(1e-12));
    }
    CHECK(vmax == Approx(4 * A * f).epsilon(1e-4));
    CHECK(vmax <= 4 * A * f * (1 + 1e-12));
    CHECK(std::abs(p.velocity(p.t0())) == Approx(4 * A * f).epsilon(1e-12));
    CHECK(std::abs(p.velocity(3 * p.t0())) == Approx(4 * A * f).epsilon(1e-12));
  }
}

TEST_CASE("parabolic piston: the velocity is uniform on [-V, V] over a cycle", "[piston]") {
  const ParabolicPiston p{0.025, 30};
  const double V = p.max_speed();
  const int M = 1000000, bins = 40;
  std::vector<int> count(bins, 0);
  for (int i = 0; i < M; ++i) {
    const double v = p.velocity((i + 0.5) * p.period() / M);
    count[std::clamp(static_cast<int>((v + V) / (2 * V) * bins), 0, bins - 1)]++;
  }
  // A triangle wave spends equal time in equal velocity bins; the regular time grid adds at most
  // a couple of samples per bin edge.
  for (int c : count) CHECK(std::abs(c - M / bins) <= 4);
}

TEST_CASE("parabolic piston: v = dz/dt, a = dv/dt, continuity at the switches", "[piston]") {
  for (auto [A, f] : strokes_and_frequencies) {
    const ParabolicPiston p{A, f};
    INFO("A = " << A << ", f = " << f);
    const double tau = p.period(), V = p.max_speed(), a = p.max_acceleration();
    const double h = 1e-7 * tau;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(-3 * tau, 20 * tau);
    for (int i = 0; i < 2000; ++i) {
      const double t = U(rng);
      const double dz = (p.position(t + h) - p.position(t - h)) / (2 * h);
      CHECK(dz == Approx(p.velocity(t)).margin(1e-6 * V));
      // Away from a switch, the acceleration is the derivative of the velocity.
      if (std::abs(std::remainder(t - p.t0(), 2 * p.t0())) > 10 * h) {
        const double dv = (p.velocity(t + h) - p.velocity(t - h)) / (2 * h);
        CHECK(dv == Approx(p.acceleration(t)).epsilon(1e-6));
      }
    }
    for (int k = -5; k < 40; k += 2) {  // switches at odd multiples of t0
      const double ts = k * p.t0();
      const double e = 1e-9 * tau;
      CHECK(std::abs(p.position(ts + e) - p.position(ts - e)) <= 2.0 * V * e * (1 + 1e-6) + 1e-15);
      CHECK(std::abs(p.velocity(ts + e) - p.velocity(ts - e)) <= 2.0 * a * e * (1 + 1e-6) + 1e-12 * V);
      CHECK(p.acceleration(ts + e) * p.acceleration(ts - e) < 0);  // the sign flips there
      CHECK(std::abs(p.velocity(ts)) == Approx(V).epsilon(1e-9));
      CHECK(std::abs(p.position(ts)) == Approx(0.0).margin(1e-9 * A));  // mid stroke at the switches
    }
  }
}

TEST_CASE("parabolic piston: next_switch", "[piston]") {
  for (auto [A, f] : strokes_and_frequencies) {
    const ParabolicPiston p{A, f};
    INFO("A = " << A << ", f = " << f);
    const double s = p.t0();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-10 * p.period(), 1000 * p.period());
    std::vector<double> times;
    for (int i = 0; i < 3000; ++i) times.push_back(U(rng));
    for (int k = -9; k < 2000; k += 2) times.push_back(k * s);  // exactly at (computed) switches
    for (int k = -9; k < 2000; k += 2) times.push_back(std::nextafter(k * s, -1e300));
    for (double t : times) {
      INFO("t = " << t);
      const double ts = p.next_switch(t);
      REQUIRE(ts > t);
      CHECK(ts - t <= 2 * s * (1 + 1e-9));
      // At an odd multiple of t0.
      const double k = ts / s;
      CHECK(std::abs(k - std::round(k)) < 1e-9 * std::max(1.0, std::abs(k)));
      CHECK(std::abs(std::fmod(std::round(k), 2.0)) == 1.0);
      // No switch strictly between t and ts: the acceleration keeps one sign.
      // (Points within round-off of a switch may fall on either side: skip them.)
      const double sign = p.acceleration(0.5 * (t + ts)), margin = 1e-9 * p.period();
      for (int j = 1; j < 20; ++j) {
        const double u = t + (ts - t) * j / 20.0;
        if (u - t > margin && ts - u > margin) CHECK(p.acceleration(u) * sign > 0);
      }
      // And the acceleration does flip at ts.
      CHECK(p.acceleration(ts - margin) * p.acceleration(ts + margin) < 0);
    }
  }
}

TEST_CASE("parabolic piston: the phase reduction is the exact remainder (bit for bit fmod)", "[piston]") {
  // reduced() uses one fused multiply-add instead of fmod; both must give the same double, also
  // at and next to multiples of the period, where a rounded quotient needs the corrections.
  std::mt19937_64 rng(7);
  for (const double f : {5.0, 20.0, 30.0, 47.3}) {
    const ParabolicPiston p{0.025, f};
    const double tau = p.period(), s = p.t0();
    auto by_fmod = [&](double t) {
      double u = std::fmod(t + s, tau);
      if (u < 0) u += tau;
      return u - s;
    };
    std::uniform_real_distribution<double> span(0.0, 1e5 * tau);
    std::vector<double> times{0.0, s, 2 * s, 3 * s, tau};
    for (int k = 1; k < 200000; k *= 3) {
      const double t = k * tau - s;
      times.insert(times.end(), {t, std::nextafter(t, 0.0), std::nextafter(t, 1e300)});
    }
    for (int i = 0; i < 100000; ++i) times.push_back(span(rng));
    int differ = 0;
    for (const double t : times) differ += p.reduced(t) != by_fmod(t);
    CHECK(differ == 0);
  }
}

TEST_CASE("sine piston: stroke A, mean 0, V = pi A f, a_max = (A/2) w^2, v = dz/dt", "[piston]") {
  for (auto [A, f] : strokes_and_frequencies) {
    const SinePiston p{A, f};
    INFO("A = " << A << ", f = " << f);
    const double w = 2 * std::numbers::pi * f;
    CHECK(p.max_speed() == Approx(std::numbers::pi * A * f).epsilon(1e-15));
    CHECK(p.max_acceleration() == Approx(0.5 * A * w * w).epsilon(1e-15));
    double lo = 1e9, hi = -1e9, vmax = 0, amax = 0;
    const int M = 20000;
    for (int i = 0; i <= M; ++i) {
      const double t = 0.3 * p.period() + i * p.period() / M;
      lo = std::min(lo, p.position(t)), hi = std::max(hi, p.position(t));
      vmax = std::max(vmax, std::abs(p.velocity(t)));
      amax = std::max(amax, std::abs(p.acceleration(t)));
    }
    CHECK(hi - lo == Approx(A).epsilon(1e-6));
    CHECK(vmax == Approx(std::numbers::pi * A * f).epsilon(1e-6));
    CHECK(amax == Approx(0.5 * A * w * w).epsilon(1e-6));
    CHECK(integrate_position(p, 0.1, 0.1 + p.period(), {}) / p.period() == Approx(0.0).margin(1e-12 * A));
    const double h = 1e-7 * p.period();
    for (double t = -1.0; t < 1.0; t += 0.0173) {
      CHECK((p.position(t + h) - p.position(t - h)) / (2 * h) == Approx(p.velocity(t)).margin(1e-6 * vmax));
      CHECK((p.velocity(t + h) - p.velocity(t - h)) / (2 * h) == Approx(p.acceleration(t)).margin(1e-6 * amax));
    }
  }
}

TEST_CASE("the PistonMotion helpers dispatch to the waveform", "[piston]") {
  const PistonMotion para = ParabolicPiston{0.02, 25}, sine = SinePiston{0.02, 25};
  CHECK(piston_max_speed(para) == Approx(4 * 0.02 * 25));
  CHECK(piston_max_speed(sine) == Approx(std::numbers::pi * 0.02 * 25));
  CHECK(piston_period(para) == Approx(0.04));
  CHECK(piston_position(para, 0.013) == ParabolicPiston{0.02, 25}.position(0.013));
  CHECK(piston_velocity(sine, 0.013) == SinePiston{0.02, 25}.velocity(0.013));
  CHECK(piston_acceleration(sine, 0.013) == SinePiston{0.02, 25}.acceleration(0.013));
}

TEST_CASE("each waveform carries its phase convention, switches and scene key", "[piston]") {
  const PistonMotion para = ParabolicPiston{0.02, 25}, sine = SinePiston{0.02, 25};
  // Phase 0 = piston lowest: where each waveform says, and nowhere else.
  for (const PistonMotion& p : {para, sine}) {
    const double t_low = piston_lowest_time(p);
    CHECK(t_low == Approx(piston_lowest_phase(p) * piston_period(p)));
    CHECK(piston_position(p, t_low) == Approx(-0.01).margin(1e-15));
    CHECK(piston_velocity(p, t_low) == Approx(0.0).margin(1e-12));
  }
  CHECK(piston_lowest_time(sine) == Approx(0.75 * 0.04));
  CHECK(piston_lowest_time(para) == 0.0);
  // The parabolic acceleration jumps at odd multiples of t0; the sine never.
  CHECK(piston_next_switch(para, 0.001) == Approx(0.01));
  CHECK(std::isinf(piston_next_switch(sine, 0.001)));
  // The keys a scene names, and the waveform a key builds.
  CHECK(waveform_keys() == std::vector<std::string>{"parabolic", "sine"});
  for (const std::string& key : waveform_keys()) {
    const PistonMotion p = make_piston(key, 0.02, 25);
    CHECK(waveform_key(p) == key);
    CHECK(piston_period(p) == Approx(0.04));
  }
}
