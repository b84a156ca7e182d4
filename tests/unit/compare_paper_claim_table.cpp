// The claim table of `vgas paper` on synthetic scans: each claim of Sec. 3.1, Fig. 3, Fig. 4/5 and
// Sec. 3.3 agrees on data built to satisfy its criterion and disagrees on data built to break it;
// the report summarises claims × levels and names the likely cause of a disagreement.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <set>
#include <string>
#include <vector>

#include "compare/commands.hpp"
#include "compare/levels.hpp"
#include "compare/paper_claims.hpp"
#include "compare/paper_report.hpp"
#include "core/io/scene_io.hpp"

using namespace vgas;
using namespace vgas::compare;

namespace {

Result point(double n, double f, const std::vector<std::string>& extra = {}, const std::string& level = "particles") {
  Result r;
  r.level = level;
  std::vector<std::string> o{fmt::format("grains.layers={}", n), fmt::format("piston.frequency={}", f)};
  o.insert(o.end(), extra.begin(), extra.end());
  r.scene = default_scene(o, compare::scene_sections());
  return r;
}

// P(n, f) on a grid, 1% errors.
ScanData pressure_scan(const std::vector<double>& layers, const std::vector<double>& freqs,
                       const std::function<double(double, double)>& P, const std::vector<std::string>& extra = {}) {
  ScanData s;
  for (double f : freqs)
    for (double n : layers) {
      Result r = point(n, f, extra);
      const double p = P(n, f);
      r.observables["P"] = Estimate{p, 0.01 * p};
      s.points[fmt::format("f{}_n{}", f, n)] = r;
    }
  return s;
}

std::vector<Claim> rows_of(const std::string& id, const PaperScans& scans) {
  std::vector<Claim> out;
  for (const Claim& c : evaluate_claims(scans, {"particles"}))
    if (c.id == id) out.push_back(c);
  return out;
}

// Every row of the claim agrees (and there is at least one).
bool agrees(const std::string& id, const PaperScans& scans) {
  const auto rows = rows_of(id, scans);
  if (rows.empty()) return false;
  for (const Claim& c : rows)
    if (c.verdict != Verdict::agrees) return false;
  return true;
}

bool disagrees(const std::string& id, const PaperScans& scans) {
  for (const Claim& c : rows_of(id, scans))
    if (c.verdict == Verdict::disagrees) return true;
  return false;
}

const std::vector<double> quick_n{0.5, 1, 2, 3}, quick_f{10, 20, 30};
double peaked(double n, double) { return n <= 1 ? n : 1 / n; }
double rising(double n, double) { return n; }

ExponentFit fit(double n, const std::string& obs, double theta, double err = 0.02, bool power_law = true) {
  ExponentFit f;
  f.level = "particles";
  f.layers = n;
  f.observable = obs;
  f.fit.theta = theta;
  f.fit.theta_stderr = err;
  f.fit.is_power_law = power_law;
  f.fit.max_log_residual = power_law ? 0.05 : 0.5;
  f.fit.points = 5;
  return f;
}

// Fits of the four observables with theta(n) given per n; `power_law` says which pass the 0.25 rule.
ScanData fit_scan(const std::vector<double>& layers, const std::function<double(double, const std::string&)>& theta,
                  const std::function<bool(double, const std::string&)>& power_law = {}, double err = 0.02) {
  ScanData s;
  for (double n : layers)
    for (auto obs : {"T_total", "N_c", "dI", "P"})
      s.fits.push_back(fit(n, obs, theta(n, obs), err, power_law ? power_law(n, obs) : true));
  return s;
}

std::vector<Verdict> verdicts_of(const std::string& id, const PaperScans& scans) {
  std::vector<Verdict> out;
  for (const Claim& c : rows_of(id, scans)) out.push_back(c.verdict);
  return out;
}

ProfileSet profile(const std::vector<double>& n, const std::vector<double>& T, double z_top = 0.03) {
  ProfileSet p;
  for (std::size_t i = 0; i < n.size(); ++i) p.z.push_back(z_top * (i + 0.5) / n.size());
  p.field["n"] = n;
  p.field["T"] = T;
  p.phase_lo = 0, p.phase_hi = 0.1;
  return p;
}

}  // namespace

