#include "core/model/flight.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace vgas {

double first_closing_root(double c0, double c1, double c2, double tau_max, double tol) {
  if (tau_max < 0) return no_contact;
  if (c0 <= tol) {
    if (c1 < 0 || (c1 == 0 && c2 < 0)) return 0.0;  // touching (or overlapping) and closing: now
    if (c0 < -tol) {
      // Overlapping and opening: it will separate; next closing root lies beyond the far root.
    }
    // Touching and opening: the closing root is the other root of c2 tau^2 + c1 tau (+ c0).
    if (c2 >= 0) return no_contact;  // opening forever
    // Roots of c2 t^2 + c1 t + c0 with c2 < 0: the larger root is where the gap closes again.
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    // No real root: the gap peaks below zero, so it never opens (an overlap by round-off, pulled
    // back in). The contact is where it stops receding (the peak, touching and at relative rest,
    // then approaching): without it the disk would tunnel into the wall.
    if (disc < 0) {
      const double tau_peak = -c1 / (2.0 * c2);
      return tau_peak <= tau_max ? tau_peak : no_contact;
    }
    const double sq = std::sqrt(disc);
    // q has the sign of c1 (>= 0 here), so no cancellation.
    const double q = -0.5 * (c1 + sq);
    double r1 = q / c2;             // positive (q < 0, c2 < 0) : the far root
    double r2 = q != 0 ? c0 / q : 0;  // the near root (~0)
    const double tau = std::max(r1, r2);
    return (tau >= 0 && tau <= tau_max) ? tau : no_contact;
  }
  // Gap open: the first root of s closing from above.
  if (c2 == 0) {
    if (c1 >= 0) return no_contact;
    const double tau = -c0 / c1;
    return tau <= tau_max ? tau : no_contact;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0) return no_contact;  // never touches (c2 > 0, parabola above zero)
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (c1 + (c1 >= 0 ? sq : -sq));
  double r1 = q / c2;
  double r2 = q != 0 ? c0 / q : no_contact;
  if (r1 > r2) std::swap(r1, r2);
  // With s(0) > 0 the first non-negative root is where the gap closes (s goes from + to -), unless
  // it is a double root (grazing): tangency is not a collision.
  for (double r : {r1, r2}) {
    if (r >= 0) {
      const double slope = c1 + 2.0 * c2 * r;
      if (slope < 0) return r <= tau_max ? r : no_contact;
      if (slope >= 0) return no_contact;  // grazing touch without penetration
    }
  }
  return no_contact;
}

double next_lid_contact(const Flight& f, double radius, double z_lid, double t_max) {
  // gap = z_lid - radius - z(tau)
  const double c0 = z_lid - radius - f.z;
  const double c1 = -f.v;
  const double c2 = 0.5 * f.g;
  const double tau = first_closing_root(c0, c1, c2, t_max - f.t, contact_tolerance(2 * radius));
  return tau == no_contact ? no_contact : f.t + tau;
}

namespace {
// The search for a piston contact can stop once the flight has come down to the piston's lowest
// surface (z_p >= -A/2, so it has met the piston by then), or, without gravity, once it has risen out
// of the piston's reach; a period of margin. Bounds the segment loops when t_max is +infinity.
// Returns false when no contact is possible at all (above the reach and never descending).
bool cap_piston_horizon(const Flight& f, double radius, double stroke, double period, double& t_max) {
  const double half = 0.5 * stroke;
  const double above_lowest = f.z - radius + half;
  double tau = 0;
  if (f.g > 0) {
    const double disc = f.v * f.v + 2.0 * f.g * above_lowest;
    if (disc > 0) tau = (f.v + std::sqrt(disc)) / f.g;
  } else if (f.v < 0) {
    tau = std::max(above_lowest, 0.0) / -f.v;
  } else {
    if (f.z - radius > half) return false;
    if (f.v > 0) tau = (half - (f.z - radius)) / f.v;
  }
  t_max = std::min(t_max, f.t + std::max(tau, 0.0) + period);
  return true;
}
}  // namespace

double next_piston_contact(const Flight& f, double radius, const ParabolicPiston& p, double t_max) {
  if (!cap_piston_horizon(f, radius, p.stroke, p.period(), t_max)) return no_contact;
  const double tol = contact_tolerance(2 * radius);
  const double s = p.t0();
  // Segment k spans [(2k-1) t0, (2k+1) t0]; the acceleration is +A/t0^2 for even k, -A/t0^2 for odd k.
  // Integer segment indices keep the loop free of round-off at the switches.
  auto k = static_cast<long long>(std::floor((f.t + s) / (2.0 * s)));
  double ta = f.t;
  while (ta <= t_max) {
    const double tb = std::min((2.0 * static_cast<double>(k) + 1.0) * s, t_max);
    if (tb >= ta) {  // a zero-length window still sees a contact "now"
      const double ap = (k % 2 == 0 ? 1.0 : -1.0) * p.stroke / (s * s);
      const double c0 = f.position(ta) - radius - p.position(ta);
      const double c1 = f.velocity(ta) - p.velocity(ta);
      const double c2 = 0.5 * (-f.g - ap);
      const double tau = first_closing_root(c0, c1, c2, tb - ta, tol);
      if (tau != no_contact) return ta + tau;
    }
    if (tb >= t_max) break;
    ta = tb;
    ++k;
  }
  return no_contact;
}

