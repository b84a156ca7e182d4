// Fig. 4 (the exponents θ(n) of T, N_c, ΔI and P against V), Fig. 5 (the experiment's limits) and
// the abstract's "all decrease continuously with n". Every claim that reads an exponent reads only
// fits that pass the paper's 0.25 rule, as the paper plots no other (docs/paper.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compare/claim_statistics.hpp"
#include "compare/paper_claims.hpp"
#include "compare/paper_curves.hpp"

namespace vgas::compare {
namespace {

const std::vector<std::pair<std::string, double>>& classical() {
  static const std::vector<std::pair<std::string, double>> c{{"P", 2}, {"T_total", 2}, {"N_c", 1}, {"dI", 1}};
  return c;
}


std::string theta_text(const ExponentFit& f) { return fmt::format("{:.3f} ± {:.3f}", f.fit.theta, f.fit.theta_stderr); }

ClaimSpec classical_4a() {
  ClaimSpec c;
  c.id = "4a.classical";
  c.figure = "4a";
  c.paper = "g = 0, r = 0.95: the classical scaling θ_P = θ_T = 2, θ_Nc = θ_ΔI = 1 at every n";
  c.criterion = "every exponent within max(3 standard errors, 0.02) of its classical value";
  c.scans = {scan_id::nogravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (!s) return rows;
    for (double n : fitted_layers(*s, level)) {
      std::string text;
      bool ok = true, any = false;
      for (auto& [obs, theta] : classical()) {
        const ExponentFit* f = find_power_law_fit(*s, level, n, obs);
        if (!f) continue;
        any = true;
        ok &= std::abs(f->fit.theta - theta) <= std::max(3 * f->fit.theta_stderr, 0.02);
        text += fmt::format("{}θ_{} = {}", text.empty() ? "" : ", ", obs, theta_text(*f));
      }
      if (any)
        rows.push_back(claim_row(fmt::format("g = 0, r = 0.95, n = {:g}: θ_P = 2, θ_T = 2, θ_Nc = 1, θ_ΔI = 1", n), text,
                        ok ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  return c;
}

ClaimSpec three_halves_4b() {
  ClaimSpec c;
  c.id = "4b.three_halves";
  c.figure = "4b";
  c.paper = "g = 0, r(v), n = 1: P ∝ V^{3/2}, as in the low-gravity experiment";
  c.criterion = "|θ_P(n = 1) − 1.5| ≤ max(0.2, 3 standard errors)";
  c.scans = {scan_id::nogravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (const ExponentFit* f = s ? find_power_law_fit(*s, level, 1, obs::pressure) : nullptr)
      rows.push_back(claim_row("g = 0, r(v), n = 1: θ_P ≈ 3/2 (the low-gravity experiment)", "θ_P = " + theta_text(*f),
                      std::abs(f->fit.theta - 1.5) <= std::max(0.2, 3 * f->fit.theta_stderr) ? Verdict::agrees
                                                                                              : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec near_one_4b() {
  ClaimSpec c;
  c.id = "4b.near_one";
  c.figure = "4b";
  c.paper = "g = 0, r(v), n > 2: θ_P and θ_T near 1";
  c.criterion = "|θ − 1| ≤ max(0.3, 3 standard errors) for P and T_total at every n > 2";
  c.scans = {scan_id::nogravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (!s) return rows;
    for (double n : fitted_layers(*s, level)) {
      const ExponentFit* p = find_power_law_fit(*s, level, n, obs::pressure);
      const ExponentFit* t = find_power_law_fit(*s, level, n, "T_total");
      if (n <= 2 || !p || !t) continue;
      auto near = [](const ExponentFit* f) { return std::abs(f->fit.theta - 1) <= std::max(0.3, 3 * f->fit.theta_stderr); };
      rows.push_back(claim_row(fmt::format("g = 0, r(v), n = {:g} > 2: θ_P ≈ θ_T ≈ 1", n),
                      fmt::format("θ_P = {}, θ_T = {}", theta_text(*p), theta_text(*t)),
                      near(p) && near(t) ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

// The hard-disk fluid's densest state: the liquid-hexatic transition at area fraction 0.700
// (Bernard & Krauth, PRL 107, 155704, 2011). Denser layers are solid ("motionless").
constexpr double freezing_area_fraction = 0.70;

// The area fraction of the densest slab one diameter thick of the time-averaged density profile
// (a running mean over the bins that span d, so the bin count does not set it).
double densest_slab_area_fraction(const Result& r) {
  if (r.profiles.empty() || !r.profiles.front().field.count("n")) return std::nan("");
  const ProfileSet& p = r.profiles.front();
  const auto& n = p.field.at("n");
  const double d = r.scene.grains.diameter;
  if (n.empty()) return std::nan("");
  const double dz = p.z.size() >= 2 ? p.z[1] - p.z[0] : d;
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(d / dz)), 1, n.size());
  double best = 0;
  for (std::size_t i = 0; i + k <= n.size(); ++i) {
    double sum = 0;
    for (std::size_t j = i; j < i + k; ++j) sum += n[j];
    best = std::max(best, sum / static_cast<double>(k));
  }
  return best * std::numbers::pi * d * d / 4;
}

ClaimSpec clustered_4b() {
  ClaimSpec c;
  c.id = "4b.clustered_state";
  c.figure = "4b";
  c.paper = "g = 0: only r(v) gives the experiment's motionless clustered state for n > 2; constant r gives only a gas for every n";
  c.criterion = "[judgement: \"motionless clustered\", \"gaseous\"] the densest slab one diameter thick of the time-averaged "
                "profile has area fraction ≥ 0.70 (the hard-disk fluid's limit: solid above) at every r(v) point with n > 2, "
                "and < 0.70 at every r = 0.95 point";
  c.judgement = true;
  c.scans = {scan_id::nogravity_rv, scan_id::nogravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [i, law, want_cluster] : {std::tuple{0, "r(v)", true}, std::tuple{1, "r = 0.95", false}}) {
      const ScanData* s = scans[i];
      if (!s) continue;
      double lo = 1e300, hi = -1;
      int count = 0, ok = 0;
      for (const Result* r : level_points(*s, level)) {
        if (want_cluster && r->scene.grains.layers <= 2) continue;
        const double phi = densest_slab_area_fraction(*r);
        if (!std::isfinite(phi)) continue;
        ++count;
        ok += want_cluster ? phi >= freezing_area_fraction : phi < freezing_area_fraction;
        lo = std::min(lo, phi), hi = std::max(hi, phi);
      }
      if (count == 0) continue;
      rows.push_back(claim_row(
          fmt::format("g = 0, {}: {}", law, want_cluster ? "a motionless clustered state for n > 2" : "a gas at every n"),
          fmt::format("densest one-diameter slab: area fraction {:.3f} … {:.3f} over {} points; {} of them {}", lo, hi, count, ok,
                      want_cluster ? "≥ 0.70" : "< 0.70"),
          ok == count ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["particles"] =
      "the r(v) beds at g = 0 and n > 2 are a dense fluid under the lid (densest one-diameter slab 0.25–0.58 at full "
      "resolution), not a solid one: the model's clustering is weaker than the low-gravity experiment's motionless state";
  // Measured 2026-12-24 (full, three levels): the densest slab 0.25–0.56 (DSMC), 0.23–0.63 (continuum).
  c.likely_cause["dsmc"] = c.likely_cause["particles"];
  c.likely_cause["hydro"] = c.likely_cause["particles"];
  return c;
}

double largest_departure(const ScanData& s, const std::string& level, double& sigmas) {
  double worst = 0;
  sigmas = 0;
  for (double n : fitted_layers(s, level))
    for (auto& [obs, theta] : classical())
      if (const ExponentFit* f = find_power_law_fit(s, level, n, obs)) {
        const double dev = std::abs(f->fit.theta - theta);
        if (dev > worst) worst = dev, sigmas = dev / std::max(f->fit.theta_stderr, 1e-12);
      }
  return worst;
}

// A stated error, never 0 (a deterministic level's fit may state none): weights stay finite.
double usable_error(double e) { return std::isfinite(e) && e > 1e-9 ? e : 1e-9; }

struct Sequence {
  std::vector<double> n, theta, err;
};
// θ(n) of one observable over its power-law fits, in order of n.
Sequence exponent_sequence(const ScanData& s, const std::string& level, const std::string& obs) {
  Sequence q;
  for (double n : power_law_layers(s, level, obs)) {
    const ExponentFit* f = find_power_law_fit(s, level, n, obs);
    q.n.push_back(n), q.theta.push_back(f->fit.theta), q.err.push_back(usable_error(f->fit.theta_stderr));
  }
  return q;
}

ClaimSpec power_law_holds() {
  ClaimSpec c;
  c.id = "4.power_law";
  c.figure = "4";
  c.paper = "log X against log V is always nearly a straight line, except for n > 3 in Fig. 4d; N_c, ΔI, P and T all fit power "
            "laws in V";
  c.criterion = "one row per figure: in 4a, 4b, 4c at every fitted n and in 4d at n < 3, every one of P, T_total, N_c and ΔI "
                "passes the 0.25 rule (|ln X_obs − ln X_fit| < 0.25 at every frequency)";
  c.scans = {scan_id::nogravity_r095, scan_id::nogravity_rv, scan_id::gravity_r095, scan_id::gravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [i, fig, n_below] : {std::tuple{0, "4a", 1e300}, std::tuple{1, "4b", 1e300}, std::tuple{2, "4c", 1e300},
                                   std::tuple{3, "4d", 3.0}}) {
      const ScanData* s = scans[i];
      if (!s) continue;
      int fits = 0;
      std::string failures;
      double worst = 0;
      for (double n : fitted_layers(*s, level)) {
        if (n >= n_below) continue;
        for (auto& [obs, unused] : classical())
          if (const ExponentFit* f = find_fit(*s, level, n, obs)) {
            ++fits;
            worst = std::max(worst, f->fit.max_log_residual);
            if (!f->fit.is_power_law)
              failures += fmt::format("{}n = {:g} {} ({:.2f})", failures.empty() ? "" : ", ", n, obs, f->fit.max_log_residual);
          }
      }
      if (fits == 0) continue;
      rows.push_back(claim_row(fmt::format("Fig. {}{}: every exponent a power law", fig, n_below < 1e300 ? ", n < 3" : ""),
                      fmt::format("{} fits, largest max|Δln X| = {:.2f}; failing the 0.25 rule: {}", fits, worst,
                                  failures.empty() ? "none" : failures),
                      failures.empty() ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec functions_of_n() {
  ClaimSpec c;
  c.id = "4bc.functions_of_n";
  c.figure = "4b, 4c";
  c.paper = "in both Fig. 4b (g = 0, r(v)) and Fig. 4c (gravity, r = 0.95), all the exponents become functions of n";
  c.criterion = "one row per figure: for every one of P, T_total, N_c and ΔI (at least 3 power-law fits each), χ² of θ(n) about "
                "its weighted mean rejects a constant at p < 0.00135";
  c.scans = {scan_id::nogravity_rv, scan_id::gravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [i, what] : {std::pair{0, "Fig. 4b (g = 0, r(v))"}, std::pair{1, "Fig. 4c (gravity, r = 0.95)"}}) {
      const ScanData* s = scans[i];
      if (!s) continue;
      std::string text;
      int tested = 0;
      bool all_vary = true;
      for (auto& [obs, unused] : classical()) {
        const Sequence q = exponent_sequence(*s, level, obs);
        if (q.n.size() < 3) {
          all_vary = false;
          text += fmt::format("{}θ_{}: {} power-law fits", text.empty() ? "" : "; ", obs, q.n.size());
          continue;
        }
        ++tested;
        const double p = constancy_p(q.theta, q.err);
        all_vary &= p < family_alpha;
        text += fmt::format("{}θ_{}: {:.2f} … {:.2f} over {} n, constant rejected at p = {:.2g}", text.empty() ? "" : "; ", obs,
                            *std::min_element(q.theta.begin(), q.theta.end()), *std::max_element(q.theta.begin(), q.theta.end()),
                            q.n.size(), p);
      }
      if (tested == 0) continue;
      rows.push_back(claim_row(fmt::format("{}: all four exponents are functions of n", what), text,
                               all_vary ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec stronger_4b() {
  ClaimSpec c;
  c.id = "4b.stronger_than_4c";
  c.figure = "4b, 4c";
  c.paper = "the time scale of r(v) (Fig. 4b: g = 0, r(v)) leads to a much more dramatic departure from the classical scaling "
            "than gravity's (Fig. 4c: gravity, r = 0.95)";
  c.criterion = "[judgement: \"much more\"] the largest |θ − classical| over the power-law fits of 4b is more than twice that of 4c";
  c.judgement = true;
  c.scans = {scan_id::nogravity_rv, scan_id::gravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* cs = scans[1];
    const ScanData* bs = scans[0];
    if (!cs || !bs || fitted_layers(*cs, level).empty() || fitted_layers(*bs, level).empty()) return rows;
    double sc = 0, sb = 0;
    const double dc = largest_departure(*cs, level, sc), db = largest_departure(*bs, level, sb);
    rows.push_back(claim_row("the departure from the classical scaling is much larger with r(v) alone (4b) than with gravity alone (4c)",
                    fmt::format("largest |θ − classical|: 4b (r(v), g = 0) {:.3f}, 4c (r = 0.95, gravity) {:.3f}", db, dc),
                    db > 2 * dc ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec theta_falls_4d() {
  ClaimSpec c;
  c.id = "4d.theta_falls";
  c.figure = "4d";
  c.paper = "gravity, r(v): the pressure and temperature exponents strongly decrease with n (as in the experiment, Fig. 5)";
  c.criterion = "θ_P and θ_T_total each, from the smallest to the largest n where they are power laws, fall by more than 3 "
                "combined standard errors";
  c.scans = {scan_id::gravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (!s) return rows;
    std::string text;
    bool ok = true;
    int tested = 0;
    for (const char* obs : {obs::pressure, "T_total"}) {
      const auto ns = power_law_layers(*s, level, obs);
      if (ns.size() < 2) continue;
      ++tested;
      const ExponentFit* lo = find_power_law_fit(*s, level, ns.front(), obs);
      const ExponentFit* hi = find_power_law_fit(*s, level, ns.back(), obs);
      const double fall = (lo->fit.theta - hi->fit.theta) / std::hypot(lo->fit.theta_stderr, hi->fit.theta_stderr);
      ok &= fall > 3;
      text += fmt::format("{}θ_{}(n = {:g}) = {}, θ_{}(n = {:g}) = {} (a fall of {:.1f} σ)", text.empty() ? "" : "; ", obs,
                          ns.front(), theta_text(*lo), obs, ns.back(), theta_text(*hi), fall);
    }
    if (tested == 2)
      rows.push_back(claim_row("gravity, r(v): θ_P and θ_T decrease strongly with n", text, ok ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec no_power_law_4d() {
  ClaimSpec c;
  c.id = "4d.no_power_law";
  c.figure = "4d";
  c.paper = "gravity, r(v): the exponents are not shown for n ≥ 3, because P, T, N_c and ΔI are no longer simple power laws of V "
            "(line 329; the caption and the conclusion say n > 3)";
  c.criterion = "one row per fitted n ≥ 3: every one of P, T_total, N_c and ΔI fails the 0.25 rule (|ln X_obs − ln X_fit| ≥ 0.25 "
                "at some frequency)";
  c.scans = {scan_id::gravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (!s) return rows;
    for (double n : fitted_layers(*s, level)) {
      if (n < 3) continue;
      std::string text;
      bool all_broken = true;
      for (auto& [obs, unused] : classical())
        if (const ExponentFit* f = find_fit(*s, level, n, obs)) {
          text += fmt::format("{}{} max|Δln| = {:.2f}", text.empty() ? "" : ", ", obs, f->fit.max_log_residual);
          all_broken &= !f->fit.is_power_law;
        }
      if (text.empty()) continue;
      rows.push_back(claim_row(fmt::format("gravity, r(v), n = {:g}{}: no simple power law for any of P, T, N_c, ΔI", n,
                                           n < 4 ? " (n ≥ 3 at line 329; n > 3 in the caption)" : ""),
                               text, all_broken ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  // Measured 2026-12-23 (full, particles; docs/validation/2026-12-23-paper-criteria.md).
  c.likely_cause["particles"] =
      "in the particle model all four are still power laws at n = 3 and 4 (largest residuals 0.13 and 0.24), and from n = 5 "
      "on P, T and N_c fail the rule while ΔI stays within it (0.16, 0.18): the breakdown sits at n ≈ 4–5, not 3, and "
      "spares the impulse per lid collision";
  c.likely_cause["dsmc"] = c.likely_cause["particles"];
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec decrease_continuously() {
  ClaimSpec c;
  c.id = "abstract.decrease";
  c.figure = "4b, 4d";
  c.paper = "as the system goes from a gas to a clustered state the exponents of T, N_c, ΔI and P all decrease continuously "
            "with n (r(v), with and without gravity)";
  c.criterion = "for each of the four, over its power-law fits (at least 3): the weighted least-squares slope of θ on n is "
                "negative by more than 3 of its standard errors, and no rise between neighbouring n survives Holm–Bonferroni "
                "over the row's four exponents (one-sided, family-wise 0.00135)";
  c.scans = {scan_id::nogravity_rv, scan_id::gravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [i, what] : {std::pair{0, "g = 0 (4b)"}, std::pair{1, "gravity (4d)"}}) {
      const ScanData* s = scans[i];
      if (!s) continue;
      std::string text;
      bool trends = true, any = false;
      std::vector<double> rise_p;
      for (auto& [obs, unused] : classical()) {
        const Sequence q = exponent_sequence(*s, level, obs);
        if (q.n.size() < 3) continue;
        any = true;
        const Trend t = weighted_trend(q.n, q.theta, q.err);
        const double z = -t.slope / t.slope_stderr;
        trends &= z > 3;
        double worst = -1e300;
        for (std::size_t i = 1; i < q.n.size(); ++i) {
          const double rise = (q.theta[i] - q.theta[i - 1]) / std::hypot(q.err[i], q.err[i - 1]);
          worst = std::max(worst, rise);
          rise_p.push_back(one_sided_p(rise));
        }
        text += fmt::format("{}θ_{}: {:.2f} (n = {:g}) → {:.2f} (n = {:g}), slope {:.3f} ± {:.3f} per layer ({:.1f} σ), largest "
                            "rise between neighbours {:.1f} σ",
                            text.empty() ? "" : "; ", obs, q.theta.front(), q.n.front(), q.theta.back(), q.n.back(), t.slope,
                            t.slope_stderr, z, worst);
      }
      if (!any) continue;
      const std::size_t rises = holm_rejections(rise_p);
      text += fmt::format("; rises surviving Holm–Bonferroni: {} of {}", rises, rise_p.size());
      rows.push_back(claim_row(fmt::format("r(v), {}: all four exponents decrease continuously with n", what), text,
                               trends && rises == 0 ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  // Measured 2026-12-24 (full, three levels): the particles agree at both rows.
  c.likely_cause["dsmc"] =
      "every exponent falls with n by 10σ or more, but θ_Nc falls little (0.91 → 0.86 at g = 0) and one rise of it between "
      "neighbouring n by 4σ survives Holm–Bonferroni at each row; DSMC's dense-bed error in P (7–11%) is of the size that "
      "would move it; not established";
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

// Root mean square of θ_a − θ_b over the (n, observable) that are power laws in both.
double rms_difference(const ScanData& a, const ScanData& b, const std::string& level, int& count) {
  double sum = 0;
  count = 0;
  for (double n : fitted_layers(a, level))
    for (auto& [obs, unused] : classical()) {
      const ExponentFit* fa = find_power_law_fit(a, level, n, obs);
      const ExponentFit* fb = find_power_law_fit(b, level, n, obs);
      if (!fa || !fb) continue;
      sum += (fa->fit.theta - fb->fit.theta) * (fa->fit.theta - fb->fit.theta);
      ++count;
    }
  return count ? std::sqrt(sum / count) : std::nan("");
}

ClaimSpec like_4b() {
  ClaimSpec c;
  c.id = "4d.like_4b";
  c.figure = "4d";
  c.paper = "Fig. 4d (gravity, r(v)) is similar to Fig. 4b (g = 0, r(v)): the velocity dependence of r matters more than gravity";
  c.criterion = "the rms difference of the exponents (four observables, the n where both are power laws) between 4d and 4b is "
                "smaller than between 4d and 4c (gravity, r = 0.95)";
  c.scans = {scan_id::gravity_rv, scan_id::nogravity_rv, scan_id::gravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* d = scans[0];
    const ScanData* b = scans[1];
    const ScanData* cc = scans[2];
    if (!d || !b || !cc) return rows;
    int nb = 0, nc = 0;
    const double db = rms_difference(*d, *b, level, nb), dc = rms_difference(*d, *cc, level, nc);
    if (nb == 0 || nc == 0) return rows;
    rows.push_back(claim_row("Fig. 4d resembles 4b (r(v) without gravity) more than 4c (r = 0.95 with gravity)",
                    fmt::format("rms Δθ: 4d − 4b = {:.3f} ({} exponents), 4d − 4c = {:.3f} ({} exponents)", db, nb, dc, nc),
                    db < dc ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec limits_fig5() {
  ClaimSpec c;
  c.id = "5.limits";
  c.figure = "5";
  c.paper = "the experiment: T ∝ V^θ(n) with θ going continuously from 2 as n → 0 (kinetic theory) to ≃ 0 at large n (clustering)";
  c.criterion = "not judged";
  c.undecidable = "both limits are what the experiment measured (lines 301–305) and its data (Fig. 5) are not in the text; what "
                  "the paper claims for its simulations, that they reproduce the strong decrease, is 4d.theta_falls";
  return c;
}

}  // namespace

std::vector<ClaimSpec> exponent_claims() {
  return {power_law_holds(), classical_4a(),   three_halves_4b(), near_one_4b(),     clustered_4b(),          functions_of_n(),
          stronger_4b(),     theta_falls_4d(), no_power_law_4d(), like_4b(),        decrease_continuously(), limits_fig5()};
}

}  // namespace vgas::compare