TEST_CASE("paper claim table: ids unique, every claim states its criterion, judgements marked", "[compare][paper]") {
  std::set<std::string> ids;
  for (const ClaimSpec& c : paper_claim_table()) {
    CHECK(ids.insert(c.id).second);
    CHECK_FALSE(c.paper.empty());
    CHECK_FALSE(c.criterion.empty());
    // A claim no simulation decides has a reason, no scans and nothing to measure.
    if (c.undecidable.empty()) CHECK(static_cast<bool>(c.measure));
    else CHECK((c.scans.empty() && !c.measure));
    CHECK(c.judgement == (c.criterion.rfind("[judgement", 0) == 0));
  }
  CHECK(ids.size() >= 30);
  // docs/paper.md gives every criterion's reasoning: no claim without its entry there.
  std::ifstream in(std::string(VGAS_SOURCE_DIR) + "/docs/paper.md");
  std::stringstream doc;
  doc << in.rdbuf();
  for (const std::string& id : ids) {
    INFO(id);
    CHECK(doc.str().find(id) != std::string::npos);
  }
}

TEST_CASE("paper claims, Sec. 3.1: the maximum of P(n) without gravity and with stronger gravity", "[compare][paper]") {
  CHECK(agrees("3.1.maximum_g0", {{"nogravity_rv", pressure_scan(quick_n, quick_f, peaked)}}));
  CHECK(disagrees("3.1.maximum_g0", {{"nogravity_rv", pressure_scan(quick_n, quick_f, rising)}}));
  CHECK(agrees("3.1.maximum_high_g", {{"gravity_rv_g19.6", pressure_scan(quick_n, quick_f, peaked)}}));
  CHECK(disagrees("3.1.maximum_high_g", {{"gravity_rv_g19.6", pressure_scan(quick_n, quick_f, rising)}}));
  CHECK(rows_of("3.1.maximum_high_g", {{"gravity_rv", pressure_scan(quick_n, quick_f, peaked)}}).empty());
  // Gamma = 16 A f^2/g >= 4.08 only: with g = 19.6 the 10 Hz curve (Gamma = 2.04) is not judged,
  // whatever it does; 20 and 30 Hz are.
  const std::vector<std::string> strong{"gravity.g=19.6"};
  auto rising_at_10 = [](double n, double f) { return f < 15 ? n : peaked(n, f); };
  const auto rows = rows_of("3.1.maximum_high_g", {{"gravity_rv_g19.6", pressure_scan(quick_n, quick_f, rising_at_10, strong)}});
  CHECK(rows.size() == 2);
  CHECK(agrees("3.1.maximum_high_g", {{"gravity_rv_g19.6", pressure_scan(quick_n, quick_f, rising_at_10, strong)}}));
  auto rising_at_20 = [](double n, double f) { return f == 20 ? n : peaked(n, f); };
  CHECK(disagrees("3.1.maximum_high_g", {{"gravity_rv_g19.6", pressure_scan(quick_n, quick_f, rising_at_20, strong)}}));
}

TEST_CASE("paper claims, Sec. 3.1: r(v) colder and at lower pressure than r = 0.95", "[compare][paper]") {
  auto scan = [](double scale) {
    ScanData s = pressure_scan(quick_n, quick_f, [scale](double n, double) { return scale * n; });
    for (auto& [k, r] : s.points) r.observables["T_total"] = Estimate{scale * 1e-5, scale * 1e-7};
    return s;
  };
  CHECK(agrees("3.1.colder_rv", {{"gravity_rv", scan(0.5)}, {"gravity_r095", scan(1)}}));
  CHECK(disagrees("3.1.colder_rv", {{"gravity_rv", scan(0.99)}, {"gravity_r095", scan(1)}}));  // 1% apart: 0.7 sigma
  CHECK(disagrees("3.1.colder_rv", {{"gravity_rv", scan(2)}, {"gravity_r095", scan(1)}}));
}

