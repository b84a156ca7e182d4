// The exact contact-time solvers (core/model/flight.hpp) against a brute-force oracle: a fine time scan of
// the gap with bisection refinement, on >= 1e5 random cases (lid and piston, parabolic and sine,
// with and without gravity), including grazing, touching and round-off-overlapping starts.
//
// The oracle applies the same convention as the solvers (flight.hpp): touching (gap <= tol) and
// approaching -> contact now; touching and receding -> no event now; otherwise the first time the gap
// goes from > 0 to <= 0. A scan can miss a dip narrower than its step (the solver then finds an
// earlier contact, which is checked to be genuine); the solver must never miss a contact the scan
// finds, and where both find one they agree to round-off.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/model/flight.hpp"

using namespace vgas;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

struct LidGap {
  Flight f;
  double radius, z_lid;
  double gap(double t) const { return z_lid - radius - f.position(t); }
  double rate(double t) const { return -f.velocity(t); }
  double curvature(double) const { return f.g; }
  double solve(double t_max) const { return next_lid_contact(f, radius, z_lid, t_max); }
};

template <class Piston>
struct PistonGap {
  Flight f;
  double radius;
  Piston p;
  double gap(double t) const { return f.position(t) - radius - p.position(t); }
  double rate(double t) const { return f.velocity(t) - p.velocity(t); }
  double curvature(double t) const { return -f.g - p.acceleration(t); }
  double solve(double t_max) const { return next_piston_contact(f, radius, p, t_max); }
};

// The oracle: earliest closing of the gap in [t0, t_max] on a scan of `steps` steps plus `hints`.
template <class Gap>
double brute_force_contact(const Gap& G, double t0, double t_max, double tol, int steps, std::vector<double> hints) {
  const double g0 = G.gap(t0), r0 = G.rate(t0), k0 = G.curvature(t0);
  if (g0 <= tol && (r0 < 0 || (r0 == 0 && k0 < 0))) return t0;
  // Touching and receding so slowly that the gap peaks below zero: it never opens; the contact is
  // where it stops receding (then touching and approaching).
  if (g0 <= tol && r0 > 0 && k0 < 0 && g0 + r0 * r0 / (-2 * k0) < 0) {
    const double t_peak = t0 + r0 / -k0;
    return t_peak <= t_max ? t_peak : no_contact;
  }
  if (g0 <= tol && r0 > 0 && k0 < 0) {
    // It opens, then closes again very soon: resolve that excursion.
    const double t_peak = t0 + r0 / -k0;
    for (double x : {0.25, 0.5, 1.0, 1.5, 1.9, 2.1, 3.0}) hints.push_back(t0 + x * (t_peak - t0));
  }
  std::vector<double> times;
  times.reserve(steps + hints.size() + 1);
  for (int i = 1; i <= steps; ++i) times.push_back(i == steps ? t_max : t0 + (t_max - t0) * i / steps);
  for (double h : hints)
    if (h > t0 && h < t_max) times.push_back(h);
  std::sort(times.begin(), times.end());
  double lo = t0, g_lo = g0;
  for (double t : times) {
    const double g = G.gap(t);
    if (g_lo > 0 && g <= 0) {
      double hi = t;
      for (int it = 0; it < 200; ++it) {  // bisection down to adjacent doubles
        const double mid = lo + 0.5 * (hi - lo);
        if (mid <= lo || mid >= hi) break;
        (G.gap(mid) > 0 ? lo : hi) = mid;
      }
      return hi;
    }
    lo = t, g_lo = g;
  }
  return no_contact;
}