namespace {
struct SineGap {
  const Flight* f;
  const SinePiston* p;
  double radius;
  double gap(double t) const { return f->position(t) - radius - p->position(t); }
  double rate(double t) const { return f->velocity(t) - p->velocity(t); }
  double curvature(double t) const { return -f->g - p->acceleration(t); }
};

double brent(double (*fn)(double, void*), void* params, double lo, double hi) {
  gsl_function F{fn, params};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  gsl_root_fsolver_set(s, &F, lo, hi);
  double root = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s);
    root = gsl_root_fsolver_root(s);
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (gsl_root_test_interval(a, b, 0.0, 4e-16) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  gsl_set_error_handler(old);
  return root;
}
}  // namespace

double next_piston_contact(const Flight& f, double radius, const SinePiston& p, double t_max) {
  if (!cap_piston_horizon(f, radius, p.stroke, p.period(), t_max)) return no_contact;
  const double tol = contact_tolerance(2 * radius);
  SineGap sg{&f, &p, radius};
  const double g0 = sg.gap(f.t), r0 = sg.rate(f.t);
  // Touching and approaching (or at relative rest and accelerating into the piston): now.
  const double k0 = sg.curvature(f.t);
  const bool closing_now = r0 < 0 || (r0 == 0 && k0 < 0);
  if (g0 <= tol && closing_now) return f.t;
  // Receding so slowly that the gap peaks below zero (first_closing_root's disc < 0): the contact is
  // at the peak, where it starts approaching.
  if (g0 <= tol && r0 > 0 && k0 < 0 && g0 + r0 * r0 / (-2.0 * k0) < 0) {
    const double t_peak = f.t + r0 / -k0;
    return t_peak <= t_max ? t_peak : no_contact;
  }
  if (p.stroke == 0) {
    const double tau = first_closing_root(g0, r0, -0.5 * f.g, t_max - f.t, tol);
    return tau == no_contact ? no_contact : f.t + tau;
  }
  // Sub-intervals where the gap is monotone: split at the zeros of the curvature (sin(wt) =
  // -g / (A w^2 / 2): at most two a period, found in closed form) and, between them, at the single
  // zero of the (then monotone) rate. On each monotone piece the gap has at most one root.
  const double w = p.omega();
  const double amp = 0.5 * p.stroke * w * w;
  std::vector<double> cuts;
  const double step = 0.25 * p.period();  // quarter periods also bound each search
  for (double t = f.t + step; t < t_max; t += step) cuts.push_back(t);
  if (f.g < amp) {
    // curvature = -g - a_p = -g + amp sin(w t) vanishes at sin(w t) = g / amp: w t = phi, pi - phi (mod 2 pi)
    const double phi = std::asin(f.g / amp);
    const double two_pi = 2.0 * std::numbers::pi;
    for (double base : {phi, std::numbers::pi - phi}) {
      double k = std::ceil((w * f.t - base) / two_pi);
      for (double t = (base + k * two_pi) / w; t < t_max; t += p.period())
        if (t > f.t) cuts.push_back(t);
    }
  }
  cuts.push_back(t_max);
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> pieces{f.t};
  auto rate_fn = [](double t, void* q) { return static_cast<SineGap*>(q)->rate(t); };
  auto gap_fn = [](double t, void* q) { return static_cast<SineGap*>(q)->gap(t); };
  double a = f.t;
  for (double b : cuts) {
    if (b <= a) continue;
    const double ra = sg.rate(a), rb = sg.rate(b);
    if ((ra < 0) != (rb < 0)) pieces.push_back(brent(rate_fn, &sg, a, b));
    pieces.push_back(b);
    a = b;
    if (b >= t_max) break;
  }
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    const double lo = pieces[i], hi = pieces[i + 1];
    const double glo = sg.gap(lo), ghi = sg.gap(hi);
    if (i == 0 && glo <= tol) continue;  // touching and receding (closing was handled above)
    // Still touching where a closing piece starts (a gap that opened by less than round-off, e.g.
    // touching and receding very slowly against the curvature): touching and approaching, now.
    if (glo <= tol) {
      if (ghi < glo) return lo;
      continue;
    }
    if (ghi <= 0) return brent(gap_fn, &sg, lo, hi);
  }
  return no_contact;
}

double next_piston_contact(const Flight& f, double radius, const PistonMotion& p, double t_max) {
  return std::visit([&](const auto& w) { return next_piston_contact(f, radius, w, t_max); }, p);
}

}  // namespace vgas