TEST_CASE("paper claims, Fig. 2: r = 0.7 has the experiment's shape, r = 0.95 has not, and P rises with f", "[compare][paper]") {
  CHECK(agrees("2d.experiment_shape", {{"gravity_r070", pressure_scan(quick_n, quick_f, peaked)},
                                       {"gravity_r095", pressure_scan(quick_n, quick_f, rising)}}));
  CHECK(disagrees("2d.experiment_shape", {{"gravity_r070", pressure_scan(quick_n, quick_f, rising)},
                                          {"gravity_r095", pressure_scan(quick_n, quick_f, rising)}}));
  CHECK(disagrees("2d.experiment_shape", {{"gravity_r070", pressure_scan(quick_n, quick_f, peaked)},
                                          {"gravity_r095", pressure_scan(quick_n, quick_f, peaked)}}));
  // The experiment's values are not in the text: one row, never judged.
  const auto undecided = rows_of("2d.closer_to_experiment", {});
  REQUIRE(undecided.size() == 1);
  CHECK(undecided[0].verdict == Verdict::not_decidable);
  CHECK(undecided[0].level == "-");

  const std::vector<double> f{10, 15, 20, 25, 30};
  auto with_f = [](double n, double f) { return n * f; };
  CHECK(agrees("2.rises_with_f", {{"gravity_rv", pressure_scan(quick_n, f, with_f)}}));
  // A fall from 20 to 25 Hz at n = 2 by 20%: about 20 standard errors at 1% errors.
  auto dip = [](double n, double f) { return n == 2 && f == 25 ? 0.8 * n * 20 : n * f; };
  CHECK(disagrees("2.rises_with_f", {{"gravity_rv", pressure_scan(quick_n, f, dip)}}));
  // A flat curve at one n: not above the lowest f by 3 sigma.
  auto flat_at_3 = [](double n, double f) { return n == 3 ? 3.0 : n * f; };
  CHECK(disagrees("2.rises_with_f", {{"gravity_r095", pressure_scan(quick_n, f, flat_at_3)}}));
  // A fall of 3.5 sigma between two neighbours among the row's 16 pairs does not survive
  // Holm-Bonferroni (uncorrected at 3 sigma it would count): P(n = 2) 40 -> 38.04 N/m at 1% errors.
  auto small_dip = [](double n, double f) { return n == 2 && f == 25 ? 38.04 : n * f; };
  CHECK(agrees("2.rises_with_f", {{"gravity_rv", pressure_scan(quick_n, f, small_dip)}}));
}

TEST_CASE("paper claims, Sec. 3.1: P proportional to n below one layer", "[compare][paper]") {
  const std::vector<double> n{0.25, 0.5, 1, 2};
  CHECK(agrees("3.1.linear", {{"gravity_rv", pressure_scan(n, quick_f, [](double x, double) { return 3 * x; })}}));
  // n = 1, the maximum, is not part of "n < 1": a curve proportional below 1 that bends at 1 agrees.
  const std::vector<double> n3{0.25, 0.5, 0.75, 1, 2};
  CHECK(agrees("3.1.linear", {{"gravity_rv", pressure_scan(n3, quick_f, [](double x, double) { return x < 1 ? x : 0.8; })}}));
  // One bed below n = 1 makes no row.
  CHECK(rows_of("3.1.linear", {{"gravity_rv", pressure_scan({0.5, 1, 2}, quick_f, rising)}}).empty());
  CHECK(disagrees("3.1.linear", {{"gravity_rv", pressure_scan(n, quick_f, [](double x, double) { return x * x; })}}));
  CHECK(disagrees("3.1.linear", {{"gravity_rv", pressure_scan(n, quick_f, [](double x, double) { return std::sqrt(x); })}}));
}

TEST_CASE("paper claims, Sec. 3.1: the resonance frequency follows sqrt(g)", "[compare][paper]") {
  const std::vector<double> f{10, 15, 20, 25, 30}, f15{15, 22.5, 30, 37.5, 45};
  // P(6)/P(4) = 1 except a rise at f_peak.
  auto bump = [](double at) {
    return [at](double n, double f) { return n >= 6 && std::abs(f - at) < 1e-9 ? 2.0 : 1.0; };
  };
  const ScanData base = pressure_scan({4, 6}, f, bump(20));
  CHECK(agrees("3.1.resonance_scaling", {{"resonance_g9.8", base}, {"resonance_g22.05", pressure_scan({4, 6}, f15, bump(30))}}));
  // The peak left at (nearly) the same physical frequency: no sqrt(g) scaling.
  CHECK(disagrees("3.1.resonance_scaling", {{"resonance_g9.8", base}, {"resonance_g22.05", pressure_scan({4, 6}, f15, bump(22.5))}}));
  // No resonance at all under the stronger gravity.
  CHECK(disagrees("3.1.resonance_scaling", {{"resonance_g9.8", base}, {"resonance_g22.05", pressure_scan({4, 6}, f15, bump(-1))}}));
}

TEST_CASE("paper claims, Sec. 3.1: energy lost per collision, r(v) against r = 0.95", "[compare][paper]") {
  auto scan = [](double loss) {
    ScanData s;
    for (double n : {1.0, 2.0}) {
      Result r = point(n, 20);
      r.diagnostics["events_pair"] = 1e5;
      r.diagnostics["simulated_time"] = 10;
      r.observables["T_total"] = Estimate{1e-5, 1e-7};
      r.power["dissipated_disks"] = Estimate{loss * 1e4 * 1e-5, 1e-3 * loss};  // loss x T per collision, 1e4 collisions/s
      s.points[fmt::format("n{}", n)] = r;
    }
    return s;
  };
  CHECK(agrees("3.1.dissipation", {{"gravity_rv", scan(0.3)}, {"gravity_r095", scan(0.1)}}));
  CHECK(disagrees("3.1.dissipation", {{"gravity_rv", scan(0.12)}, {"gravity_r095", scan(0.1)}}));
}