// Round-off scale of the gap near time t (lengths, and speeds times the rounding of t itself), and
// the matching time uncertainty of a root there.
template <class Gap>
double gap_noise(const Gap& G, double t0, double t, double half_stroke, double wall_speed, double tol) {
  const double tau = t - t0;
  const double length = std::abs(G.f.z) + std::abs(G.f.v * tau) + G.f.g * tau * tau + half_stroke + G.radius + 0.1;
  const double speed = std::abs(G.f.v) + G.f.g * std::abs(tau) + wall_speed;
  return std::max(256 * eps * length + 16 * eps * std::abs(t) * speed, 2 * tol);
}
template <class Gap>
double time_noise(const Gap& G, double t, double noise) {
  const double rate = std::abs(G.rate(t)), curv = std::abs(G.curvature(t));
  double dt = rate > 0 ? noise / rate : std::numeric_limits<double>::infinity();
  if (curv > 0) dt = std::min(dt, 2 * std::sqrt(noise / curv));
  return dt + 64 * eps * std::abs(t);
}

struct Tally {
  long cases = 0, both = 0, neither = 0, now = 0, solver_earlier = 0, grazing_contacts = 0, ambiguous = 0;
};

// One case: the solver against the oracle.
// A grazing case: the gap has a tangency (or a narrow dip) of signed depth `depth` at `t_star`.
struct Grazing {
  bool on = false;
  double t_star = 0, depth = 0;
};

template <class Gap>
void compare(const Gap& G, double t0, double t_max, double half_stroke, double wall_speed, Grazing grazing,
             const std::vector<double>& hints, Tally& tally, int steps) {
  const bool grazing_case = grazing.on;
  const double tol = contact_tolerance(2 * G.radius);
  const double ts = G.solve(t_max);
  const double tb = brute_force_contact(G, t0, t_max, tol, steps, hints);
  ++tally.cases;
  INFO(std::setprecision(17) << "t0 = " << t0 << ", t_max = " << t_max << ", z = " << G.f.z << ", v = " << G.f.v << ", g = " << G.f.g
               << ", gap(t0) = " << G.gap(t0) << ", rate(t0) = " << G.rate(t0) << ", curvature(t0) = "
               << G.curvature(t0));
  INFO(std::setprecision(17) << "solver: " << ts << " (gap " << (std::isfinite(ts) ? G.gap(ts) : 0.0) << "), brute force: " << tb);
  if (std::isfinite(ts)) {
    REQUIRE(ts >= t0);
    REQUIRE(ts <= t_max);
  }
  // A dip shallower than the round-off of the gap is a matter of rounding: either answer is right.
  if (grazing_case && std::abs(grazing.depth) <= 4 * gap_noise(G, t0, grazing.t_star, half_stroke, wall_speed, tol)) {
    const bool solver_at_dip = std::isfinite(ts) && std::abs(ts - grazing.t_star) < 1e-3 * (t_max - t0 + 1e-9);
    const bool brute_at_dip = std::isfinite(tb) && std::abs(tb - grazing.t_star) < 1e-3 * (t_max - t0 + 1e-9);
    if (solver_at_dip != brute_at_dip) {
      ++tally.ambiguous;
      return;
    }
  }
  if (std::isfinite(tb)) {
    const double noise = gap_noise(G, t0, tb, half_stroke, wall_speed, tol);
    const double dt = time_noise(G, tb, noise);
    // Never misses an earlier (or this) contact found by brute force.
    REQUIRE(ts <= tb + dt);
    if (tb == t0) ++tally.now;
    if (ts >= tb - dt) {
      ++tally.both;
      if (grazing_case) ++tally.grazing_contacts;
      return;
    }
  }
  if (!std::isfinite(ts)) {
    ++tally.neither;
    return;
  }
  // The solver found a contact the scan missed (a dip narrower than a scan step) or an earlier one:
  // it must be genuine, i.e. the gap is closed to round-off there and closing.
  ++tally.solver_earlier;
  const double noise = gap_noise(G, t0, ts, half_stroke, wall_speed, tol);
  CHECK(std::abs(G.gap(ts)) <= noise);
  CHECK(G.rate(ts) <= std::sqrt(noise * std::abs(G.curvature(ts))) * 4 + 1e-12);
}

