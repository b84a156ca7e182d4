// Fig. 3: n = 3, f = 30 Hz, gravity, the piston at its lowest position; r(v) (3a) against r = 0.7
// (3c, our fig3b scene). Read from the phase-resolved profiles of the first phase bin (the piston
// near its lowest position, as in the snapshots) and the horizontal clustering measures.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "compare/paper_claims.hpp"
#include "compare/paper_curves.hpp"

namespace vgas::compare {
namespace {

const Result* only_point(const ScanData* s, const std::string& level) {
  if (!s) return nullptr;
  const auto points = level_points(*s, level);
  return points.empty() ? nullptr : points.front();
}

// The profile set of the phase bin that starts at phase 0 (piston lowest); the time average when
// the run kept no phase bins.
const ProfileSet* lowest_piston_profile(const Result& r) {
  for (const ProfileSet& p : r.profiles)
    if (p.phase_lo == 0 && p.phase_hi < 1) return &p;
  return r.profiles.empty() ? nullptr : &r.profiles.front();
}

struct Slab {
  Estimate density, temperature;  // mean n (1/m^2) and n-weighted T over the slab's bins
};

// The bins holding the lowest (from_top = false) or highest fraction `share` of the disks.
Slab slab(const ProfileSet& p, double share, bool from_top) {
  const auto& n = p.field.at("n");
  const auto& T = p.field.at("T");
  auto err = [&](const char* f, std::size_t i) {
    auto it = p.field_stderr.find(f);
    return it == p.field_stderr.end() || i >= it->second.size() || !std::isfinite(it->second[i]) ? 0.0 : it->second[i];
  };
  double total = 0;
  for (double x : n) total += x;
  double taken = 0, sum_n = 0, sum_nT = 0, var_n = 0, var_T = 0;
  int bins = 0;
  for (std::size_t k = 0; k < n.size() && taken < share * total; ++k) {
    const std::size_t i = from_top ? n.size() - 1 - k : k;
    if (!(n[i] > 0)) continue;
    taken += n[i], sum_n += n[i], sum_nT += n[i] * T[i], ++bins;
    var_n += err("n", i) * err("n", i);
    var_T += n[i] * n[i] * err("T", i) * err("T", i);
  }
  if (bins == 0) return {};
  return {Estimate{sum_n / bins, std::sqrt(var_n) / bins}, Estimate{sum_nT / sum_n, std::sqrt(var_T) / sum_n}};
}

// Fraction of the disks above z_cut, and the mean area fraction of the bins below it.
struct Split {
  double above = 0, phi_below = 0;
};
Split split_at(const ProfileSet& p, double z_cut, double diameter) {
  const auto& n = p.field.at("n");
  double total = 0, up = 0, sum_below = 0;
  int below = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    total += n[i];
    if (p.z[i] > z_cut) up += n[i];
    else sum_below += n[i], ++below;
  }
  const double disk_area = std::numbers::pi * diameter * diameter / 4;
  return {total > 0 ? up / total : 0, below ? disk_area * sum_below / below : 0};
}

bool has_profile(const Result* r) {
  const ProfileSet* p = r ? lowest_piston_profile(*r) : nullptr;
  return p && p->field.count("n") && p->field.count("T") && p->z.size() >= 4;
}

double grid_middle(const ProfileSet& p) { return 0.5 * (p.z.front() + p.z.back()); }
double grid_top_quarter(const ProfileSet& p) { return p.z.back() - 0.25 * (p.z.back() - p.z.front()); }

ClaimSpec upper_half_3a() {
  ClaimSpec c;
  c.id = "3a.upper_half";
  c.figure = std::string("3");  // (a plain one-character literal trips GCC 12's false -Wrestrict)
  c.paper = "Fig. 3a (r(v), n = 3, 30 Hz, piston lowest): the disks are concentrated in the upper half of the cell";
  c.criterion = "[judgement: \"concentrated\"] more than 60% of the disks lie above the middle of the space between the "
                "piston's lowest position and the lid (first phase bin)";
  c.judgement = true;
  c.scans = {scan_id::fig3a};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const Result* r = only_point(scans[0], level);
    if (!has_profile(r)) return rows;
    const ProfileSet& p = *lowest_piston_profile(*r);
    const Split s = split_at(p, grid_middle(p), r->scene.grains.diameter);
    rows.push_back(claim_row("Fig. 3a, r(v): disks concentrated in the upper half",
                    fmt::format("{:.0f}% of the disks in the upper half (phase {:g}–{:g})", 100 * s.above, p.phase_lo, p.phase_hi),
                    s.above > 0.6 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

ClaimSpec gradients_3a() {
  ClaimSpec c;
  c.id = "3a.gradients";
  c.figure = std::string("3");  // (a plain one-character literal trips GCC 12's false -Wrestrict)
  c.paper = "Fig. 3a: hotter and less dense near the piston, colder and denser near the lid";
  c.criterion = "over the lowest and the highest fifth of the disks (first phase bin): T is higher and the mean density lower "
                "at the bottom, each by more than 3 combined standard errors (a plain inequality where a level states none)";
  c.scans = {scan_id::fig3a};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const Result* r = only_point(scans[0], level);
    if (!has_profile(r)) return rows;
    const ProfileSet& p = *lowest_piston_profile(*r);
    const Slab lo = slab(p, 0.2, false), hi = slab(p, 0.2, true);
    if (!lo.density.known() || !hi.density.known()) return rows;
    const double dT = sigmas_apart(hi.temperature, lo.temperature), dn = sigmas_apart(lo.density, hi.density);
    rows.push_back(claim_row("Fig. 3a, r(v): hot dilute near the piston, cold dense near the lid",
                    fmt::format("lowest fifth: T = {} J, n = {} /m²; highest fifth: T = {} J, n = {} /m² ({:.1f} and {:.1f} "
                                "standard errors)",
                                pm(lo.temperature), pm(lo.density), pm(hi.temperature), pm(hi.density), dT, dn),
                    dT > 3 && dn > 3 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

Estimate observable_of(const Result* r, const char* name) { return r ? r->get(name) : Estimate{}; }

ClaimSpec contrast_3() {
  ClaimSpec c;
  c.id = "3.contrast";
  c.figure = std::string("3");  // (a plain one-character literal trips GCC 12's false -Wrestrict)
  c.paper = "n = 3, f = 30 Hz: r(v) spreads the disks evenly in x; r = 0.7 forms a tight cluster";
  c.criterion = "[judgement: \"evenly spread\", \"tight cluster\"] clustering contrast (1 = uniform random positions) at most "
                "1.5 with r(v) (half-way from random to twice random) and more than twice the r(v) value with r = 0.7";
  c.judgement = true;
  c.scans = {scan_id::fig3a, scan_id::fig3b};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const Estimate ca = observable_of(only_point(scans[0], level), "clustering_contrast");
    const Estimate cb = observable_of(only_point(scans[1], level), "clustering_contrast");
    if (ca.known() && cb.known())
      rows.push_back(claim_row("n = 3, f = 30 Hz: r(v) spreads the disks horizontally, r = 0.7 forms a tight cluster",
                      fmt::format("clustering contrast (1 = uniform random): r(v) {}, r = 0.7 {}", pm(ca), pm(cb)),
                      cb.value > 2 * ca.value && ca.value <= 1.5 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  c.likely_cause["dsmc"] =
      "cells wider than the measure's 5 d columns (7 of 14 d at sim_per_real = 4) smear the r = 0.7 cluster: contrast 1.3 "
      "against 2.6 on 20 columns at sim_per_real = 12 (docs/accuracy.md, \"Cells as narrow as the measure's columns\"); "
      "at quick resolution the 20 transient cycles also leave it forming";
  return c;
}

ClaimSpec cluster_3c() {
  ClaimSpec c;
  c.id = "3c.cluster_at_lid";
  c.figure = std::string("3");  // (a plain one-character literal trips GCC 12's false -Wrestrict)
  c.paper = "Fig. 3c (r = 0.7): the majority of the disks are confined to a tight cluster pressed against the lid, coexisting "
            "with a low-density region";
  c.criterion = "[judgement: \"pressed against\", \"low density\"] first phase bin: more than half of the disks (\"the "
                "majority\") in the top quarter of the space, and the mean area fraction of the lower half below 0.05; the "
                "cluster's horizontal tightness, the text's contrast with Fig. 3a, is 3.contrast";
  c.judgement = true;
  c.scans = {scan_id::fig3b};
  c.measure = [](const ClaimScans& scans, const std::string& level) {
    std::vector<Claim> rows;
    const Result* r = only_point(scans[0], level);
    if (!has_profile(r)) return rows;
    const ProfileSet& p = *lowest_piston_profile(*r);
    const Split top = split_at(p, grid_top_quarter(p), r->scene.grains.diameter);
    const Split half = split_at(p, grid_middle(p), r->scene.grains.diameter);
    rows.push_back(claim_row("Fig. 3c, r = 0.7: the majority of the disks in a cluster pressed against the lid beside a dilute region",
                    fmt::format("{:.0f}% of the disks in the top quarter; lower half area fraction {:.3f}", 100 * top.above,
                                half.phi_below),
                    top.above > 0.5 && half.phi_below < 0.05 ? Verdict::agrees : Verdict::disagrees));
    return rows;
  };
  return c;
}

}  // namespace

std::vector<ClaimSpec> snapshot_claims() { return {contrast_3(), upper_half_3a(), gradients_3a(), cluster_3c()}; }

}  // namespace vgas::compare