TEST_CASE("paper claims, Fig. 3: profiles of the r(v) bed and the r = 0.7 cluster", "[compare][paper]") {
  auto fig3 = [](const ProfileSet& p, double quarter) {
    Result r = point(3, 30);
    r.profiles = {p};
    if (quarter > 0) r.observables["densest_quarter_fraction"] = Estimate{quarter, 0.01};
    ScanData s;
    s.points["p"] = r;
    return s;
  };
  // Dense and cold near the lid (top bins), dilute and hot near the piston; errors 1%.
  const ProfileSet good = profile({10, 20, 40, 80, 160, 320}, {6, 5, 4, 3, 2, 1});
  ProfileSet inverted = profile({320, 160, 80, 40, 20, 10}, {1, 2, 3, 4, 5, 6});
  CHECK(agrees("3a.upper_half", {{"fig3a", fig3(good, 0)}}));
  CHECK(disagrees("3a.upper_half", {{"fig3a", fig3(inverted, 0)}}));
  CHECK(agrees("3a.gradients", {{"fig3a", fig3(good, 0)}}));
  CHECK(disagrees("3a.gradients", {{"fig3a", fig3(inverted, 0)}}));
  // Profiles without errors: plain inequalities.
  ProfileSet flat_T = good;
  flat_T.field["T"] = {1, 1, 1, 1, 1, 1};
  CHECK(disagrees("3a.gradients", {{"fig3a", fig3(flat_T, 0)}}));
  // Cluster: almost every disk in the top quarter, the lower half nearly empty (area fraction
  // pi d^2/4 x n: n = 1e3 /m^2 is 0.003).
  const ProfileSet cluster = profile({1e3, 1e3, 1e3, 1e3, 1e3, 2e5, 2e5, 2e5}, {1, 1, 1, 1, 1, 1, 1, 1});
  CHECK(agrees("3c.cluster_at_lid", {{"fig3b", fig3(cluster, 0)}}));
  // No column width is asked any more: the horizontal spread is 3.contrast's.
  CHECK(agrees("3c.cluster_at_lid", {{"fig3b", fig3(cluster, 0.3)}}));
  const ProfileSet uniform = profile({5e4, 5e4, 5e4, 5e4, 5e4, 5e4, 5e4, 5e4}, {1, 1, 1, 1, 1, 1, 1, 1});
  CHECK(disagrees("3c.cluster_at_lid", {{"fig3b", fig3(uniform, 0)}}));
  // Dense at the lid but not the majority there (the top quarter holds 2 of 8 bins, 40% of the disks).
  const ProfileSet minority = profile({1e3, 1e3, 1e3, 1e3, 1.5e5, 1.5e5, 1e5, 1e5}, {1, 1, 1, 1, 1, 1, 1, 1});
  CHECK(disagrees("3c.cluster_at_lid", {{"fig3b", fig3(minority, 0)}}));

  auto contrast = [&](double c) {
    ScanData s = fig3(good, 0);
    s.points["p"].observables["clustering_contrast"] = Estimate{c, 0.02};
    return s;
  };
  CHECK(agrees("3.contrast", {{"fig3a", contrast(1.2)}, {"fig3b", contrast(2.6)}}));
  // r(v) at 2.0 is not "evenly spread" even with r = 0.7 at more than twice it (the old bound 3 let it pass).
  CHECK(disagrees("3.contrast", {{"fig3a", contrast(2.0)}, {"fig3b", contrast(4.5)}}));
  CHECK(disagrees("3.contrast", {{"fig3a", contrast(1.2)}, {"fig3b", contrast(2.2)}}));
}