// Random starts: a fraction touching (gap exactly 0 by construction), overlapping by round-off,
// tiny gaps, and ordinary gaps; relative velocities of either sign, some exactly zero.
struct Draw {
  std::mt19937_64 rng;
  explicit Draw(std::uint64_t seed) : rng(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  double log_uniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
  bool chance(double p) { return uniform(0, 1) < p; }
  double gravity() {
    const double u = uniform(0, 1);
    return u < 0.3 ? 0.0 : (u < 0.7 ? 9.8 : uniform(0, 60));
  }
  double start_gap(double tol) {
    const double u = uniform(0, 1);
    if (u < 0.10) return 0.0;                              // touching exactly
    if (u < 0.15) return -log_uniform(1e-17, 1e-14);       // overlapping by round-off
    if (u < 0.22) return log_uniform(1e-16, tol);          // touching within the tolerance
    if (u < 0.40) return log_uniform(1e-12, 1e-3);         // close
    return uniform(0, 0.04);                               // ordinary
  }
  double relative_speed() {
    const double u = uniform(0, 1);
    if (u < 0.08) return 0.0;
    if (u < 0.20) return (chance(0.5) ? 1 : -1) * log_uniform(1e-9, 1e-2);
    return uniform(-3, 3);
  }
  double start_time(double tau) { return chance(0.1) ? uniform(0, 2000 * tau) : uniform(-2 * tau, 10 * tau); }
};

constexpr int scan_steps = 1500;

}  // namespace

