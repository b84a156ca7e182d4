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

#include "compare/levels.hpp"
#include "compare/paper_claims.hpp"
#include "compare/paper_report.hpp"
#include "core/scene_io.hpp"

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
                       const std::function<double(double, double)>& P) {
  ScanData s;
  for (double f : freqs)
    for (double n : layers) {
      Result r = point(n, f);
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

// Fits of the four observables with theta(n) given per n.
ScanData fit_scan(const std::vector<double>& layers, const std::function<double(double, const std::string&)>& theta) {
  ScanData s;
  for (double n : layers)
    for (auto obs : {"T_total", "N_c", "dI", "P"}) s.fits.push_back(fit(n, obs, theta(n, obs)));
  return s;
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
    CHECK(static_cast<bool>(c.measure));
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
}

TEST_CASE("paper claims, Sec. 3.1: P proportional to n below one layer", "[compare][paper]") {
  const std::vector<double> n{0.25, 0.5, 1, 2};
  CHECK(agrees("3.1.linear", {{"gravity_rv", pressure_scan(n, quick_f, [](double x, double) { return 3 * x; })}}));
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
  CHECK(agrees("3c.cluster_at_lid", {{"fig3b", fig3(cluster, 0.7)}}));
  CHECK(disagrees("3c.cluster_at_lid", {{"fig3b", fig3(cluster, 0.3)}}));  // spread in x
  const ProfileSet uniform = profile({5e4, 5e4, 5e4, 5e4, 5e4, 5e4, 5e4, 5e4}, {1, 1, 1, 1, 1, 1, 1, 1});
  CHECK(disagrees("3c.cluster_at_lid", {{"fig3b", fig3(uniform, 0.7)}}));
}

TEST_CASE("paper claims, Fig. 4b: the clustered state without gravity only with r(v)", "[compare][paper]") {
  // Peak area fraction pi d^2/4 x n with d = 2 mm: n = 2e5 /m^2 gives 0.63, 5e4 gives 0.16.
  auto scan = [](double peak) {
    ScanData s;
    for (double n : {3.0, 4.0}) {
      Result r = point(n, 20);
      r.profiles = {profile({1e4, 2e4, peak}, {1, 1, 1})};
      r.profiles[0].phase_lo = 0, r.profiles[0].phase_hi = 1;
      s.points[fmt::format("n{}", n)] = r;
    }
    return s;
  };
  CHECK(agrees("4b.clustered_state", {{"nogravity_rv", scan(2e5)}, {"nogravity_r095", scan(5e4)}}));
  CHECK(disagrees("4b.clustered_state", {{"nogravity_rv", scan(5e4)}, {"nogravity_r095", scan(5e4)}}));
  CHECK(disagrees("4b.clustered_state", {{"nogravity_rv", scan(2e5)}, {"nogravity_r095", scan(2e5)}}));
}

TEST_CASE("paper claims, abstract and Fig. 4/5: exponents decrease with n, 4d like 4b, the limits 2 and 0", "[compare][paper]") {
  const std::vector<double> n{0.25, 1, 2, 4, 6};
  auto falling = [](double x, const std::string&) { return 2 - 0.3 * x; };
  auto bumpy = [](double x, const std::string& obs) { return obs == "N_c" && x == 4 ? 2.0 : 2 - 0.3 * x; };
  CHECK(agrees("abstract.decrease", {{"gravity_rv", fit_scan(n, falling)}, {"nogravity_rv", fit_scan(n, falling)}}));
  CHECK(disagrees("abstract.decrease", {{"gravity_rv", fit_scan(n, bumpy)}}));
  CHECK(disagrees("abstract.decrease", {{"gravity_rv", fit_scan(n, [](double, const std::string&) { return 1.5; })}}));

  auto classical = [](double, const std::string& obs) { return obs == "P" || obs == "T_total" ? 2.0 : 1.0; };
  CHECK(agrees("4d.like_4b", {{"gravity_rv", fit_scan(n, falling)}, {"nogravity_rv", fit_scan(n, falling)},
                              {"gravity_r095", fit_scan(n, classical)}}));
  CHECK(disagrees("4d.like_4b", {{"gravity_rv", fit_scan(n, falling)}, {"nogravity_rv", fit_scan(n, classical)},
                                 {"gravity_r095", fit_scan(n, falling)}}));

  CHECK(agrees("5.limits", {{"gravity_rv", fit_scan(n, [](double x, const std::string&) { return 2.1 - 0.33 * x; })}}));
  CHECK(disagrees("5.limits", {{"gravity_rv", fit_scan(n, [](double x, const std::string&) { return 2.1 - 0.1 * x; })}}));
  CHECK(disagrees("5.limits", {{"gravity_rv", fit_scan(n, [](double x, const std::string&) { return 1.5 - 0.25 * x; })}}));
}

TEST_CASE("paper claims, Sec. 3.3: free height, rotation and the same V at ten times f", "[compare][paper]") {
  const std::vector<double> n{0.5, 1, 2, 3};
  const std::vector<double> f20{20};
  auto scans_with = [&](const std::string& prefix, const std::vector<std::pair<std::string, std::function<double(double, double)>>>& curves) {
    PaperScans s;
    for (auto& [v, P] : curves) s[prefix + v] = pressure_scan(n, f20, P);
    return s;
  };
  CHECK(agrees("3.3.gap_shape", scans_with("check_gap_", {{"0.005", rising}, {"0.015", peaked}, {"0.05", peaked}})));
  CHECK(disagrees("3.3.gap_shape", scans_with("check_gap_", {{"0.005", peaked}, {"0.015", peaked}, {"0.05", peaked}})));
  CHECK(agrees("3.3.gap_r095", scans_with("check_gap_r095_", {{"0.005", rising}, {"0.015", rising}, {"0.05", rising}})));
  CHECK(disagrees("3.3.gap_r095", scans_with("check_gap_r095_", {{"0.005", rising}, {"0.015", peaked}, {"0.05", rising}})));

  auto times = [](double k) { return [k](double x, double) { return k * x; }; };
  auto flat = [](double x, double) { return x < 2 ? x : 2.0; };
  CHECK(agrees("3.3.rotation_near_one", scans_with("check_rt_", {{"-1", times(1)}, {"-0.9", times(1.05)}, {"0.9", times(0.95)}, {"0", flat}})));
  CHECK(disagrees("3.3.rotation_near_one", scans_with("check_rt_", {{"-1", times(1)}, {"-0.9", times(1.05)}, {"0.9", times(0.8)}, {"0", flat}})));
  CHECK(agrees("3.3.rotation_flat", scans_with("check_rt_", {{"0", flat}, {"-1", times(1)}})));
  CHECK(disagrees("3.3.rotation_flat", scans_with("check_rt_", {{"0", times(1)}, {"-1", times(1)}})));

  auto same_V = [&](double ratio) {
    PaperScans s;
    s["check_f20"] = pressure_scan({1, 2}, {20}, times(1));
    s["check_f200_A2.5mm"] = pressure_scan({1, 2}, {200}, times(ratio));
    return s;
  };
  CHECK(agrees("3.3.same_V", same_V(1.2)));
  CHECK(agrees("3.3.same_V", same_V(0.8)));
  CHECK(disagrees("3.3.same_V", same_V(1.32)));
  CHECK(disagrees("3.3.same_V", same_V(1.02)));
}

TEST_CASE("paper report: a summary of claims x levels and each disagreement with its likely cause", "[compare][paper]") {
  std::vector<Claim> claims;
  for (Verdict v : {Verdict::agrees, Verdict::agrees, Verdict::disagrees})
    claims.push_back({"2b", "hydro", "a maximum", "P = 1", v, "2b.maximum", "c"});
  claims.push_back({"2b", "particles", "a maximum", "P = 1", Verdict::agrees, "2b.maximum", "c"});
  CHECK(summary_cell(claims, "2b.maximum", "hydro") == "DISAGREES (1 of 3)");
  CHECK(summary_cell(claims, "2b.maximum", "particles") == "agrees");
  CHECK(summary_cell(claims, "2b.maximum", "dsmc") == "n/a");
  ReportContext ctx;
  ctx.levels = {"particles", "dsmc", "hydro"};
  const std::string md = paper_report(claims, ctx);
  CHECK_THAT(md, Catch::Contains("| 2b.maximum | 2b |"));
  CHECK_THAT(md, Catch::Contains("| agrees | n/a | DISAGREES (1 of 3) |"));
  CHECK_THAT(md, Catch::Contains("**2b.maximum** (hydro)"));
  CHECK_THAT(md, Catch::Contains("continuum closure"));
}