TEST_CASE("paper claims, Fig. 4b: the clustered state without gravity only with r(v)", "[compare][paper]") {
  // Area fraction pi d^2/4 x n with d = 2 mm: n = 2.5e5 /m^2 gives 0.785, 1.6e5 gives 0.50. The
  // profile: 30 bins of 0.5 mm over 15 mm, so a one-diameter slab spans 4 bins. `peak` fills the
  // top `width` bins.
  auto scan = [](double peak, int width) {
    ScanData s;
    for (double n : {3.0, 4.0}) {
      Result r = point(n, 20);
      std::vector<double> density(30, 1e4), T(30, 1);
      for (int i = 0; i < width; ++i) density[29 - i] = peak;
      r.profiles = {profile(density, T, 0.015)};
      r.profiles[0].phase_lo = 0, r.profiles[0].phase_hi = 1;
      s.points[fmt::format("n{}", n)] = r;
    }
    return s;
  };
  CHECK(agrees("4b.clustered_state", {{"nogravity_rv", scan(2.5e5, 6)}, {"nogravity_r095", scan(1.6e5, 6)}}));
  // Above 0.70 in one thin bin only: the one-diameter slab is not (the old single-bin 0.5 rule agreed).
  CHECK(disagrees("4b.clustered_state", {{"nogravity_rv", scan(2.5e5, 1)}, {"nogravity_r095", scan(1.6e5, 6)}}));
  // A dense fluid (0.50) is not a motionless cluster.
  CHECK(disagrees("4b.clustered_state", {{"nogravity_rv", scan(1.6e5, 6)}, {"nogravity_r095", scan(1.6e5, 6)}}));
  CHECK(disagrees("4b.clustered_state", {{"nogravity_rv", scan(2.5e5, 6)}, {"nogravity_r095", scan(2.5e5, 6)}}));
}

TEST_CASE("paper claims, abstract and Fig. 4/5: exponents decrease with n, 4d like 4b, Fig. 5 not decidable", "[compare][paper]") {
  const std::vector<double> n{0.25, 1, 2, 4, 6};
  auto falling = [](double x, const std::string&) { return 2 - 0.3 * x; };
  auto bumpy = [](double x, const std::string& obs) { return obs == "N_c" && x == 4 ? 2.0 : 2 - 0.3 * x; };
  CHECK(agrees("abstract.decrease", {{"gravity_rv", fit_scan(n, falling)}, {"nogravity_rv", fit_scan(n, falling)}}));
  CHECK(disagrees("abstract.decrease", {{"gravity_rv", fit_scan(n, bumpy)}}));
  CHECK(disagrees("abstract.decrease", {{"gravity_rv", fit_scan(n, [](double, const std::string&) { return 1.5; })}}));
  // One rise of 3.5 sigma among the row's 16 neighbour pairs: uncorrected at 3 sigma it would
  // disagree; Holm-Bonferroni (first threshold 0.00135/16) keeps it, and the trend stands.
  const double step = 3.5 * std::hypot(0.02, 0.02);
  auto one_rise = [step](double x, const std::string& obs) { return obs == "P" && x == 4 ? 2 - 0.3 * 2 + step : 2 - 0.3 * x; };
  CHECK(agrees("abstract.decrease", {{"gravity_rv", fit_scan(n, one_rise)}}));
  // Only the power-law fits are read: a broken fit at n = 6 that would rise is left out.
  auto rise_at_6 = [](double x, const std::string&) { return x == 6 ? 3.0 : 2 - 0.3 * x; };
  auto broken_at_6 = [](double x, const std::string&) { return x != 6; };
  CHECK(agrees("abstract.decrease", {{"gravity_rv", fit_scan(n, rise_at_6, broken_at_6)}}));
  CHECK(disagrees("abstract.decrease", {{"gravity_rv", fit_scan(n, rise_at_6)}}));

  auto classical = [](double, const std::string& obs) { return obs == "P" || obs == "T_total" ? 2.0 : 1.0; };
  CHECK(agrees("4d.like_4b", {{"gravity_rv", fit_scan(n, falling)}, {"nogravity_rv", fit_scan(n, falling)},
                              {"gravity_r095", fit_scan(n, classical)}}));
  CHECK(disagrees("4d.like_4b", {{"gravity_rv", fit_scan(n, falling)}, {"nogravity_rv", fit_scan(n, classical)},
                                 {"gravity_r095", fit_scan(n, falling)}}));

  CHECK(agrees("4d.theta_falls", {{"gravity_rv", fit_scan(n, falling)}}));
  auto T_flat = [](double x, const std::string& obs) { return obs == "T_total" ? 1.5 : 2 - 0.3 * x; };
  CHECK(disagrees("4d.theta_falls", {{"gravity_rv", fit_scan(n, T_flat)}}));

  // The experiment's limits: one row, never judged.
  const auto limits = rows_of("5.limits", {{"gravity_rv", fit_scan(n, falling)}});
  REQUIRE(limits.size() == 1);
  CHECK(limits[0].verdict == Verdict::not_decidable);
}

