#include "compare/paper_claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/restitution.hpp"

namespace vgas::compare {
namespace {

std::string pm(const Estimate& e) { return fmt::format("{:.4g} ± {:.2g}", e.value, e.stderr_); }

// P(n) at frequency f for one level: (n, P) sorted by n.
std::vector<std::pair<double, Estimate>> pressure_curve(const ScanData& s, const std::string& level, double f) {
  std::vector<std::pair<double, Estimate>> out;
  for (auto& [k, r] : s.points)
    if (r.level == level && std::abs(r.scene.piston.frequency - f) < 1e-9 && r.get("P").known())
      out.push_back({r.scene.grains.layers, r.get("P")});
  std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.first < b.first; });
  return out;
}

std::vector<double> frequencies(const ScanData& s, const std::string& level) {
  std::vector<double> f;
  for (auto& [k, r] : s.points)
    if (r.level == level) f.push_back(r.scene.piston.frequency);
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end()), f.end());
  return f;
}

const ExponentFit* find_fit(const ScanData& s, const std::string& level, double n, const std::string& obs) {
  for (auto& f : s.fits)
    if (f.level == level && std::abs(f.layers - n) < 1e-9 && f.observable == obs) return &f;
  return nullptr;
}

std::vector<double> fitted_layers(const ScanData& s, const std::string& level) {
  std::vector<double> n;
  for (auto& f : s.fits)
    if (f.level == level) n.push_back(f.layers);
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

std::string curve_text(const std::vector<std::pair<double, Estimate>>& c) {
  std::string s;
  for (auto& [n, p] : c) s += fmt::format("{}n={:g}: {:.3g}", s.empty() ? "" : ", ", n, p.value);
  return s;
}

double argmax_n(const std::vector<std::pair<double, Estimate>>& c) {
  return std::max_element(c.begin(), c.end(), [](auto& a, auto& b) { return a.second.value < b.second.value; })->first;
}

// The paper's resonance in Fig. 2b sets in at n >= 4 (Sec. 3.1).
constexpr double resonance_layers = 4;

// Whether P(n) rises again among the beds with n >= from: some thicker bed above a thinner one by
// more than 3 combined standard errors.
bool rises_again(const std::vector<std::pair<double, Estimate>>& c, double from) {
  for (std::size_t a = 0; a < c.size(); ++a)
    for (std::size_t b = a + 1; b < c.size(); ++b) {
      if (c[a].first < from) continue;
      const Estimate &lo = c[a].second, &hi = c[b].second;
      const double sa = std::isfinite(lo.stderr_) ? lo.stderr_ : 0, sb = std::isfinite(hi.stderr_) ? hi.stderr_ : 0;
      if (hi.value > lo.value + 3 * std::hypot(sa, sb)) return true;
    }
  return false;
}

}  // namespace

std::string verdict_text(Verdict v) {
  switch (v) {
    case Verdict::agrees: return "agrees";
    case Verdict::disagrees: return "DISAGREES";
    default: return "not measured";
  }
}