TEST_CASE("first_closing_root: edge cases", "[flight]") {
  const double inf = no_contact, tol = 1e-13;
  // Touching (or overlapping) and closing: now.
  CHECK(first_closing_root(0.0, -1.0, 0.0, 1.0, tol) == 0.0);
  CHECK(first_closing_root(0.5 * tol, -1e-9, 5.0, 1.0, tol) == 0.0);
  CHECK(first_closing_root(-1e-9, -1.0, -1.0, 1.0, tol) == 0.0);
  CHECK(first_closing_root(0.0, 0.0, -1.0, 1.0, tol) == 0.0);  // at rest, accelerating into the wall
  // Touching and opening: no event now; the gap closes again at the far root if it curves back.
  CHECK(first_closing_root(0.0, 1.0, 0.0, 1e9, tol) == inf);
  CHECK(first_closing_root(0.0, 1.0, 2.0, 1e9, tol) == inf);
  CHECK(first_closing_root(0.0, 2.0, -4.0, 10.0, tol) == Approx(0.5).epsilon(1e-15));
  CHECK(first_closing_root(0.5 * tol, 2.0, -4.0, 10.0, tol) == Approx(0.5).epsilon(1e-12));
  CHECK(first_closing_root(0.0, 2.0, -4.0, 0.4, tol) == inf);  // beyond tau_max
  // Overlapping by round-off and receding too slowly to open: the contact is at the peak of the gap.
  CHECK(first_closing_root(-1e-15, 1e-9, -1.0, 1.0, tol) == Approx(5e-10).epsilon(1e-15));
  CHECK(first_closing_root(-1e-15, 1e-9, -1.0, 1e-10, tol) == inf);
  CHECK(first_closing_root(0.0, 0.0, 1.0, 1.0, tol) == inf);   // at rest, accelerating away
  CHECK(first_closing_root(0.0, 0.0, 0.0, 1.0, tol) == inf);   // at rest, touching forever
  // Open gap, straight flight.
  CHECK(first_closing_root(1.0, -2.0, 0.0, 10.0, tol) == Approx(0.5).epsilon(1e-15));
  CHECK(first_closing_root(1.0, 2.0, 0.0, 10.0, tol) == inf);
  CHECK(first_closing_root(1.0, 0.0, 0.0, 10.0, tol) == inf);
  // Open gap, curved flight: two positive roots -> the first; one positive root -> it.
  CHECK(first_closing_root(2.0, -3.0, 1.0, 10.0, tol) == Approx(1.0).epsilon(1e-15));  // roots 1, 2
  CHECK(first_closing_root(2.0, 1.0, -1.0, 10.0, tol) == Approx(2.0).epsilon(1e-15));  // roots -1, 2
  CHECK(first_closing_root(2.0, 3.0, 1.0, 10.0, tol) == inf);                          // roots -1, -2
  CHECK(first_closing_root(1.0, 0.0, 1.0, 10.0, tol) == inf);                          // no real root
  // Grazing: a double root (tangency) is not a collision.
  CHECK(first_closing_root(1.0, -2.0, 1.0, 10.0, tol) == inf);
  // tau_max: inclusive, and negative means no window.
  CHECK(first_closing_root(1.0, -1.0, 0.0, 1.0, tol) == 1.0);
  CHECK(first_closing_root(1.0, -1.0, 0.0, std::nextafter(1.0, 0.0), tol) == inf);
  CHECK(first_closing_root(1.0, -1.0, 0.0, -1.0, tol) == inf);
  CHECK(first_closing_root(0.0, -1.0, 0.0, -1.0, tol) == inf);
  CHECK(first_closing_root(1.0, -1.0, 0.0, inf, tol) == 1.0);
  // No cancellation: a tiny root next to a large one keeps full relative accuracy.
  {
    const double c0 = 1e-10, c1 = -1e3, c2 = 1e-3;
    const long double disc = (long double)c1 * c1 - 4.0L * c2 * c0;
    const long double exact = 2.0L * c0 / (-(long double)c1 + std::sqrt(disc));  // the small root, stably
    const double tau = first_closing_root(c0, c1, c2, 1e9, 0.0);
    CHECK(std::abs(tau - (double)exact) <= 4 * eps * (double)exact);
  }
  {  // nearly flat parabola: c2 tiny, the root is ~ -c0/c1
    const double tau = first_closing_root(1.0, -1.0, 1e-20, 10.0, tol);
    CHECK(tau == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("lid contacts agree with a brute-force scan", "[flight]") {
  Draw draw(20261213);
  Tally tally;
  for (int i = 0; i < 40000; ++i) {
    const double radius = draw.chance(0.7) ? 0.001 : draw.uniform(0.0003, 0.005);
    const double tol = contact_tolerance(2 * radius);
    const double g = draw.gravity(), z_lid = draw.uniform(0.01, 0.08);
    const double t0 = draw.start_time(0.05), window = draw.uniform(0, 0.1);
    std::vector<double> hints;
    Grazing grazing;
    Flight f{t0, 0, 0, g};
    if (g > 0 && draw.chance(0.25)) {
      // Apex at t*, a signed distance delta below (> 0) or above (< 0, a narrow dip) the contact height.
      grazing.on = true;
      grazing.t_star = t0 + draw.uniform(0, window);
      grazing.depth = (draw.chance(0.5) ? 1 : -1) * draw.log_uniform(1e-15, 1e-5);
      const double dt = grazing.t_star - t0;
      f.v = g * dt;
      f.z = z_lid - radius - grazing.depth - 0.5 * g * dt * dt;
      hints.push_back(grazing.t_star);
    } else {
      f.z = z_lid - radius - draw.start_gap(tol);
      f.v = -draw.relative_speed();
    }
    const LidGap G{f, radius, z_lid};
    compare(G, t0, t0 + window, 0.0, 0.0, grazing, hints, tally, scan_steps);
  }
  INFO("cases " << tally.cases << ", both " << tally.both << ", now " << tally.now << ", neither " << tally.neither
                << ", solver earlier " << tally.solver_earlier << ", grazing contacts " << tally.grazing_contacts
                << ", ambiguous " << tally.ambiguous);
  // The draw must exercise every branch.
  CHECK(tally.both > 5000);
  CHECK(tally.now > 1000);
  CHECK(tally.neither > 5000);
  CHECK(tally.grazing_contacts > 500);
  CHECK(tally.solver_earlier < tally.cases / 100);
}

namespace {

// Piston cases: ordinary starts above the piston, and grazing ones built from a tangency at t* where
// the gap is convex (piston decelerating faster than g), offset by a signed delta.
template <class Piston, class Tangency>
Tally piston_cases(Draw& draw, int count, Tangency convex_time) {
  Tally tally;
  for (int i = 0; i < count; ++i) {
    const double radius = draw.chance(0.7) ? 0.001 : draw.uniform(0.0003, 0.005);
    const double tol = contact_tolerance(2 * radius);
    const double A = draw.chance(0.05) ? 0.0 : draw.uniform(0.002, 0.04), freq = draw.uniform(5, 50);
    const Piston p{A, freq};
    const double tau = p.period(), g = draw.gravity();
    double t0 = draw.start_time(tau);
    const double window = draw.chance(0.05) ? 0.0 : draw.uniform(0, 2.5 * tau);
    std::vector<double> hints;
    Grazing grazing;
    Flight f{t0, 0, 0, g};
    double t_star = 0;
    if (A > 0 && draw.chance(0.3) && convex_time(p, g, t0 + draw.uniform(0, window), t_star)) {
      grazing = {true, t_star, (draw.chance(0.5) ? 1 : -1) * draw.log_uniform(1e-15, 1e-5)};
      const double z_star = p.position(t_star) + radius + grazing.depth, v_star = p.velocity(t_star);
      // Start somewhat before t*, where the disk is still clear of the piston.
      double lead = t_star - t0;
      bool clear = false;
      for (int k = 0; k < 60 && !clear; ++k, lead *= 0.5) {
        f.t = t_star - lead;
        f.v = v_star + g * lead;
        f.z = z_star - f.v * lead - 0.5 * g * lead * lead;
        clear = f.position(f.t) - radius - p.position(f.t) > 0;
      }
      if (clear) {
        t0 = f.t;
        hints.push_back(t_star);
      } else {  // no start clear of the piston before t*: an ordinary case instead
        grazing.on = false;
        f = Flight{t0, p.position(t0) + radius + draw.uniform(0, 0.04), p.velocity(t0) + draw.uniform(-3, 3), g};
      }
    } else {
      f.z = p.position(t0) + radius + draw.start_gap(tol);
      f.v = p.velocity(t0) + draw.relative_speed();
    }
    const PistonGap<Piston> G{f, radius, p};
    INFO(std::setprecision(17) << "A = " << A << ", f = " << freq << ", radius = " << radius << ", grazing " << grazing.on);
    compare(G, t0, t0 + window, 0.5 * A, p.max_speed(), grazing, hints, tally, scan_steps);
  }
  return tally;
}

void check_tally(const Tally& tally) {
  INFO("cases " << tally.cases << ", both " << tally.both << ", now " << tally.now << ", neither " << tally.neither
                << ", solver earlier " << tally.solver_earlier << ", grazing contacts " << tally.grazing_contacts
                << ", ambiguous " << tally.ambiguous);
  CHECK(tally.both > tally.cases / 5);
  CHECK(tally.now > tally.cases / 50);
  CHECK(tally.neither > tally.cases / 50);
  CHECK(tally.grazing_contacts > tally.cases / 100);
  CHECK(tally.solver_earlier < tally.cases / 100);
}

}  // namespace

TEST_CASE("parabolic piston contacts agree with a brute-force scan", "[flight]") {
  Draw draw(7);
  // Convex gap: upper parabola (a_p = -A/t0^2) with A/t0^2 > g. Take the nearest upper-segment time.
  auto convex = [](const ParabolicPiston& p, double g, double t, double& t_star) {
    if (p.max_acceleration() <= g) return false;
    const double s = p.t0(), u = p.reduced(t);
    t_star = (u > s) ? t : t + (2 * s - u);  // the middle of the next upper segment
    return true;
  };
  check_tally(piston_cases<ParabolicPiston>(draw, 30000, convex));
}

TEST_CASE("sine piston contacts agree with a brute-force scan", "[flight]") {
  Draw draw(8);
  // Convex gap where -g - a_p > 0, i.e. sin(w t) > g / amp.
  auto convex = [](const SinePiston& p, double g, double t, double& t_star) {
    const double amp = p.max_acceleration();
    if (amp <= g) return false;
    const double w = p.omega();
    if (std::sin(w * t) > g / amp) {
      t_star = t;
    } else {
      const double k = std::ceil((w * t - 0.5 * std::numbers::pi) / (2 * std::numbers::pi));
      t_star = (0.5 * std::numbers::pi + 2 * std::numbers::pi * k) / w;  // the next top of the piston
    }
    return true;
  };
  check_tally(piston_cases<SinePiston>(draw, 30000, convex));
}

TEST_CASE("piston contact with an unbounded horizon (t_max = inf)", "[flight]") {
  Draw draw(99);
  for (int i = 0; i < 2000; ++i) {
    const double A = draw.uniform(0.002, 0.04), freq = draw.uniform(5, 50), g = draw.chance(0.5) ? 9.8 : 0.0;
    const PistonMotion p = draw.chance(0.5) ? PistonMotion{ParabolicPiston{A, freq}} : PistonMotion{SinePiston{A, freq}};
    const double t0 = draw.uniform(0, 1), radius = 0.001;
    const Flight f{t0, piston_position(p, t0) + radius + draw.uniform(0, 0.05),
                   piston_velocity(p, t0) + draw.uniform(-3, 3), g};
    INFO("g = " << g << ", z = " << f.z << ", v = " << f.v);
    const double t_inf = next_piston_contact(f, radius, p, no_contact);
    const double t_far = next_piston_contact(f, radius, p, t0 + 1000 * piston_period(p));
    CHECK(t_inf == t_far);
    if (g > 0) CHECK(std::isfinite(t_inf));  // under gravity every flight comes down
    if (g == 0 && f.v > piston_max_speed(p)) CHECK(t_inf == no_contact);
  }
}

TEST_CASE("touching conventions: approaching -> now, receding -> not now, round-off overlap", "[flight]") {
  const double r = 0.001, z_lid = 0.05, g = 9.8;
  SECTION("lid") {
    for (double overlap : {0.0, 1e-16, -1e-16, 0.5 * contact_tolerance(2 * r)}) {
      INFO("overlap " << overlap);
      const double z = z_lid - r + overlap;
      CHECK(next_lid_contact(Flight{1.0, z, 0.5, g}, r, z_lid, 2.0) == 1.0);   // moving up into the lid
      CHECK(next_lid_contact(Flight{1.0, z, -0.5, g}, r, z_lid, 2.0) == no_contact);  // leaving it
      CHECK(next_lid_contact(Flight{1.0, z, -0.5, 0.0}, r, z_lid, 2.0) == no_contact);
      CHECK(next_lid_contact(Flight{1.0, z, 0.0, g}, r, z_lid, 2.0) == no_contact);  // apex at the lid
    }
    // A straight flight up meets the lid once, at gap / speed.
    CHECK(next_lid_contact(Flight{0.0, z_lid - r - 0.01, 1.0, 0.0}, r, z_lid, 1.0) == Approx(0.01).epsilon(1e-13));
  }
  SECTION("pistons") {
    const ParabolicPiston para{0.025, 20};
    const SinePiston sine{0.025, 20};
    for (const PistonMotion& p : {PistonMotion{para}, PistonMotion{sine}}) {
      for (double t0 : {0.0123, 0.031, 1.7777}) {
        for (double overlap : {0.0, 1e-16, -1e-16}) {
          INFO("t0 = " << t0 << ", overlap " << overlap);
          const double z = piston_position(p, t0) + r - overlap, vp = piston_velocity(p, t0);
          CHECK(next_piston_contact(Flight{t0, z, vp - 0.3, g}, r, p, t0 + 0.2) == t0);
          const double later = next_piston_contact(Flight{t0, z, vp + 0.3, g}, r, p, t0 + 0.5);
          CHECK(later > t0 + 1e-3);  // it leaves, then comes down again under gravity
          CHECK(std::isfinite(later));
        }
      }
    }
  }
}