TEST_CASE("paper claims, Fig. 4: the power law holds, fails in 4d at n >= 3, and all exponents vary with n", "[compare][paper]") {
  const std::vector<double> n{0.5, 1, 2, 3, 4};
  auto falling = [](double x, const std::string&) { return 2 - 0.3 * x; };
  auto always = [](double, const std::string&) { return true; };
  auto below_3 = [](double x, const std::string&) { return x < 3; };
  const PaperScans good{{"nogravity_r095", fit_scan(n, falling, always)}, {"nogravity_rv", fit_scan(n, falling, always)},
                        {"gravity_r095", fit_scan(n, falling, always)}, {"gravity_rv", fit_scan(n, falling, below_3)}};
  CHECK(agrees("4.power_law", good));
  CHECK(rows_of("4.power_law", good).size() == 4);
  PaperScans broken = good;
  broken["nogravity_r095"] = fit_scan(n, falling, [](double x, const std::string& obs) { return !(x == 2 && obs == "dI"); });
  CHECK(verdicts_of("4.power_law", broken) == std::vector<Verdict>{Verdict::disagrees, Verdict::agrees, Verdict::agrees, Verdict::agrees});

  // 4d: one row per n >= 3, each needing all four to fail.
  CHECK(verdicts_of("4d.no_power_law", good) == std::vector<Verdict>{Verdict::agrees, Verdict::agrees});
  const PaperScans p_only{{"gravity_rv", fit_scan(n, falling, [](double x, const std::string& obs) { return x < 3 || obs != "P"; })}};
  CHECK(verdicts_of("4d.no_power_law", p_only) == std::vector<Verdict>{Verdict::disagrees, Verdict::disagrees});

  // All four exponents vary with n in 4b and in 4c; a constant theta_N_c in 4c disagrees there only.
  CHECK(agrees("4bc.functions_of_n", good));
  PaperScans flat_nc = good;
  flat_nc["gravity_r095"] = fit_scan(n, [](double x, const std::string& obs) { return obs == "N_c" ? 1.0 : 2 - 0.3 * x; }, always);
  CHECK(verdicts_of("4bc.functions_of_n", flat_nc) == std::vector<Verdict>{Verdict::agrees, Verdict::disagrees});

  // 4b departs from the classical values more than twice as far as 4c.
  auto classical = [](double, const std::string& obs) { return obs == "P" || obs == "T_total" ? 2.0 : 1.0; };
  auto slightly = [](double x, const std::string& obs) { return (obs == "P" || obs == "T_total" ? 2.0 : 1.0) - 0.05 * x; };
  CHECK(agrees("4b.stronger_than_4c", {{"nogravity_rv", fit_scan(n, falling)}, {"gravity_r095", fit_scan(n, slightly)}}));
  CHECK(disagrees("4b.stronger_than_4c", {{"nogravity_rv", fit_scan(n, slightly)}, {"gravity_r095", fit_scan(n, falling)}}));
  CHECK(disagrees("4b.stronger_than_4c", {{"nogravity_rv", fit_scan(n, classical)}, {"gravity_r095", fit_scan(n, slightly)}}));
}