std::vector<Claim> evaluate_claims(const std::map<std::string, ScanData>& scans, const std::vector<std::string>& levels) {
  std::vector<Claim> claims;
  {
    const VelocityDependentRestitution r{0.95, 0.3};
    const double r1 = r(1.0), below = r(0.3 * (1 - 1e-12)), above = r(0.3 * (1 + 1e-12));
    claims.push_back({"1", "-", "r(v) is continuous at v0 = 0.3 m/s and r(1 m/s) ≈ 0.7",
                      fmt::format("r(1 m/s) = {:.4f}; jump at v0 = {:.1e}", r1, std::abs(above - below)),
                      std::abs(r1 - 0.7) < 0.01 && std::abs(above - below) < 1e-9 ? Verdict::agrees : Verdict::disagrees});
  }
  auto scan = [&](const std::string& id) -> const ScanData* {
    auto it = scans.find(id);
    return it == scans.end() ? nullptr : &it->second;
  };
  for (const std::string& level : levels) {
    // Fig. 2b: a maximum of P(n) near n ~ 1 at fixed f, among the beds below the resonance the
    // paper reports "for n >= 4 and certain frequencies" (Sec. 3.1); and that resonance.
    if (auto s = scan("gravity_rv")) {
      std::vector<double> rising;
      int thick_curves = 0;
      for (double f : frequencies(*s, level)) {
        const auto all = pressure_curve(*s, level, f);
        std::vector<std::pair<double, Estimate>> c;
        for (const auto& point : all)
          if (point.first < resonance_layers) c.push_back(point);
        if (c.size() >= 3) {
          const double nmax = argmax_n(c);
          const bool interior = nmax > c.front().first && nmax < c.back().first;
          claims.push_back({"2b", level,
                            fmt::format("r(v), gravity, f = {:g} Hz: P(n) passes through a maximum near n ≈ 1 (n < {:g})", f,
                                        resonance_layers),
                            fmt::format("P (N/m): {}; maximum at n = {:g}", curve_text(all), nmax),
                            interior && nmax <= 2 ? Verdict::agrees : Verdict::disagrees});
        }
        if (rises_again(all, resonance_layers)) rising.push_back(f);
        if (std::count_if(all.begin(), all.end(), [](auto& p) { return p.first >= resonance_layers; }) >= 2) ++thick_curves;
      }
      if (thick_curves > 0) {
        std::string list;
        for (double f : rising) list += fmt::format("{}{:g}", list.empty() ? "" : ", ", f);
        const int count = static_cast<int>(rising.size());
        claims.push_back({"2b", level,
                          fmt::format("r(v), gravity: for n ≥ {:g} and certain frequencies (not all) a resonance appears: "
                                      "P(n) rises again with n",
                                      resonance_layers),
                          fmt::format("P rises by more than 3 standard errors between two beds with n ≥ {:g} at {} of {} "
                                      "frequencies{}{}",
                                      resonance_layers, count, thick_curves, count > 0 ? ": f (Hz) = " : "", list),
                          count > 0 && count < thick_curves ? Verdict::agrees : Verdict::disagrees});
      }
    }
    // Fig. 2c: r = 0.95 qualitatively different (no maximum near n = 1).
    if (auto s = scan("gravity_r095")) {
      for (double f : frequencies(*s, level)) {
        auto c = pressure_curve(*s, level, f);
        if (c.size() < 3) continue;
        const double nmax = argmax_n(c);
        claims.push_back({"2c", level, fmt::format("r = 0.95, gravity, f = {:g} Hz: no maximum near n ≈ 1 (P keeps rising)", f),
                          fmt::format("P (N/m): {}; maximum at n = {:g}", curve_text(c), nmax),
                          nmax > 2 ? Verdict::agrees : Verdict::disagrees});
      }
    }
    // Fig. 2d: r = 0.7: P decreases for large n.
    if (auto s = scan("gravity_r070")) {
      for (double f : frequencies(*s, level)) {
        auto c = pressure_curve(*s, level, f);
        if (c.size() < 3) continue;
        const auto& last = c.back().second;
        const double top = std::max_element(c.begin(), c.end(), [](auto& a, auto& b) { return a.second.value < b.second.value; })->second.value;
        claims.push_back({"2d", level, fmt::format("r = 0.7, gravity, f = {:g} Hz: P decreases for large n", f),
                          fmt::format("P (N/m): {}", curve_text(c)),
                          last.value < top - 2 * (std::isfinite(last.stderr_) ? last.stderr_ : 0) ? Verdict::agrees
                                                                                                : Verdict::disagrees});
      }
    }
    // Fig. 4a: classical scaling at every n.
    if (auto s = scan("nogravity_r095")) {
      const std::vector<std::pair<std::string, double>> expect{{"P", 2}, {"T_total", 2}, {"N_c", 1}, {"dI", 1}};
      for (double n : fitted_layers(*s, level)) {
        std::string text;
        bool ok = true, any = false;
        for (auto& [obs, theta] : expect) {
          const ExponentFit* f = find_fit(*s, level, n, obs);
          if (!f) continue;
          any = true;
          const double tol = std::max(3 * f->fit.theta_stderr, 0.02);
          ok &= std::abs(f->fit.theta - theta) <= tol;
          text += fmt::format("{}θ_{} = {:.3f} ± {:.3f}", text.empty() ? "" : ", ", obs, f->fit.theta, f->fit.theta_stderr);
        }
        if (any)
          claims.push_back({"4a", level, fmt::format("g = 0, r = 0.95, n = {:g}: θ_P = 2, θ_T = 2, θ_Nc = 1, θ_ΔI = 1 (within 3 standard errors)", n),
                            text, ok ? Verdict::agrees : Verdict::disagrees});
      }
    }
    // Fig. 4b: g = 0, r(v): θ_P ≈ 3/2 at n = 1, θ_P, θ_T ≈ 1 for n > 2, decreasing with n.
    if (auto s = scan("nogravity_rv")) {
      const auto ns = fitted_layers(*s, level);
      if (const ExponentFit* f = find_fit(*s, level, 1, "P"))
        claims.push_back({"4b", level, "g = 0, r(v), n = 1: θ_P ≈ 3/2 (the low-gravity experiment)",
                          fmt::format("θ_P = {:.3f} ± {:.3f}", f->fit.theta, f->fit.theta_stderr),
                          std::abs(f->fit.theta - 1.5) <= std::max(0.2, 3 * f->fit.theta_stderr) ? Verdict::agrees : Verdict::disagrees});
      for (double n : ns) {
        if (n <= 2) continue;
        const ExponentFit* p = find_fit(*s, level, n, "P");
        const ExponentFit* t = find_fit(*s, level, n, "T_total");
        if (!p || !t) continue;
        const bool ok = std::abs(p->fit.theta - 1) <= std::max(0.3, 3 * p->fit.theta_stderr) &&
                        std::abs(t->fit.theta - 1) <= std::max(0.3, 3 * t->fit.theta_stderr);
        claims.push_back({"4b", level, fmt::format("g = 0, r(v), n = {:g} > 2: θ_P ≈ θ_T ≈ 1", n),
                          fmt::format("θ_P = {:.3f} ± {:.3f}, θ_T = {:.3f} ± {:.3f}", p->fit.theta, p->fit.theta_stderr,
                                      t->fit.theta, t->fit.theta_stderr),
                          ok ? Verdict::agrees : Verdict::disagrees});
      }
    }
    // Fig. 4c and 4d: with gravity the exponents become functions of n (a departure from the
    // classical 2, 2, 1, 1), much more so with r(v) (4d) than with constant r (4c).
    auto largest_departure = [&](const ScanData& s, double& sigmas) {
      const std::vector<std::pair<std::string, double>> classical{{"P", 2}, {"T_total", 2}, {"N_c", 1}, {"dI", 1}};
      double worst = 0;
      sigmas = 0;
      for (double n : fitted_layers(s, level))
        for (auto& [obs, theta] : classical)
          if (const ExponentFit* f = find_fit(s, level, n, obs)) {
            const double dev = std::abs(f->fit.theta - theta);
            if (dev > worst) worst = dev, sigmas = dev / std::max(f->fit.theta_stderr, 1e-12);
          }
      return worst;
    };
    {
      const ScanData* c = scan("gravity_r095");
      const ScanData* d = scan("gravity_rv");
      double sc = 0, sd = 0;
      if (c && !fitted_layers(*c, level).empty()) {
        const double dc = largest_departure(*c, sc);
        claims.push_back({"4c", level, "gravity, r = 0.95: the exponents become functions of n (depart from 2, 2, 1, 1 beyond 3 standard errors)",
                          fmt::format("largest |θ − classical| = {:.3f} ({:.1f} standard errors)", dc, sc),
                          sc > 3 ? Verdict::agrees : Verdict::disagrees});
        if (d && !fitted_layers(*d, level).empty()) {
          const double dd = largest_departure(*d, sd);
          claims.push_back({"4d", level, "the departure from the classical scaling is much larger with r(v) (4d) than with r = 0.95 (4c)",
                            fmt::format("largest |θ − classical|: r(v) {:.3f}, r = 0.95 {:.3f}", dd, dc),
                            dd > 2 * dc ? Verdict::agrees : Verdict::disagrees});
        }
      }
    }
    for (auto [id, fig] : {std::pair{"gravity_rv", "4d"}}) {
      const ScanData* s = scan(id);
      if (!s) continue;
      const auto ns = fitted_layers(*s, level);
      if (ns.size() < 2) continue;
      const ExponentFit* lo = find_fit(*s, level, ns.front(), "P");
      const ExponentFit* hi = find_fit(*s, level, ns.back(), "P");
      if (lo && hi) {
        const bool dec = lo->fit.theta - hi->fit.theta > 2 * std::hypot(lo->fit.theta_stderr, hi->fit.theta_stderr);
        claims.push_back({fig, level, "gravity, r(v): θ_P decreases strongly with n (as in the experiment, Fig. 5)",
                          fmt::format("θ_P(n = {:g}) = {:.3f} ± {:.3f}, θ_P(n = {:g}) = {:.3f} ± {:.3f}", ns.front(), lo->fit.theta,
                                      lo->fit.theta_stderr, ns.back(), hi->fit.theta, hi->fit.theta_stderr),
                          dec ? Verdict::agrees : Verdict::disagrees});
      }
      if (std::string(fig) == "4d") {
        std::string text;
        bool broken = false;
        for (double n : ns) {
          if (n < 3) continue;
          for (auto& obs : {"P", "T_total", "N_c", "dI"})
            if (const ExponentFit* f = find_fit(*s, level, n, obs)) {
              text += fmt::format("{}n={:g} {} max|Δln| = {:.2f}", text.empty() ? "" : "; ", n, obs, f->fit.max_log_residual);
              broken |= !f->fit.is_power_law;
            }
        }
        if (!text.empty())
          claims.push_back({"4d", level, "gravity, r(v), n ≥ 3: no simple power law (|ln X_obs − ln X_fit| ≥ 0.25 somewhere)", text,
                            broken ? Verdict::agrees : Verdict::disagrees});
      }
    }
    // Fig. 3: r(v) spread horizontally; r = 0.7 tight cluster pressed against the lid.
    {
      const ScanData* a = scan("fig3a");
      const ScanData* b = scan("fig3b");
      auto contrast = [&](const ScanData* s) -> Estimate {
        if (s)
          for (auto& [k, r] : s->points)
            if (r.level == level && r.get("clustering_contrast").known()) return r.get("clustering_contrast");
        return Estimate{};
      };
      const Estimate ca = contrast(a), cb = contrast(b);
      if (ca.known() && cb.known())
        claims.push_back({"3", level, "n = 3, f = 30 Hz: r(v) spreads the disks horizontally, r = 0.7 forms a tight cluster",
                          fmt::format("clustering contrast (1 = uniform random): r(v) {}, r = 0.7 {}", pm(ca), pm(cb)),
                          cb.value > 2 * ca.value && ca.value < 3 ? Verdict::agrees : Verdict::disagrees});
    }
    // Sec. 3.3 checks (particle level).
    {
      std::vector<std::pair<std::string, std::vector<std::pair<double, Estimate>>>> gaps;
      for (const char* g : {"0.005", "0.015", "0.05"})
        if (auto s = scan(std::string("check_gap_") + g)) {
          auto c = pressure_curve(*s, level, 20);
          if (c.size() >= 3) gaps.push_back({g, c});
        }
      if (gaps.size() == 3) {
        std::string text;
        for (auto& [g, c] : gaps)
          text += fmt::format("{}h−h0 = {} m: max P = {:.3g} at n = {:g}", text.empty() ? "" : "; ", g,
                              std::max_element(c.begin(), c.end(), [](auto& x, auto& y) { return x.second.value < y.second.value; })->second.value,
                              argmax_n(c));
        auto peak = [](auto& c) {
          return std::max_element(c.begin(), c.end(), [](auto& x, auto& y) { return x.second.value < y.second.value; })->second.value;
        };
        const bool ok = peak(gaps[2].second) < peak(gaps[1].second) && argmax_n(gaps[2].second) <= argmax_n(gaps[1].second);
        claims.push_back({"checks", level, "r(v), f = 20 Hz: a larger h − h0 lowers the maximum of P(n) and shifts it to smaller n",
                          text, ok ? Verdict::agrees : Verdict::disagrees});
      }
      std::map<std::string, std::vector<std::pair<double, Estimate>>> rt;
      for (const char* t : {"-1", "-0.9", "0", "0.9"})
        if (auto s = scan(std::string("check_rt_") + t)) rt[t] = pressure_curve(*s, level, 20);
      if (rt.size() == 4 && !rt["-1"].empty()) {
        auto rel = [&](const std::string& t) {
          double worst = 0;
          for (std::size_t i = 0; i < rt[t].size() && i < rt["-1"].size(); ++i)
            worst = std::max(worst, std::abs(rt[t][i].second.value / rt["-1"][i].second.value - 1));
          return worst;
        };
        const double near_smooth = rel("-0.9"), near_rough = rel("0.9"), rough0 = rel("0");
        claims.push_back({"checks", level, "r = 0.95: rotation with |r_t| near 1 leaves P(n) almost unchanged; r_t = 0 changes it most",
                          fmt::format("max relative change of P(n) against smooth disks: r_t = -0.9: {:.1f}%, r_t = 0.9: {:.1f}%, "
                                      "r_t = 0: {:.1f}%", 100 * near_smooth, 100 * near_rough, 100 * rough0),
                          near_smooth < rough0 && near_rough < rough0 ? Verdict::agrees : Verdict::disagrees});
      }
      std::vector<std::pair<std::string, std::vector<std::pair<double, Estimate>>>> widths;
      for (const char* w : {"0.1", "0.2", "0.4"})
        if (auto s = scan(std::string("check_width_") + w)) widths.push_back({w, pressure_curve(*s, level, 20)});
      if (widths.size() == 3 && widths[1].second.size() == 2) {
        std::string text;
        double worst = 0;
        for (auto& [w, c] : widths)
          for (std::size_t i = 0; i < c.size(); ++i) {
            text += fmt::format("{}L = {} m, n = {:g}: P = {}", text.empty() ? "" : "; ", w, c[i].first, pm(c[i].second));
            worst = std::max(worst, std::abs(c[i].second.value / widths[1].second[i].second.value - 1));
          }
        claims.push_back({"checks", level, "L = 10, 20, 40 cm: results do not depend significantly on L",
                          text + fmt::format(" (max relative change {:.1f}%)", 100 * worst),
                          worst < 0.15 ? Verdict::agrees : Verdict::disagrees});
      }
      const ScanData* f20 = scan("check_f20");
      const ScanData* f200 = scan("check_f200_A2.5mm");
      if (f20 && f200) {
        auto a = pressure_curve(*f20, level, 20), b = pressure_curve(*f200, level, 200);
        if (a.size() == b.size() && !a.empty()) {
          std::string text;
          double worst = 0;
          for (std::size_t i = 0; i < a.size(); ++i) {
            const double ratio = b[i].second.value / a[i].second.value;
            worst = std::max(worst, std::abs(ratio - 1));
            text += fmt::format("{}n = {:g}: P(200 Hz, 2.5 mm) / P(20 Hz, 25 mm) = {:.3f}", text.empty() ? "" : "; ", a[i].first, ratio);
          }
          claims.push_back({"checks", level, "f × 10 with A / 10 (same V, Γ × 10): P changes by only about 20%", text,
                            worst < 0.4 ? Verdict::agrees : Verdict::disagrees});
        }
      }
    }
    // Momentum balance over every point of every scan with gravity.
    {
      int count = 0, bad = 0;
      double worst = 0;
      for (auto& [id, s] : scans)
        for (auto& [k, r] : s.points) {
          if (r.level != level || !r.complete) continue;
          const Estimate P = r.get("P"), F = r.get("piston_force");
          if (!P.known() || !F.known()) continue;
          const double weight = r.scene.disk_count() * r.scene.grains.mass * r.scene.gravity_g() / r.scene.box.width;
          const double diff = F.value - P.value - weight;
          const double err = std::hypot(P.stderr_, F.stderr_);
          ++count;
          worst = std::max(worst, std::abs(diff) / (P.value + weight));
          if (std::abs(diff) > 4 * err && std::abs(diff) > 1e-9 * (P.value + weight)) ++bad;
        }
      if (count)
        claims.push_back({"balance", level, "the mean force on the piston equals P + N m g / L (momentum balance)",
                          fmt::format("{} points: {} outside 4 standard errors; largest relative difference {:.2g}", count, bad, worst),
                          bad == 0 ? Verdict::agrees : Verdict::disagrees});
    }
  }
  return claims;
}

}  // namespace vgas::compare
