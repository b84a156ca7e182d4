// Sec. 3.3, the influence of the other parameters: the free height h − h0, rotation (r_t), the box
// width L and the vibration parameters at fixed V. Checks of the particle model in the paper; run at
// the particle level (docs/paper.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compare/claim_statistics.hpp"
#include "compare/paper_claims.hpp"
#include "compare/paper_curves.hpp"

namespace vgas::compare {
namespace {

constexpr double check_frequency = 20;

// P(n) at 20 Hz of the claim's scans, the family scan_family(prefix, values) it declares, labelled
// by value in that order; empty when any is missing.
std::vector<std::pair<std::string, Curve>> check_curves(const ClaimScans& scans, const std::string& level,
                                                        const std::vector<std::string>& values, double f = check_frequency) {
  std::vector<std::pair<std::string, Curve>> out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string& v = values[i];
    const ScanData* s = scans[i];
    if (!s) return {};
    Curve c = layer_curve(*s, level, f);
    if (c.empty()) return {};
    out.push_back({v, std::move(c)});
  }
  return out;
}

// Largest |P_a(n) / P_b(n) − 1| over the n both curves hold.
double largest_change(const Curve& a, const Curve& b) {
  double worst = 0;
  for (auto& [n, p] : a)
    for (auto& [m, q] : b)
      if (std::abs(n - m) < 1e-9) worst = std::max(worst, std::abs(p.value / q.value - 1));
  return worst;
}

std::string gap_text(const std::vector<std::pair<std::string, Curve>>& gaps) {
  std::string text;
  for (auto& [g, c] : gaps)
    text += fmt::format("{}h−h0 = {} m: max P = {:.3g} at n = {:g}", text.empty() ? "" : "; ", g, max_value(c), argmax_x(c));
  return text;
}

// The maximum of P(n) from the parabola in ln n through the grid maximum and its two neighbours;
// invalid when the grid maximum is at an end of the range (the grid does not hold the maximum).
Vertex curve_maximum(const Curve& c) {
  if (c.size() < 3) return {};
  std::size_t i = 0;
  for (std::size_t k = 1; k < c.size(); ++k)
    if (c[k].second.value > c[i].second.value) i = k;
  if (i == 0 || i + 1 == c.size()) return {};
  const double x[3] = {std::log(c[i - 1].first), std::log(c[i].first), std::log(c[i + 1].first)};
  const double y[3] = {c[i - 1].second.value, c[i].second.value, c[i + 1].second.value};
  const double e[3] = {error_or_zero(c[i - 1].second), error_or_zero(c[i].second), error_or_zero(c[i + 1].second)};
  return parabola_vertex(x, y, e);
}

std::string vertex_text(const std::string& gap, const Vertex& v) {
  if (!v.valid) return fmt::format("h−h0 = {} m: the largest P at an end of the n range", gap);
  return fmt::format("h−h0 = {} m: maximum P = {:.4g} ± {:.2g} at n = {:.3g} (ln n = {:.3f} ± {:.3f})", gap, v.y, v.y_stderr,
                     std::exp(v.x), v.x, v.x_stderr);
}

// From the smaller to the larger gap, the maximum moves to smaller n and lowers, each by 3 sigma.
// not_measured when either maximum is not inside its grid.
Verdict shift_and_lowering(const Vertex& small_gap, const Vertex& large_gap) {
  if (!small_gap.valid || !large_gap.valid) return Verdict::not_measured;
  const double shift = (small_gap.x - large_gap.x) / std::hypot(small_gap.x_stderr, large_gap.x_stderr);
  const double lower = (small_gap.y - large_gap.y) / std::hypot(small_gap.y_stderr, large_gap.y_stderr);
  return shift > 3 && lower > 3 ? Verdict::agrees : Verdict::disagrees;
}

ClaimSpec gap_trend() {
  ClaimSpec c;
  c.id = "3.3.gap_trend";
  c.figure = "3.3";
  c.paper = "r(v): increasing h − h0 shifts the maximum of P(n) towards smaller n and decreases its amplitude";
  c.criterion = "f = 20 Hz: the maximum of P(n) (parabola in ln n through the grid maximum and its neighbours, errors propagated) "
                "lies at smaller n at h − h0 = 50 mm than at 15 mm by more than 3 combined standard errors, and is lower by "
                "more than 3; not measured when a maximum is at an end of the n range";
  const std::vector<std::string> values{"0.015", "0.05"};
  c.scans = scan_family(scan_id::check_gap, values);
  c.measure = [values](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto gaps = check_curves(scans, level, values);
    if (gaps.size() != 2 || gaps[0].second.size() < 3 || gaps[1].second.size() < 3) return rows;
    const Vertex a = curve_maximum(gaps[0].second), b = curve_maximum(gaps[1].second);
    rows.push_back(claim_row("r(v), f = 20 Hz: a larger h − h0 shifts the maximum of P(n) to smaller n and lowers it",
                             vertex_text("0.015", a) + "; " + vertex_text("0.05", b), shift_and_lowering(a, b)));
    return rows;
  };
  return c;
}

ClaimSpec gap_shape() {
  ClaimSpec c;
  c.id = "3.3.gap_shape";
  c.figure = "3.3";
  c.paper = "r(v), 5 mm ≤ h − h0 ≤ 50 mm: the shape of P(n) stays the same, except at 5 mm where the maximum disappears";
  c.criterion = "f = 20 Hz: an interior maximum of P(n) at n ≤ 2 for h − h0 = 15 and 50 mm, and none inside the n range at 5 mm";
  const std::vector<std::string> values{"0.005", "0.015", "0.05"};
  c.scans = scan_family(scan_id::check_gap, values);
  c.measure = [values](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto gaps = check_curves(scans, level, values);
    if (gaps.size() != 3 || gaps[0].second.size() < 3) return rows;
    auto has_max = [](const Curve& k) { return interior_maximum(k) && argmax_x(k) <= 2; };
    const bool ok = !interior_maximum(gaps[0].second) && has_max(gaps[1].second) && has_max(gaps[2].second);
    rows.push_back(claim_row("r(v), f = 20 Hz: the maximum of P(n) at 15 and 50 mm, gone at 5 mm", gap_text(gaps),
                    ok ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec gap_constant_r() {
  ClaimSpec c;
  c.id = "3.3.gap_r095";
  c.figure = "3.3";
  c.paper = "considering r = 0.95 leads to similar conclusions: the Fig. 2c shape stays over 5–50 mm, a larger h − h0 shifts the "
            "maximum to smaller n and lowers it, and at 5 mm the maximum disappears";
  c.criterion = "r = 0.95, f = 20 Hz: at 15 and 50 mm the largest P at n > 2 and inside the n range; from 15 to 50 mm the "
                "maximum (as in 3.3.gap_trend) at smaller n by 3 combined standard errors and lower by 3; at 5 mm the largest "
                "P at an end of the range; not measured when the 15 or 50 mm maximum is at an end of the range";
  const std::vector<std::string> values{"0.005", "0.015", "0.05"};
  c.scans = scan_family(scan_id::check_gap_r095, values);
  c.measure = [values](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto gaps = check_curves(scans, level, values);
    if (gaps.size() != 3 || gaps[1].second.size() < 3 || gaps[2].second.size() < 3) return rows;
    const Vertex a = curve_maximum(gaps[1].second), b = curve_maximum(gaps[2].second);
    const bool shape = largest_beyond_two_layers(gaps[1].second) && largest_beyond_two_layers(gaps[2].second);
    const bool gone_at_5mm = !interior_maximum(gaps[0].second);
    const Verdict trend = shift_and_lowering(a, b);
    const Verdict v = trend == Verdict::not_measured              ? Verdict::not_measured
                      : shape && gone_at_5mm && trend == Verdict::agrees ? Verdict::agrees
                                                                         : Verdict::disagrees;
    rows.push_back(claim_row("r = 0.95, f = 20 Hz: the conclusions drawn for r(v) about h − h0 hold (the Fig. 2c shape)",
                             fmt::format("{}; {}; 5 mm: largest P at n = {:g} (range {:g} … {:g})", vertex_text("0.015", a),
                                         vertex_text("0.05", b), argmax_x(gaps[0].second), gaps[0].second.front().first,
                                         gaps[0].second.back().first),
                             v));
    return rows;
  };
  return c;
}

ClaimSpec rotation_near_one() {
  ClaimSpec c;
  c.id = "3.3.rotation_near_one";
  c.figure = "3.3";
  c.paper = "r = 0.95: when |r_t| is close to one, the P vs. n curves are almost unchanged (rotation does not make r = 0.95 "
            "reproduce the experiment)";
  c.criterion = "at r_t = −0.95 and +0.95 (tangential loss 1 − r_t² no larger than the normal loss at r = 0.95) the largest P "
                "lies at n > 2 (the Fig. 2c shape, no maximum near n ≈ 1), as for smooth disks (r_t = −1)";
  const std::vector<std::string> values{"-1", "-0.95", "0.95"};
  c.scans = scan_family(scan_id::check_rt, values);
  c.measure = [values](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto rt = check_curves(scans, level, values);
    if (rt.size() != 3 || rt[0].second.size() < 3) return rows;
    const bool ok = largest_beyond_two_layers(rt[0].second) && largest_beyond_two_layers(rt[1].second) &&
                    largest_beyond_two_layers(rt[2].second);
    rows.push_back(claim_row("r = 0.95: rotation with |r_t| near 1 leaves the shape of P(n) unchanged",
                    fmt::format("largest P at n = {:g} (r_t = −1), {:g} (−0.95), {:g} (+0.95); largest relative change of P(n) "
                                "against smooth disks: {:.1f}% (−0.95), {:.1f}% (+0.95)",
                                argmax_x(rt[0].second), argmax_x(rt[1].second), argmax_x(rt[2].second),
                                100 * largest_change(rt[1].second, rt[0].second), 100 * largest_change(rt[2].second, rt[0].second)),
                    ok ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec rotation_rough_flat() {
  ClaimSpec c;
  c.id = "3.3.rotation_flat";
  c.figure = "3.3";
  c.paper = "r = 0.95: when r_t is close to 0, the P vs. n curves become nearly flat for n > 2";
  c.criterion = "[judgement: \"nearly flat\"] r_t = 0: (max − min)/mean of P over the beds with n ≥ 2 (at least two) is below "
                "0.15, and below the same spread of smooth disks";
  c.judgement = true;
  const std::vector<std::string> values{"0", "-1"};
  c.scans = scan_family(scan_id::check_rt, values);
  c.measure = [values](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto rt = check_curves(scans, level, values);
    if (rt.size() != 2) return rows;
    auto spread = [](const Curve& c) {
      double lo = 1e300, hi = -1e300, sum = 0;
      int k = 0;
      for (auto& [n, p] : c)
        if (n >= 2) lo = std::min(lo, p.value), hi = std::max(hi, p.value), sum += p.value, ++k;
      return k >= 2 ? (hi - lo) / (sum / k) : std::nan("");
    };
    const double rough = spread(rt[0].second), smooth = spread(rt[1].second);
    if (!std::isfinite(rough)) return rows;
    rows.push_back(claim_row("r = 0.95, r_t = 0: P(n) nearly flat for n > 2",
                    fmt::format("(max − min)/mean of P over n ≥ 2: r_t = 0: {:.3f}; smooth disks: {:.3f}", rough, smooth),
                    rough < 0.15 && rough < smooth ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec width() {
  ClaimSpec c;
  c.id = "3.3.width";
  c.figure = "3.3";
  c.paper = "the box width L = 10, 20, 40 cm does not change the results significantly";
  c.criterion = "[judgement: \"significantly\"] P at L = 10 and 40 cm within 15% of L = 20 cm at n = 1 and 2";
  c.judgement = true;
  const std::vector<std::string> values{"0.1", "0.2", "0.4"};
  c.scans = scan_family(scan_id::check_width, values);
  c.measure = [values](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    auto widths = check_curves(scans, level, values);
    for (auto& [w, curve] : widths)
      std::erase_if(curve, [](auto& p) { return std::abs(p.first - 1) > 1e-9 && std::abs(p.first - 2) > 1e-9; });
    if (widths.size() != 3 || widths[1].second.size() != 2) return rows;
    std::string text;
    double worst = 0;
    for (auto& [w, c] : widths) {
      for (auto& [n, p] : c) text += fmt::format("{}L = {} m, n = {:g}: P = {}", text.empty() ? "" : "; ", w, n, pm(p));
      worst = std::max(worst, largest_change(c, widths[1].second));
    }
    rows.push_back(claim_row("L = 10, 20, 40 cm: results do not depend significantly on L",
                    text + fmt::format(" (largest relative change {:.1f}%)", 100 * worst),
                    worst < 0.15 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec same_speed() {
  ClaimSpec c;
  c.id = "3.3.same_V";
  c.figure = "3.3";
  c.paper = "f × 10 with A / 10 (the same V, Γ × 10): P changes by about 20%";
  c.criterion = "[judgement: \"about\"] |P(200 Hz, 2.5 mm)/P(20 Hz, 25 mm) − 1| between 10% and 30% at n = 1 and 2 "
                "(20% ± 10%; an earlier run measured 31–33% under a 40% bound, which was too wide to test \"about 20%\")";
  c.judgement = true;
  c.before_numbers = false;  // the 10-30% was set after that run
  c.scans = {scan_id::check_f20, scan_id::check_f200_A2_5mm};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* a = scans[0];
    const ScanData* b = scans[1];
    if (!a || !b) return rows;
    const Curve pa = layer_curve(*a, level, 20), pb = layer_curve(*b, level, 200);
    if (pa.size() != pb.size() || pa.empty()) return rows;
    std::string text;
    bool ok = true;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const double change = pb[i].second.value / pa[i].second.value - 1;
      ok &= std::abs(change) >= 0.1 && std::abs(change) <= 0.3;
      text += fmt::format("{}n = {:g}: {:+.1f}% (P = {} → {})", text.empty() ? "" : "; ", pa[i].first, 100 * change,
                          pm(pa[i].second), pm(pb[i].second));
    }
    rows.push_back(claim_row("f × 10 with A / 10 (same V): P changes by about 20%", text, ok ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec speed_controls() {
  ClaimSpec c;
  c.id = "3.3.V_controls";
  c.figure = "3.3";
  c.paper = "with Γ ≫ 1 the system's behaviour is controlled by V, not by Γ";
  c.criterion = "[judgement: \"controlled by\"] at n = 1 and 2, f × 10 at fixed Γ (A / 100: 200 Hz, 0.25 mm) moves ln P more than "
                "twice as far as f × 10 at fixed V (A / 10: 200 Hz, 2.5 mm), both from 20 Hz, 25 mm";
  c.judgement = true;
  c.scans = {scan_id::check_f20, scan_id::check_f200_A2_5mm, scan_id::check_f200_A0_25mm};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* a = scans[0];
    const ScanData* v = scans[1];
    const ScanData* g = scans[2];
    if (!a || !v || !g) return rows;
    const Curve pa = layer_curve(*a, level, 20), pv = layer_curve(*v, level, 200), pg = layer_curve(*g, level, 200);
    if (pa.empty() || pa.size() != pv.size() || pa.size() != pg.size()) return rows;
    std::string text;
    bool ok = true;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const double dv = std::abs(std::log(pv[i].second.value / pa[i].second.value));
      const double dg = std::abs(std::log(pg[i].second.value / pa[i].second.value));
      ok &= dg > 2 * dv;
      text += fmt::format("{}n = {:g}: |Δln P| = {:.3f} at fixed V, {:.3f} at fixed Γ (P = {}, {}, {})", text.empty() ? "" : "; ",
                          pa[i].first, dv, dg, pm(pa[i].second), pm(pv[i].second), pm(pg[i].second));
    }
    rows.push_back(claim_row("f × 10: P moves far less at fixed V than at fixed Γ", text, ok ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

// Whether the conclusion holds for one change: r(v) has the Fig. 2b maximum, r = 0.95 has not.
struct ConclusionCheck {
  int frequencies = 0, holding = 0;
  std::string failing;
};
ConclusionCheck conclusion_holds(const ScanData& rv, const ScanData& r95, const std::string& level, double min_gamma) {
  ConclusionCheck out;
  for (double f : frequencies(rv, level)) {
    const Curve a = layer_curve(rv, level, f), b = layer_curve(r95, level, f);
    if (a.size() < 3 || b.size() < 3) continue;
    const Result* any = find_point(rv, level, a.front().first, f);
    if (min_gamma > 0 && any && any->scene.reduced_acceleration() < min_gamma * (1 - 1e-9)) continue;
    ++out.frequencies;
    if (maximum_near_one_layer(a) && largest_beyond_two_layers(b)) ++out.holding;
    else out.failing += fmt::format("{}{:g} Hz (r(v) largest at n = {:g}, r = 0.95 at n = {:g})", out.failing.empty() ? "" : ", ", f,
                                    argmax_x(below(a, 4)), argmax_x(b));
  }
  return out;
}

ClaimSpec conclusion_robust() {
  ClaimSpec c;
  c.id = "conclusion.robust";
  c.figure = "4 (conclusions)";
  c.paper = "changing the box size, the gravitational acceleration and including particle rotation do not modify the conclusion "
            "that r(v), not r = 0.95, reproduces the experiment";
  c.criterion = "one row per change (L = 10 and 40 cm at 20 Hz; g = 0; g = 19.6 m/s² where Γ ≥ 4.08), at every frequency: the r(v) "
                "curve has the Fig. 2b maximum (among n < 4 the largest P strictly inside the range, at n ≤ 2) and the r = 0.95 "
                "curve has its largest P at n > 2 (rotation: 3.3.rotation_near_one)";
  // Pairs of scans (r(v), r = 0.95), one per change.
  c.scans = {std::string(scan_id::check_width) + "0.1", std::string(scan_id::check_width_r095) + "0.1",
             std::string(scan_id::check_width) + "0.4", std::string(scan_id::check_width_r095) + "0.4",
             scan_id::nogravity_rv, scan_id::nogravity_r095, scan_id::gravity_rv_g19_6, scan_id::gravity_r095_g19_6};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [pair, what, min_gamma] : {std::tuple{0, "L = 10 cm", 0.0}, std::tuple{1, "L = 40 cm", 0.0}, std::tuple{2, "g = 0", 0.0},
                                         std::tuple{3, "g = 19.6 m/s² (Γ ≥ 4.08)", paper_smallest_gamma()}}) {
      const ScanData* rv = scans[2 * pair];
      const ScanData* r95 = scans[2 * pair + 1];
      if (!rv || !r95) continue;
      const ConclusionCheck k = conclusion_holds(*rv, *r95, level, min_gamma);
      if (k.frequencies == 0) continue;
      rows.push_back(claim_row(fmt::format("{}: r(v) keeps its maximum near n ≈ 1, r = 0.95 gets none", what),
                               fmt::format("holds at {} of {} frequencies{}{}", k.holding, k.frequencies,
                                           k.failing.empty() ? "" : "; not at ", k.failing),
                               k.holding == k.frequencies ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

}  // namespace

std::vector<ClaimSpec> robustness_claims() {
  return {gap_trend(), gap_shape(),   gap_constant_r(), rotation_near_one(), rotation_rough_flat(),
          width(),     same_speed(),  speed_controls(), conclusion_robust()};
}

}  // namespace vgas::compare