TEST_CASE("paper claims, Sec. 3.3: free height, rotation and the same V at ten times f", "[compare][paper]") {
  const std::vector<double> n{0.5, 1, 2, 3};
  const std::vector<double> f20{20};
  auto scans_with = [&](const std::string& prefix, const std::vector<std::pair<std::string, std::function<double(double, double)>>>& curves,
                        const std::vector<double>& layers) {
    PaperScans s;
    for (auto& [v, P] : curves) s[prefix + v] = pressure_scan(layers, f20, P);
    return s;
  };
  CHECK(agrees("3.3.gap_shape", scans_with("check_gap_", {{"0.005", rising}, {"0.015", peaked}, {"0.05", peaked}}, n)));
  CHECK(disagrees("3.3.gap_shape", scans_with("check_gap_", {{"0.005", peaked}, {"0.015", peaked}, {"0.05", peaked}}, n)));

  // A peak P = h exp(-(ln n - ln m)^2) at n = m: the free height moves m and h.
  auto peak_at = [](double m, double h) { return [m, h](double x, double) { return h * std::exp(-std::pow(std::log(x / m), 2)); }; };
  const std::vector<double> fine{0.25, 0.5, 0.75, 1, 1.25, 1.5, 2, 2.5, 3, 4};
  CHECK(agrees("3.3.gap_trend", scans_with("check_gap_", {{"0.015", peak_at(1.2, 1)}, {"0.05", peak_at(0.9, 0.8)}}, fine)));
  // No shift (the old "at no larger n" agreed): disagrees.
  CHECK(disagrees("3.3.gap_trend", scans_with("check_gap_", {{"0.015", peak_at(1.2, 1)}, {"0.05", peak_at(1.2, 0.8)}}, fine)));
  // Shifted but not lower.
  CHECK(disagrees("3.3.gap_trend", scans_with("check_gap_", {{"0.015", peak_at(1.2, 1)}, {"0.05", peak_at(0.9, 1)}}, fine)));
  // The maximum at the grid's end: the grid cannot place it.
  CHECK(verdicts_of("3.3.gap_trend", scans_with("check_gap_", {{"0.015", peak_at(1.2, 1)}, {"0.05", rising}}, fine)) ==
        std::vector<Verdict>{Verdict::not_measured});

  const std::vector<double> wide{0.5, 1, 1.5, 2, 3, 4, 5, 6, 8};
  CHECK(agrees("3.3.gap_r095", scans_with("check_gap_r095_", {{"0.005", rising}, {"0.015", peak_at(4, 1)}, {"0.05", peak_at(3, 0.8)}}, wide)));
  // The shape alone (the old criterion) is not enough: no shift, no lowering.
  CHECK(disagrees("3.3.gap_r095", scans_with("check_gap_r095_", {{"0.005", rising}, {"0.015", peak_at(4, 1)}, {"0.05", peak_at(4, 1)}}, wide)));
  // The maximum survives at 5 mm.
  CHECK(disagrees("3.3.gap_r095", scans_with("check_gap_r095_", {{"0.005", peak_at(3, 1)}, {"0.015", peak_at(4, 1)}, {"0.05", peak_at(3, 0.8)}}, wide)));
  // A maximum near n = 1 at 15 mm is not Fig. 2c's shape.
  CHECK(disagrees("3.3.gap_r095", scans_with("check_gap_r095_", {{"0.005", rising}, {"0.015", peak_at(1.2, 1)}, {"0.05", peak_at(0.9, 0.8)}}, wide)));

  auto times = [](double k) { return [k](double x, double) { return k * x; }; };
  auto flat = [](double x, double) { return x < 2 ? x : 2.0; };
  // r_t = -0.95 and 0.95 keep Fig. 2c's shape (largest P at n > 2), whatever the amplitude.
  CHECK(agrees("3.3.rotation_near_one", scans_with("check_rt_", {{"-1", times(1)}, {"-0.95", times(1.05)}, {"0.95", times(0.7)}}, n)));
  CHECK(disagrees("3.3.rotation_near_one", scans_with("check_rt_", {{"-1", times(1)}, {"-0.95", times(1.05)}, {"0.95", peaked}}, n)));
  CHECK(agrees("3.3.rotation_flat", scans_with("check_rt_", {{"0", flat}, {"-1", times(1)}}, n)));
  CHECK(disagrees("3.3.rotation_flat", scans_with("check_rt_", {{"0", times(1)}, {"-1", times(1)}}, n)));

  // The width claim reads n = 1 and 2 of scans on the checks' grid.
  CHECK(agrees("3.3.width", scans_with("check_width_", {{"0.1", times(1.05)}, {"0.2", times(1)}, {"0.4", times(0.95)}}, n)));
  CHECK(disagrees("3.3.width", scans_with("check_width_", {{"0.1", times(1.2)}, {"0.2", times(1)}, {"0.4", times(0.95)}}, n)));

  auto same_V = [&](double ratio, double gamma_ratio = 0.1) {
    PaperScans s;
    s["check_f20"] = pressure_scan({1, 2}, {20}, times(1));
    s["check_f200_A2.5mm"] = pressure_scan({1, 2}, {200}, times(ratio));
    s["check_f200_A0.25mm"] = pressure_scan({1, 2}, {200}, times(gamma_ratio));
    return s;
  };
  CHECK(agrees("3.3.same_V", same_V(1.2)));
  CHECK(agrees("3.3.same_V", same_V(0.8)));
  CHECK(disagrees("3.3.same_V", same_V(1.32)));
  CHECK(disagrees("3.3.same_V", same_V(1.02)));
  // V controls: the fixed-Gamma change moves ln P more than twice as far as the fixed-V change.
  CHECK(agrees("3.3.V_controls", same_V(1.2, 0.1)));
  CHECK(disagrees("3.3.V_controls", same_V(1.2, 1.3)));   // Gamma would control
  CHECK(disagrees("3.3.V_controls", same_V(3.0, 0.2)));   // both move alike (ln 3 against ln 5)
}

