// Fig. 4 (the exponents θ(n) of T, N_c, ΔI and P against V), Fig. 5 (the experiment's limits) and
// the abstract's "all decrease continuously with n".
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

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
  c.scans = {"nogravity_r095"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = find_scan(scans, "nogravity_r095");
    if (!s) return rows;
    for (double n : fitted_layers(*s, level)) {
      std::string text;
      bool ok = true, any = false;
      for (auto& [obs, theta] : classical()) {
        const ExponentFit* f = find_fit(*s, level, n, obs);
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
  c.scans = {"nogravity_rv"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = find_scan(scans, "nogravity_rv");
    if (const ExponentFit* f = s ? find_fit(*s, level, 1, obs::pressure) : nullptr)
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
  c.scans = {"nogravity_rv"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = find_scan(scans, "nogravity_rv");
    if (!s) return rows;
    for (double n : fitted_layers(*s, level)) {
      const ExponentFit* p = find_fit(*s, level, n, obs::pressure);
      const ExponentFit* t = find_fit(*s, level, n, "T_total");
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

// The densest area fraction of the time-averaged density profile.
double peak_area_fraction(const Result& r) {
  if (r.profiles.empty() || !r.profiles.front().field.count("n")) return std::nan("");
  const auto& n = r.profiles.front().field.at("n");
  const double d = r.scene.grains.diameter;
  return n.empty() ? std::nan("") : *std::max_element(n.begin(), n.end()) * std::numbers::pi * d * d / 4;
}

ClaimSpec clustered_4b() {
  ClaimSpec c;
  c.id = "4b.clustered_state";
  c.figure = "4b";
  c.paper = "g = 0: only r(v) gives the experiment's motionless clustered state for n > 2; constant r gives only a gas for every n";
  c.criterion = "[judgement: \"clustered\"] the densest bin of the time-averaged profile has area fraction ≥ 0.5 at every "
                "r(v) point with n > 2, and < 0.5 at every r = 0.95 point";
  c.judgement = true;
  c.scans = {"nogravity_rv", "nogravity_r095"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [id, law, want_cluster] : {std::tuple{"nogravity_rv", "r(v)", true}, std::tuple{"nogravity_r095", "r = 0.95", false}}) {
      const ScanData* s = find_scan(scans, id);
      if (!s) continue;
      double lo = 1e300, hi = -1;
      int count = 0, ok = 0;
      for (const Result* r : level_points(*s, level)) {
        if (want_cluster && r->scene.grains.layers <= 2) continue;
        const double phi = peak_area_fraction(*r);
        if (!std::isfinite(phi)) continue;
        ++count;
        ok += want_cluster ? phi >= 0.5 : phi < 0.5;
        lo = std::min(lo, phi), hi = std::max(hi, phi);
      }
      if (count == 0) continue;
      rows.push_back(claim_row(
          fmt::format("g = 0, {}: {}", law, want_cluster ? "a clustered state for n > 2" : "a gas at every n"),
          fmt::format("densest area fraction {:.3f} … {:.3f} over {} points; {} of them {}", lo, hi, count, ok,
                      want_cluster ? "≥ 0.5" : "< 0.5"),
          ok == count ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  return c;
}

double largest_departure(const ScanData& s, const std::string& level, double& sigmas) {
  double worst = 0;
  sigmas = 0;
  for (double n : fitted_layers(s, level))
    for (auto& [obs, theta] : classical())
      if (const ExponentFit* f = find_fit(s, level, n, obs)) {
        const double dev = std::abs(f->fit.theta - theta);
        if (dev > worst) worst = dev, sigmas = dev / std::max(f->fit.theta_stderr, 1e-12);
      }
  return worst;
}

ClaimSpec departure_4c() {
  ClaimSpec c;
  c.id = "4c.departure";
  c.figure = "4c";
  c.paper = "gravity, r = 0.95: the exponents become functions of n";
  c.criterion = "some exponent departs from its classical value by more than 3 standard errors";
  c.scans = {"gravity_r095"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = find_scan(scans, "gravity_r095");
    if (!s || fitted_layers(*s, level).empty()) return rows;
    double sig = 0;
    const double d = largest_departure(*s, level, sig);
    rows.push_back(claim_row("gravity, r = 0.95: the exponents become functions of n (depart from 2, 2, 1, 1)",
                    fmt::format("largest |θ − classical| = {:.3f} ({:.1f} standard errors)", d, sig),
                    sig > 3 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec stronger_4d() {
  ClaimSpec c;
  c.id = "4d.stronger_than_4c";
  c.figure = "4d";
  c.paper = "the time scale of r(v) gives a much more dramatic departure from the classical scaling than gravity alone";
  c.criterion = "[judgement: \"much more\"] the largest |θ − classical| with r(v) (4d) is more than twice that with r = 0.95 (4c)";
  c.judgement = true;
  c.scans = {"gravity_rv", "gravity_r095"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* cs = find_scan(scans, "gravity_r095");
    const ScanData* ds = find_scan(scans, "gravity_rv");
    if (!cs || !ds || fitted_layers(*cs, level).empty() || fitted_layers(*ds, level).empty()) return rows;
    double sc = 0, sd = 0;
    const double dc = largest_departure(*cs, level, sc), dd = largest_departure(*ds, level, sd);
    rows.push_back(claim_row("the departure from the classical scaling is much larger with r(v) (4d) than with r = 0.95 (4c)",
                    fmt::format("largest |θ − classical|: r(v) {:.3f}, r = 0.95 {:.3f}", dd, dc),
                    dd > 2 * dc ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec theta_p_falls_4d() {
  ClaimSpec c;
  c.id = "4d.theta_P_falls";
  c.figure = "4d";
  c.paper = "gravity, r(v): θ_P decreases strongly with n (as in the experiment, Fig. 5)";
  c.criterion = "θ_P at the smallest fitted n exceeds θ_P at the largest by more than 2 combined standard errors";
  c.scans = {"gravity_rv"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = find_scan(scans, "gravity_rv");
    if (!s) return rows;
    const auto ns = fitted_layers(*s, level);
    if (ns.size() < 2) return rows;
    const ExponentFit* lo = find_fit(*s, level, ns.front(), obs::pressure);
    const ExponentFit* hi = find_fit(*s, level, ns.back(), obs::pressure);
    if (!lo || !hi) return rows;
    const bool dec = lo->fit.theta - hi->fit.theta > 2 * std::hypot(lo->fit.theta_stderr, hi->fit.theta_stderr);
    rows.push_back(claim_row("gravity, r(v): θ_P decreases strongly with n (as in the experiment, Fig. 5)",
                    fmt::format("θ_P(n = {:g}) = {}, θ_P(n = {:g}) = {}", ns.front(), theta_text(*lo), ns.back(), theta_text(*hi)),
                    dec ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec no_power_law_4d() {
  ClaimSpec c;
  c.id = "4d.no_power_law";
  c.figure = "4d";
  c.paper = "gravity, r(v): at high density (n > 3) the exponent does not exist (the clustering instability)";
  c.criterion = "for some n ≥ 3 and some observable |ln X_obs − ln X_fit| ≥ 0.25 (the paper's rule)";
  c.scans = {"gravity_rv"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = find_scan(scans, "gravity_rv");
    if (!s) return rows;
    std::string text;
    bool broken = false;
    for (double n : fitted_layers(*s, level)) {
      if (n < 3) continue;
      for (auto& obs : {"P", "T_total", "N_c", "dI"})
        if (const ExponentFit* f = find_fit(*s, level, n, obs)) {
          text += fmt::format("{}n={:g} {} max|Δln| = {:.2f}", text.empty() ? "" : "; ", n, obs, f->fit.max_log_residual);
          broken |= !f->fit.is_power_law;
        }
    }
    if (!text.empty())
      rows.push_back(claim_row("gravity, r(v), n ≥ 3: no simple power law (|ln X_obs − ln X_fit| ≥ 0.25 somewhere)", text,
                      broken ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["particles"] = "the power law fails from n ≈ 4–5 on in the particle model, not yet at n = 3–4";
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
  c.criterion = "for each of the four, over the n where a power law holds (at least 3): no rise between neighbouring n by "
                "more than 3 combined standard errors, and a fall from the first to the last by more than 3";
  c.scans = {"nogravity_rv", "gravity_rv"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [id, what] : {std::pair{"nogravity_rv", "g = 0 (4b)"}, std::pair{"gravity_rv", "gravity (4d)"}}) {
      const ScanData* s = find_scan(scans, id);
      if (!s) continue;
      std::string text;
      bool ok = true, any = false;
      for (auto& [obs, unused] : classical()) {
        std::vector<const ExponentFit*> seq;
        for (double n : fitted_layers(*s, level))
          if (const ExponentFit* f = find_fit(*s, level, n, obs); f && f->fit.is_power_law) seq.push_back(f);
        if (seq.size() < 3) continue;
        any = true;
        double worst_rise = -1e300;
        for (std::size_t i = 1; i < seq.size(); ++i)
          worst_rise = std::max(worst_rise, (seq[i]->fit.theta - seq[i - 1]->fit.theta) /
                                                std::hypot(seq[i]->fit.theta_stderr, seq[i - 1]->fit.theta_stderr));
        const double fall = (seq.front()->fit.theta - seq.back()->fit.theta) /
                            std::hypot(seq.front()->fit.theta_stderr, seq.back()->fit.theta_stderr);
        ok &= worst_rise <= 3 && fall > 3;
        text += fmt::format("{}θ_{}: {:.2f} (n = {:g}) → {:.2f} (n = {:g}), a fall of {:.1f} σ, largest rise between "
                            "neighbours {:.1f} σ",
                            text.empty() ? "" : "; ", obs, seq.front()->fit.theta, seq.front()->layers, seq.back()->fit.theta,
                            seq.back()->layers, fall, worst_rise);
      }
      if (any)
        rows.push_back(claim_row(fmt::format("r(v), {}: all four exponents decrease continuously with n", what), text,
                        ok ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

// Root mean square of θ_a − θ_b over the (n, observable) fitted in both.
double rms_difference(const ScanData& a, const ScanData& b, const std::string& level, int& count) {
  double sum = 0;
  count = 0;
  for (double n : fitted_layers(a, level))
    for (auto& [obs, unused] : classical()) {
      const ExponentFit* fa = find_fit(a, level, n, obs);
      const ExponentFit* fb = find_fit(b, level, n, obs);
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
  c.criterion = "the rms difference of the exponents (four observables, common n) between 4d and 4b is smaller than between "
                "4d and 4c (gravity, r = 0.95)";
  c.scans = {"gravity_rv", "nogravity_rv", "gravity_r095"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* d = find_scan(scans, "gravity_rv");
    const ScanData* b = find_scan(scans, "nogravity_rv");
    const ScanData* cc = find_scan(scans, "gravity_r095");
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
  c.paper = "T ∝ V^θ(n) with θ going continuously from 2 as n → 0 (kinetic theory) to ≃ 0 at large n (clustering), as in the "
            "experiment; reproduced by Fig. 4d";
  c.criterion = "[judgement: \"≃\"] gravity, r(v): |θ_T − 2| ≤ max(0.25, 3 standard errors) at the smallest fitted n and "
                "|θ_T| ≤ max(0.5, 3 standard errors) at the largest";
  c.judgement = true;
  c.scans = {"gravity_rv"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = find_scan(scans, "gravity_rv");
    if (!s) return rows;
    const auto ns = fitted_layers(*s, level);
    if (ns.size() < 2) return rows;
    const ExponentFit* lo = find_fit(*s, level, ns.front(), "T_total");
    const ExponentFit* hi = find_fit(*s, level, ns.back(), "T_total");
    if (!lo || !hi) return rows;
    const bool ok = std::abs(lo->fit.theta - 2) <= std::max(0.25, 3 * lo->fit.theta_stderr) &&
                    std::abs(hi->fit.theta) <= std::max(0.5, 3 * hi->fit.theta_stderr);
    rows.push_back(claim_row("gravity, r(v): θ_T from ≈ 2 at small n to ≈ 0 at large n",
                    fmt::format("θ_T(n = {:g}) = {}, θ_T(n = {:g}) = {}", ns.front(), theta_text(*lo), ns.back(), theta_text(*hi)),
                    ok ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

}  // namespace

std::vector<ClaimSpec> exponent_claims() {
  return {classical_4a(),  three_halves_4b(),   near_one_4b(),     clustered_4b(),           departure_4c(), stronger_4d(),
          theta_p_falls_4d(), no_power_law_4d(), like_4b(),        decrease_continuously(), limits_fig5()};
}

}  // namespace vgas::compare
