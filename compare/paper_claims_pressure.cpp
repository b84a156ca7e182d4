// Fig. 2 and Sec. 3.1: the lid pressure P(n) at fixed frequency.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "compare/claim_statistics.hpp"
#include "compare/levels.hpp"
#include "compare/paper_claims.hpp"
#include "compare/paper_curves.hpp"

namespace vgas::compare {
namespace {

// The paper's resonance in Fig. 2b sets in at n >= 4 (Sec. 3.1).
constexpr double resonance_layers = 4;


// Whether X(n) rises again among the beds with n >= from: a thicker bed above a thinner one by more
// than 3 combined standard errors.
bool rises_again(const Curve& c, double from) {
  for (std::size_t a = 0; a < c.size(); ++a)
    for (std::size_t b = a + 1; b < c.size(); ++b)
      if (c[a].first >= from && sigmas_apart(c[a].second, c[b].second) > 3) return true;
  return false;
}

// Gamma = max|a_p|/g of the scan's points at frequency f (the same at every n).
double gamma_at(const ScanData& s, const std::string& level, double f) {
  for (const Result* r : level_points(s, level))
    if (std::abs(r->scene.piston.frequency - f) < 1e-9) return r->scene.reduced_acceleration();
  return std::nan("");
}

// One row per frequency with Gamma >= min_gamma: an interior maximum of P(n) at n <= 2, among the
// beds with n < n_below.
std::vector<Claim> maximum_rows(const ScanData& s, const std::string& level, const std::string& what, double n_below,
                                double min_gamma = 0) {
  std::vector<Claim> rows;
  for (double f : frequencies(s, level)) {
    if (min_gamma > 0 && !(gamma_at(s, level, f) >= min_gamma * (1 - 1e-9))) continue;
    const Curve all = layer_curve(s, level, f), c = below(all, n_below);
    if (c.size() < 3) continue;
    const double nmax = argmax_x(c);
    rows.push_back(claim_row(fmt::format("{}, f = {:g} Hz: P(n) passes through a maximum near n ≈ 1", what, f),
                    fmt::format("P (N/m): {}; maximum at n = {:g}", curve_text(all), nmax),
                    maximum_near_one_layer(c) ? Verdict::agrees : Verdict::disagrees));
  }
  return rows;
}

ClaimSpec maximum_2b() {
  ClaimSpec c;
  c.id = "2b.maximum";
  c.figure = "2b";
  c.paper = "r(v), gravity: at constant driving P passes through a maximum for n roughly one layer";
  c.criterion = "among the beds with n < 4 (below the resonance) the largest P lies strictly inside the n range, at n ≤ 2";
  c.scans = {scan_id::gravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    const ScanData* s = scans[0];
    return s ? maximum_rows(*s, level, "r(v), gravity", resonance_layers) : std::vector<Claim>{};
  };
  // Measured 2026-12-24 (full, three levels; docs/paper.md, "Full resolution, three levels").
  for (auto level : {"particles", "dsmc"})
    c.likely_cause[level] =
        "only at 10 Hz, the weakest drive of the grid (Γ = 4.08): P(n) is flat within 3% from n = 2 to 3 and its top moves "
        "to n = 2.5; at 12–30 Hz the maximum is at n ≤ 2; why the flat top moves out at the weakest drive is not established";
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec resonance_2b() {
  ClaimSpec c;
  c.id = "2b.resonance";
  c.figure = "2b";
  c.paper = "r(v), gravity: for n ≥ 4 and certain frequencies a resonance appears";
  c.criterion = "P rises by more than 3 combined standard errors between two beds with n ≥ 4 at some but not all frequencies "
                "(needs two beds with n ≥ 4)";
  c.scans = {scan_id::gravity_rv, scan_id::resonance_g9_8};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    std::vector<double> rising;
    int thick = 0;
    // The quick grid stops at n = 4; its thick beds are in the resonance scan of the same scene.
    for (std::size_t i = 0; i < scans.size(); ++i) {
      const ScanData* s = scans[i];
      if (!s || thick > 0) continue;
      for (double f : frequencies(*s, level)) {
        const Curve all = layer_curve(*s, level, f);
        if (rises_again(all, resonance_layers)) rising.push_back(f);
        thick += std::count_if(all.begin(), all.end(), [](auto& p) { return p.first >= resonance_layers; }) >= 2;
      }
    }
    if (thick == 0) return rows;
    const int count = static_cast<int>(rising.size());
    rows.push_back(claim_row("r(v), gravity: for n ≥ 4 and certain frequencies (not all) a resonance appears: P(n) rises again with n",
                    fmt::format("P rises by more than 3 standard errors between two beds with n ≥ 4 at {} of {} frequencies{}{}",
                                count, thick, count > 0 ? ": f (Hz) = " : "", join_numbers(rising)),
                    count > 0 && count < thick ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec maximum_without_gravity() {
  ClaimSpec c;
  c.id = "3.1.maximum_g0";
  c.figure = "3.1";
  c.paper = "the maximum of P(n) is not due to gravity: it also appears in simulations with g = 0 and r = r(v)";
  c.criterion = "g = 0, r(v), every frequency: the largest P lies strictly inside the n range, at n ≤ 2";
  c.scans = {scan_id::nogravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    const ScanData* s = scans[0];
    return s ? maximum_rows(*s, level, "r(v), g = 0", 1e300) : std::vector<Claim>{};
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec maximum_with_stronger_gravity() {
  ClaimSpec c;
  c.id = "3.1.maximum_high_g";
  c.figure = "3.1";
  c.paper = "the maximum persists when g is increased above 9.8 m/s²";
  c.criterion = "g = 19.6 m/s², r(v), every frequency where Γ = 16 A f²/g ≥ 4.08 (the smallest Γ of the paper's grid, its "
                "premise Γ ≫ 1): among the beds with n < 4 the largest P lies strictly inside the n range, at n ≤ 2";
  c.scans = {scan_id::gravity_rv_g19_6};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    const ScanData* s = scans[0];
    return s ? maximum_rows(*s, level, "r(v), g = 19.6 m/s²", resonance_layers, paper_smallest_gamma()) : std::vector<Claim>{};
  };
  return c;
}

ClaimSpec proportional_below_one_layer() {
  ClaimSpec c;
  c.id = "3.1.linear";
  c.figure = "3.1";
  c.paper = "for n < 1 most disks are in vertical ballistic flight between piston and lid: P increases roughly proportionally to n";
  c.criterion = "[judgement: \"roughly\"] the slope of ln P against ln n over the beds with n < 1 (at least two) lies in "
                "[0.75, 1.25] at every frequency";
  c.judgement = true;
  c.scans = {scan_id::gravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (!s) return rows;
    for (double f : frequencies(*s, level)) {
      const Curve c = below(layer_curve(*s, level, f), 1 - 1e-9);
      if (c.size() < 2) continue;
      // Least squares of ln P on ln n (two points: the chord).
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (auto& [n, p] : c) {
        const double x = std::log(n), y = std::log(p.value);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
      const double k = static_cast<double>(c.size());
      const double slope = (k * sxy - sx * sy) / (k * sxx - sx * sx);
      rows.push_back(claim_row(fmt::format("r(v), gravity, f = {:g} Hz: P ∝ n roughly, for n < 1", f),
                      fmt::format("d ln P / d ln n = {:.2f} over {}", slope, curve_text(c)),
                      slope >= 0.75 && slope <= 1.25 ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  // Measured (particles, 200 cycles, f = 10, 20, 30 Hz, n = 0.05 ... 1; docs/paper.md): local
  // slopes 0.86-0.96 below n = 0.2, then 0.25-0.73 between 0.75 and 1.
  for (auto level : {"particles", "dsmc", "hydro"})
    c.likely_cause[level] =
        "P ∝ n holds only below n ≈ 0.2–0.3 (local slopes 0.86–0.96 at 10–30 Hz); from there the curve bends toward its "
        "maximum near n = 1 (local slope 0.06–0.65 between n = 0.75 and 1), so \"for n < 1\" is looser than the model";
  return c;
}

// The resonance frequency of one scan: where P(n_max)/P(4) is largest, with that ratio.
struct Resonance {
  std::vector<double> f;  // the scan's frequencies with two beds n >= 4
  std::vector<Estimate> rise;  // P(largest n) / P(n = 4) at each
  std::size_t peak = 0;
};

Resonance resonance_of(const ScanData& s, const std::string& level) {
  Resonance r;
  for (double f : frequencies(s, level)) {
    Curve c;
    for (auto& p : layer_curve(s, level, f))
      if (p.first >= resonance_layers) c.push_back(p);
    if (c.size() < 2) continue;
    const Estimate& lo = c.front().second;
    const Estimate& hi = c.back().second;
    const double q = hi.value / lo.value;
    const double rel = std::hypot(error_or_zero(lo) / lo.value, error_or_zero(hi) / hi.value);
    r.f.push_back(f);
    r.rise.push_back(Estimate{q, q * rel});
  }
  for (std::size_t i = 1; i < r.rise.size(); ++i)
    if (r.rise[i].value > r.rise[r.peak].value) r.peak = i;
  return r;
}

std::size_t nearest_index(const std::vector<double>& grid, double x) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < grid.size(); ++i)
    if (std::abs(grid[i] - x) < std::abs(grid[best] - x)) best = i;
  return best;
}

ClaimSpec resonance_follows_gravity() {
  ClaimSpec c;
  c.id = "3.1.resonance_scaling";
  c.figure = "3.1";
  c.paper = "the resonance for n ≥ 4 is controlled by the ratio of the vibration period to the flight time under gravity, √(g/h)/f";
  c.criterion = "with g × 2.25 and every f × 1.5 (so √(g/h)/f is unchanged), the frequency where P(n_max)/P(4) peaks moves "
                "by × 1.5: its index on the scaled grid is within one grid step of its index on the original grid and "
                "closer to it than to the index of the unmoved frequency, and both peaks are a rise (ratio above 1 by 3 "
                "standard errors)";
  c.scans = {scan_id::resonance_g9_8, scan_id::resonance_g22_05, scan_id::gravity_rv};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* base = scans[0];
    if (!base) base = scans[2];  // the full grid holds n = 4, 5, 6 already
    const ScanData* strong = scans[1];
    if (!base || !strong) return rows;
    const Resonance a = resonance_of(*base, level), b = resonance_of(*strong, level);
    if (a.f.size() < 3 || b.f.size() < 3) return rows;
    // Without the √g dependence the peak would stay at the same physical frequency.
    const std::size_t unscaled = nearest_index(b.f, a.f[a.peak]);
    const long shift = static_cast<long>(b.peak) - static_cast<long>(a.peak);
    auto rising = [](const Estimate& e) { return e.value - 1 > 3 * error_or_zero(e); };
    const long off_null = static_cast<long>(b.peak) - static_cast<long>(unscaled);
    const bool ok = std::abs(shift) <= 1 && std::abs(shift) < std::abs(off_null) && rising(a.rise[a.peak]) && rising(b.rise[b.peak]);
    // For the reader: where the ratio rises at all (not part of the criterion).
    auto rising_at = [&](const Resonance& r) {
      std::vector<double> f;
      for (std::size_t i = 0; i < r.f.size(); ++i)
        if (rising(r.rise[i])) f.push_back(r.f[i]);
      return f.empty() ? std::string("at no frequency") : fmt::format("at f = {} Hz", join_numbers(f));
    };
    rows.push_back(claim_row("r(v): the resonance frequency scales as √g (g × 2.25 moves it by × 1.5)",
                    fmt::format("P(n_max)/P(4) peaks at f = {:g} Hz ({}) with g = 9.8 and at f = {:g} Hz ({}) with g = 22.05; "
                                "grid index {} → {} (without the √g scaling it would be near index {}, f = {:g} Hz); the "
                                "ratio rises above 1 {} with g = 9.8 and {} with g = 22.05",
                                a.f[a.peak], pm(a.rise[a.peak]), b.f[b.peak], pm(b.rise[b.peak]), a.peak, b.peak, unscaled,
                                b.f[unscaled], rising_at(a), rising_at(b)),
                    unscaled == a.peak ? Verdict::not_measured  // the grid cannot tell the two apart
                    : ok               ? Verdict::agrees
                                       : Verdict::disagrees));
    return rows;
  };
  // With a constant r the scaled bed would be exactly similar (lengths kept, speeds x 1.5, times
  // / 1.5); r(v) has its own speed scale v0, which the scaling does not keep.
  for (auto level : {"particles", "dsmc"})
    c.likely_cause[level] =
        "at fixed stroke f × 1.5 also raises V = 4Af by × 1.5, and r(v) (speed scale v0 = 0.3 m/s) does not scale with it, so "
        "the scaled bed is not similar to the original; the resonance moves with g, but by less than √g";
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec no_maximum_2c() {
  ClaimSpec c;
  c.id = "2c.no_maximum";
  c.figure = "2c";
  c.paper = "r = 0.95, gravity: P(n) qualitatively different from the experiment (no maximum near n ≈ 1)";
  c.criterion = "the largest P lies at n > 2 at every frequency";
  c.scans = {scan_id::gravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (!s) return rows;
    for (double f : frequencies(*s, level)) {
      const Curve c = layer_curve(*s, level, f);
      if (c.size() < 3) continue;
      const double nmax = argmax_x(c);
      rows.push_back(claim_row(fmt::format("r = 0.95, gravity, f = {:g} Hz: no maximum near n ≈ 1 (P keeps rising)", f),
                      fmt::format("P (N/m): {}; maximum at n = {:g}", curve_text(c), nmax),
                      largest_beyond_two_layers(c) ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  return c;
}

ClaimSpec decrease_2d() {
  ClaimSpec c;
  c.id = "2d.decrease";
  c.figure = "2d";
  c.paper = "r = 0.7, gravity: P decreases for large n";
  c.criterion = "P at the largest n lies more than 2 standard errors below the largest P of the curve, at every frequency";
  c.scans = {scan_id::gravity_r070};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* s = scans[0];
    if (!s) return rows;
    for (double f : frequencies(*s, level)) {
      const Curve c = layer_curve(*s, level, f);
      if (c.size() < 3) continue;
      const Estimate& last = c.back().second;
      rows.push_back(claim_row(fmt::format("r = 0.7, gravity, f = {:g} Hz: P decreases for large n", f),
                      fmt::format("P (N/m): {}", curve_text(c)),
                      last.value < max_value(c) - 2 * error_or_zero(last) ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["particles"] =
      "at 14–20 Hz the same rise at n = 5, 6 as the resonance of Fig. 2b (a dilute hot layer carrying a dense one); the paper "
      "reports the resonance for Fig. 2b only";
  // Measured 2026-12-24 (full, three levels).
  c.likely_cause["dsmc"] =
      "the same rise at n = 5, 6 as the particles' (the resonance of Fig. 2b), at 12 and 16–20 Hz where the particles have it "
      "at 14–20 Hz: DSMC's dense beds are 7–11% off the particles' P (docs/dsmc.md, \"Against the particle level\")";
  return c;
}

// Energy lost per disk–disk collision in units of the mean kinetic energy per disk.
Estimate loss_per_collision(const Result& r) {
  const LevelDescriptor* level = find_level(r.level);
  const double rate = level && level->pair_collision_rate ? level->pair_collision_rate(r) : 0.0;
  auto it = r.power.find("dissipated_disks");
  const Estimate T = r.get("T_total");
  if (!(rate > 0) || it == r.power.end() || !T.known()) return Estimate{};
  const double e = it->second.value / (rate * T.value);
  return Estimate{e, e * std::hypot(error_or_zero(it->second) / it->second.value, error_or_zero(T) / T.value)};
}

ClaimSpec dissipation_per_collision() {
  ClaimSpec c;
  c.id = "3.1.dissipation";
  c.figure = "3.1";
  c.paper = "for equal collision frequencies, dissipation is much stronger for r = r(v) than for r = 0.95 (the fast "
            "collisions dominate)";
  c.criterion = "[judgement: \"much stronger\"] the energy lost per disk–disk collision over T_total is at least twice as large "
                "with r(v) as with r = 0.95 at every (n, f) of both gravity scans (levels that count collisions)";
  c.judgement = true;
  c.scans = {scan_id::gravity_rv, scan_id::gravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* rv = scans[0];
    const ScanData* r95 = scans[1];
    if (!rv || !r95) return rows;
    int count = 0, strong = 0;
    double lowest = 1e300, highest = 0;
    std::string where;
    for (const Result* a : level_points(*rv, level)) {
      const Result* b = find_point(*r95, level, a->scene.grains.layers, a->scene.piston.frequency);
      if (!b) continue;
      const Estimate ea = loss_per_collision(*a), eb = loss_per_collision(*b);
      if (!ea.known() || !eb.known() || eb.value <= 0) continue;
      const double q = ea.value / eb.value;
      ++count;
      strong += q >= 2;
      if (q < lowest) lowest = q, where = fmt::format("n = {:g}, f = {:g} Hz", a->scene.grains.layers, a->scene.piston.frequency);
      highest = std::max(highest, q);
    }
    if (count == 0) return rows;
    rows.push_back(claim_row("energy lost per disk–disk collision: r(v) much larger than r = 0.95",
                    fmt::format("ΔE_coll/T_total, r(v) over r = 0.95: {:.2f} … {:.2f} over {} points (≥ 2 at {}; lowest at {})",
                                lowest, highest, count, strong, where),
                    strong == count ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec colder_with_rv() {
  ClaimSpec c;
  c.id = "3.1.colder_rv";
  c.figure = "3.1";
  c.paper = "stronger dissipation with r(v) than with r = 0.95 leads to lower granular temperatures and thus to lower pressures";
  c.criterion = "at every common (n, f) of Fig. 2b and 2c, T_total and P with r(v) each lower than with r = 0.95 by more than 3 "
                "combined standard errors";
  c.scans = {scan_id::gravity_rv, scan_id::gravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* rv = scans[0];
    const ScanData* r95 = scans[1];
    if (!rv || !r95) return rows;
    int count = 0, colder = 0;
    double least = 1e300;
    std::string where;
    for (const Result* a : level_points(*rv, level)) {
      const Result* b = find_point(*r95, level, a->scene.grains.layers, a->scene.piston.frequency);
      if (!b || !a->get("T_total").known() || !b->get("T_total").known() || !a->get(obs::pressure).known() ||
          !b->get(obs::pressure).known())
        continue;
      ++count;
      const double dT = sigmas_apart(a->get("T_total"), b->get("T_total")), dP = sigmas_apart(a->get(obs::pressure), b->get(obs::pressure));
      colder += dT > 3 && dP > 3;
      if (std::min(dT, dP) < least)
        least = std::min(dT, dP), where = fmt::format("n = {:g}, f = {:g} Hz", a->scene.grains.layers, a->scene.piston.frequency);
    }
    if (count == 0) return rows;
    rows.push_back(claim_row("r(v) gives lower T and lower P than r = 0.95 at equal driving",
                             fmt::format("T and P both lower by more than 3 σ at {} of {} points; the smallest margin {:.1f} σ at {}",
                                         colder, count, least, where),
                             colder == count ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

ClaimSpec experiment_shape_2d() {
  ClaimSpec c;
  c.id = "2d.experiment_shape";
  c.figure = "2d";
  c.paper = "r = 0.7 reproduces the experimental pressure measurements more precisely than r = 0.95: the experiment's P(n) passes "
            "through a maximum near one layer (Fig. 2a)";
  c.criterion = "at every frequency the r = 0.7 curve has the Fig. 2b maximum (among n < 4 the largest P strictly inside the range, "
                "at n ≤ 2) and the r = 0.95 curve has not (its largest P at n > 2)";
  c.scans = {scan_id::gravity_r070, scan_id::gravity_r095};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const ScanData* r70 = scans[0];
    const ScanData* r95 = scans[1];
    if (!r70 || !r95) return rows;
    for (double f : frequencies(*r70, level)) {
      const Curve a = layer_curve(*r70, level, f), b = layer_curve(*r95, level, f);
      if (a.size() < 3 || b.size() < 3) continue;
      rows.push_back(claim_row(fmt::format("f = {:g} Hz: r = 0.7 has the experiment's maximum near n ≈ 1, r = 0.95 has not", f),
                               fmt::format("largest P below n = 4: r = 0.7 at n = {:g}; r = 0.95 at n = {:g} (whole range)",
                                           argmax_x(below(a, 4)), argmax_x(b)),
                               maximum_near_one_layer(a) && largest_beyond_two_layers(b) ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  return c;
}

ClaimSpec closer_to_experiment_2d() {
  ClaimSpec c;
  c.id = "2d.closer_to_experiment";
  c.figure = "2d";
  c.paper = "r = 0.7 reproduces the experimental pressure values more precisely than r = 0.95";
  c.criterion = "not judged";
  c.undecidable = "\"more precisely\" compares with the experiment's values (Fig. 2a: 3D beads, h − h0 = 5 mm), which are not in "
                  "the text; the shape it describes is 2d.experiment_shape";
  return c;
}

// One row per scan: at every n, P(f) rises from the lowest to the highest frequency by 3 sigma and
// no fall between neighbouring frequencies survives Holm-Bonferroni over the row.
ClaimSpec rises_with_frequency() {
  ClaimSpec c;
  c.id = "2.rises_with_f";
  c.figure = "2b, 2c, 2d";
  c.paper = "Fig. 2b–2d: the curves P(n) run from lower to upper as f goes from 10 to 30 Hz: P rises with f at every n";
  c.criterion = "one row per figure: at every n, P at the highest f above P at the lowest by more than 3 combined standard "
                "errors, and no fall between neighbouring frequencies survives Holm–Bonferroni over the row (one-sided, "
                "family-wise 0.00135)";
  c.scans = {scan_id::gravity_rv, scan_id::gravity_r095, scan_id::gravity_r070};
  // Measured 2026-12-23 (full, particles): every fall is at n >= 4.
  c.likely_cause["particles"] =
      "the falls are all at n ≥ 4, in the resonance of Sec. 3.1 (P(n) rising again at 14–22 Hz for r(v), 20–24 Hz for "
      "r = 0.7), which makes P(f) non-monotone there; below n = 4 P rises with f at every n";
  c.likely_cause["dsmc"] = c.likely_cause["particles"];  // measured 2026-12-24 (full, three levels): every fall at n ≥ 4
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    for (auto [i, fig] : {std::pair{0, "2b"}, std::pair{1, "2c"}, std::pair{2, "2d"}}) {
      const ScanData* s = scans[i];
      if (!s) continue;
      std::vector<double> ns;
      for (const Result* r : level_points(*s, level)) ns.push_back(r->scene.grains.layers);
      std::sort(ns.begin(), ns.end());
      ns.erase(std::unique(ns.begin(), ns.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), ns.end());
      std::vector<double> fall_p, not_rising;
      std::vector<std::string> falls;
      for (double n : ns) {
        const Curve c = frequency_curve(*s, level, n);
        if (c.size() < 2) continue;
        if (!(sigmas_apart(c.front().second, c.back().second) > 3)) not_rising.push_back(n);
        for (std::size_t i = 1; i < c.size(); ++i) {
          const double fall = -sigmas_apart(c[i - 1].second, c[i].second);
          fall_p.push_back(one_sided_p(fall));
          if (fall > 3) falls.push_back(fmt::format("n = {:g}: {:g} → {:g} Hz ({:.1f} σ)", n, c[i - 1].first, c[i].first, fall));
        }
      }
      if (fall_p.empty()) continue;
      const std::size_t surviving = holm_rejections(fall_p);
      std::string fall_text;
      for (auto& f : falls) fall_text += (fall_text.empty() ? "" : "; ") + f;
      rows.push_back(claim_row(
          fmt::format("Fig. {}: P rises with f at every n", fig),
          fmt::format("not above the lowest f by 3 σ at n = {}; falls by more than 3 σ between neighbours: {}; falls surviving "
                      "Holm–Bonferroni: {} of {}",
                      not_rising.empty() ? "none" : join_numbers(not_rising), fall_text.empty() ? "none" : fall_text, surviving,
                      fall_p.size()),
          not_rising.empty() && surviving == 0 ? Verdict::agrees : Verdict::disagrees));
    }
    return rows;
  };
  c.likely_cause["hydro"] = continuum_closure_cause();
  return c;
}

}  // namespace

std::vector<ClaimSpec> pressure_claims() {
  return {maximum_2b(),          resonance_2b(),      maximum_without_gravity(), maximum_with_stronger_gravity(),
          proportional_below_one_layer(), resonance_follows_gravity(), dissipation_per_collision(), colder_with_rv(),
          no_maximum_2c(),        decrease_2d(),       experiment_shape_2d(),   closer_to_experiment_2d(),
          rises_with_frequency()};
}

}  // namespace vgas::compare