TEST_CASE("paper claims, conclusions: box size and gravity leave r(v) against r = 0.95 unchanged", "[compare][paper]") {
  const std::vector<double> n{0.5, 1, 2, 3};
  auto scans = [&](const std::function<double(double, double)>& rv, const std::function<double(double, double)>& r95) {
    PaperScans s;
    for (const char* w : {"0.1", "0.4"}) {
      s[std::string("check_width_") + w] = pressure_scan(n, {20}, rv);
      s[std::string("check_width_r095_") + w] = pressure_scan(n, {20}, r95);
    }
    s["nogravity_rv"] = pressure_scan(n, quick_f, rv, {"gravity.g=0"});
    s["nogravity_r095"] = pressure_scan(n, quick_f, r95, {"gravity.g=0"});
    s["gravity_rv_g19.6"] = pressure_scan(n, quick_f, rv, {"gravity.g=19.6"});
    s["gravity_r095_g19.6"] = pressure_scan(n, quick_f, r95, {"gravity.g=19.6"});
    return s;
  };
  CHECK(agrees("conclusion.robust", scans(peaked, rising)));
  CHECK(rows_of("conclusion.robust", scans(peaked, rising)).size() == 4);
  CHECK(disagrees("conclusion.robust", scans(peaked, peaked)));
  CHECK(disagrees("conclusion.robust", scans(rising, rising)));
  // At g = 19.6 the 10 Hz curves (Gamma = 2.04, outside the text's premise) are not judged.
  auto rv_odd_at_10 = [](double x, double f) { return f < 15 ? x : peaked(x, f); };
  PaperScans s = scans(peaked, rising);
  s["gravity_rv_g19.6"] = pressure_scan(n, quick_f, rv_odd_at_10, {"gravity.g=19.6"});
  CHECK(agrees("conclusion.robust", s));
}

TEST_CASE("paper report: a summary of claims x levels and each disagreement with its likely cause", "[compare][paper]") {
  std::vector<Claim> claims;
  for (Verdict v : {Verdict::agrees, Verdict::agrees, Verdict::disagrees})
    claims.push_back({"2b", "hydro", "a maximum", "P = 1", v, "2b.maximum", "c"});
  claims.push_back({"2b", "particles", "a maximum", "P = 1", Verdict::agrees, "2b.maximum", "c"});
  CHECK(summary_cell(claims, "2b.maximum", "hydro") == "DISAGREES (1 of 3)");
  CHECK(summary_cell(claims, "2b.maximum", "particles") == "agrees");
  CHECK(summary_cell(claims, "2b.maximum", "dsmc") == "n/a");
  claims.push_back({"5", "-", "limits", "not decidable by simulation: …", Verdict::not_decidable, "5.limits", "not judged"});
  CHECK(summary_cell(claims, "5.limits", "-") == "not decidable");
  ReportContext ctx;
  ctx.levels = {"particles", "dsmc", "hydro"};
  const std::string md = paper_report(claims, ctx);
  CHECK_THAT(md, Catch::Contains("| 2b.maximum | 2b |"));
  CHECK_THAT(md, Catch::Contains("| agrees | n/a | DISAGREES (1 of 3) |"));
  CHECK_THAT(md, Catch::Contains("**2b.maximum** (hydro)"));
  CHECK_THAT(md, Catch::Contains("continuum closure"));
  CHECK_THAT(md, Catch::Contains("| 5.limits | 5 |"));
  CHECK_THAT(md, Catch::Contains("1 not decidable by simulation"));
  // The quick run's caveat only in a quick run's report.
  CHECK_THAT(md, !Catch::Contains("At quick resolution"));
  CHECK_THAT(md, !Catch::Contains("Incomplete points"));
  ctx.incomplete = {"gravity_rv hydro/n=6,f=18: no periodic state after 100 cycles"};
  CHECK_THAT(paper_report(claims, ctx), Catch::Contains("1 point is incomplete"));
  CHECK_THAT(paper_report(claims, ctx), Catch::Contains("- gravity_rv hydro/n=6,f=18: no periodic state"));
  ctx.quick = true;
  CHECK_THAT(paper_report(claims, ctx), Catch::Contains("At quick resolution"));
  // --claims says which criteria were written before their numbers.
  const std::string table = claim_table_markdown();
  CHECK_THAT(table, Catch::Contains("written before its numbers"));
  CHECK_THAT(table, Catch::Contains("| 3.3.same_V |"));
  CHECK_THAT(table, !Catch::Contains("stated before the numbers"));
}
