// Sec. 3.3, the influence of the other parameters: the free height h − h0, rotation (r_t), the box
// width L and the vibration parameters at fixed V. Checks of the particle model in the paper; run at
// the particle level (docs/paper.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compare/paper_claims.hpp"
#include "compare/paper_curves.hpp"

namespace vgas::compare {
namespace {

constexpr double check_frequency = 20;

// P(n) at 20 Hz of the scans <prefix><value>, in the order given; empty when any is missing.
std::vector<std::pair<std::string, Curve>> check_curves(const PaperScans& scans, const std::string& level, const std::string& prefix,
                                                        const std::vector<std::string>& values, double f = check_frequency) {
  std::vector<std::pair<std::string, Curve>> out;
  for (const std::string& v : values) {
    const ScanData* s = find_scan(scans, prefix + v);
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

ClaimSpec gap_trend() {
  ClaimSpec c;
  c.id = "3.3.gap_trend";
  c.figure = "3.3";
  c.paper = "r(v): increasing h − h0 shifts the maximum of P(n) to smaller n and lowers it";
  c.criterion = "f = 20 Hz: the maximum of P(n) at h − h0 = 50 mm is lower than at 15 mm and at no larger n";
  c.scans = {"check_gap_0.015", "check_gap_0.05"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto gaps = check_curves(scans, level, "check_gap_", {"0.015", "0.05"});
    if (gaps.size() != 2 || gaps[0].second.size() < 3 || gaps[1].second.size() < 3) return rows;
    const bool ok = max_value(gaps[1].second) < max_value(gaps[0].second) && argmax_x(gaps[1].second) <= argmax_x(gaps[0].second);
    rows.push_back(claim_row("r(v), f = 20 Hz: a larger h − h0 lowers the maximum of P(n) and shifts it to smaller n", gap_text(gaps),
                    ok ? Verdict::agrees : Verdict::disagrees));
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
  c.scans = {"check_gap_0.005", "check_gap_0.015", "check_gap_0.05"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto gaps = check_curves(scans, level, "check_gap_", {"0.005", "0.015", "0.05"});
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
  c.paper = "considering r = 0.95 (Fig. 2c) leads to similar conclusions: the shape of P(n) stays the same over 5–50 mm";
  c.criterion = "r = 0.95, f = 20 Hz: no maximum at n ≤ 2 (the largest P at n > 2) at h − h0 = 15 and 50 mm, as in Fig. 2c";
  c.scans = {"check_gap_r095_0.015", "check_gap_r095_0.05"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto gaps = check_curves(scans, level, "check_gap_r095_", {"0.005", "0.015", "0.05"});
    if (gaps.size() != 3 || gaps[1].second.size() < 3) return rows;
    const bool ok = argmax_x(gaps[1].second) > 2 && argmax_x(gaps[2].second) > 2;
    rows.push_back(claim_row("r = 0.95, f = 20 Hz: P(n) keeps its Fig. 2c shape (no maximum near n ≈ 1) as h − h0 changes",
                    gap_text(gaps), ok ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec rotation_near_one() {
  ClaimSpec c;
  c.id = "3.3.rotation_near_one";
  c.figure = "3.3";
  c.paper = "r = 0.95: when |r_t| is close to one, the P vs. n curves are almost unchanged";
  c.criterion = "[judgement: \"almost unchanged\"] at r_t = −0.9 and +0.9 P(n) differs from smooth disks (r_t = −1) by less "
                "than 10% at every n (half the \"about 20%\" the paper calls a change in the f × 10 check)";
  c.judgement = true;
  c.scans = {"check_rt_-1", "check_rt_-0.9", "check_rt_0.9"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto rt = check_curves(scans, level, "check_rt_", {"-1", "-0.9", "0.9", "0"});
    if (rt.size() != 4) return rows;
    const double smooth = largest_change(rt[1].second, rt[0].second), rough = largest_change(rt[2].second, rt[0].second);
    const double zero = largest_change(rt[3].second, rt[0].second);
    rows.push_back(claim_row("r = 0.95: rotation with |r_t| near 1 leaves P(n) almost unchanged",
                    fmt::format("largest relative change of P(n) against smooth disks: r_t = −0.9: {:.1f}%, r_t = 0.9: {:.1f}% "
                                "(r_t = 0: {:.1f}%)",
                                100 * smooth, 100 * rough, 100 * zero),
                    smooth < 0.1 && rough < 0.1 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["particles"] =
      "rotation at |r_t| = 0.9 still dissipates 1 − r_t² = 19% of the tangential energy per collision, which changes P(n) "
      "by about as much as the paper's \"about 20%\" change; the paper's wording may be looser than its data";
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
  c.scans = {"check_rt_0", "check_rt_-1"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto rt = check_curves(scans, level, "check_rt_", {"0", "-1"});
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
  c.scans = {"check_width_0.1", "check_width_0.2", "check_width_0.4"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const auto widths = check_curves(scans, level, "check_width_", {"0.1", "0.2", "0.4"});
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
  c.paper = "f × 10 with A / 10 (the same V, Γ × 100): P changes by about 20%";
  c.criterion = "[judgement: \"about\"] |P(200 Hz, 2.5 mm)/P(20 Hz, 25 mm) − 1| between 10% and 30% at n = 1 and 2 "
                "(20% ± 10%; an earlier run measured 31–33% under a 40% bound, which was too wide to test \"about 20%\")";
  c.judgement = true;
  c.scans = {"check_f20", "check_f200_A2.5mm"};
  c.measure = [](const PaperScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* a = find_scan(scans, "check_f20");
    const ScanData* b = find_scan(scans, "check_f200_A2.5mm");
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

}  // namespace

std::vector<ClaimSpec> robustness_claims() {
  return {gap_trend(), gap_shape(), gap_constant_r(), rotation_near_one(), rotation_rough_flat(), width(), same_speed()};
}

}  // namespace vgas::compare
