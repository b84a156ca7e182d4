#include "compare/closure_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/model/piston.hpp"
#include "core/run/closure_fields.hpp"
#include "core/run/closure_sampler.hpp"
#include "core/stats/correlated_error.hpp"

namespace vgas::compare {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The measured value and the closure of every bin term, in closure_terms() order, from the measured
// fields of the bin and its neighbours (the gradients).
std::vector<std::pair<double, double>> bin_terms(const BinFields& here, const BinFields& below, const BinFields& above,
                                                 double span, const ContinuumClosures& closures, double mass) {
  LocalState at;
  at.n = here.n, at.T = here.T;
  at.dn_dz = (above.n - below.n) / span;
  at.dT_dz = (above.T - below.T) / span;
  at.du_dz = (above.u_z - below.u_z) / span;
  const ClosureValues c = closures.bulk(at);
  const double loss_per_pair = here.dissipation / here.pair_rate;
  const double T_g = 0.25 * mass * here.g2;  // <g_n^2> = 4 T / m for Rayleigh pairs
  return {
      {here.P_zz, c.stress_zz},
      {here.P_xx, c.stress_xx},
      {0.5 * (here.P_zz + here.P_xx), 0.5 * (c.stress_zz + c.stress_xx)},
      {0.5 * (here.P_col_zz + here.P_col_xx), c.pressure - c.kinetic_pressure},
      {here.P_zz - here.P_xx, c.stress_zz - c.stress_xx},
      {here.q, c.heat_flux},
      {here.dissipation, c.cooling},
      {here.pair_rate, c.pair_rate},
      {loss_per_pair, c.loss_per_pair},
      {loss_per_pair, T_g > 0 ? closures.loss_per_pair_at(T_g) : nan},
      {T_g, here.T},
  };
}

// The bin terms of one grid ("" lab, else the piston frame) of one set; bins where `skip` holds stay NaN.
std::map<std::string, TermProfile> test_bins(const ClosureData& data, int set, const std::string& grid, int B,
                                             const std::vector<bool>& skip, const ContinuumClosures& closures) {
  const ClosureSet& s = data.sets[set];
  const double dz = (data.z_hi - data.z_lo) / data.bins;
  const auto& terms = closure_terms();
  std::map<std::string, TermProfile> out;
  for (auto& t : terms) {
    TermProfile& p = out[t.name];
    p.measured.assign(B, Estimate{}), p.closure.assign(B, Estimate{}), p.ratio.assign(B, Estimate{});
  }
  for (int b = 0; b < B; ++b) {
    if (skip[b]) continue;
    // The gradients by central differences over the neighbours that are not skipped.
    const int lo = (b > 0 && !skip[b - 1]) ? b - 1 : b, hi = (b + 1 < B && !skip[b + 1]) ? b + 1 : b;
    if (lo == hi) continue;
    std::vector<std::vector<double>> series;
    for (int k = lo; k <= hi; ++k) append_bin_series(s, k, series, grid);
    const auto values = correlated_function(series, [&](const std::vector<double>& m) {
      std::vector<BinFields> f;
      for (int k = lo; k <= hi; ++k) f.push_back(bin_fields(bin_sums_from(m.data() + (k - lo) * bin_sum_count), data));
      const auto pairs = bin_terms(f[b - lo], f.front(), f.back(), (hi - lo) * dz, closures, data.mass);
      std::vector<double> v;
      for (auto& [measured, closure] : pairs) v.insert(v.end(), {measured, closure, measured / closure});
      return v;
    });
    for (std::size_t k = 0; k < terms.size(); ++k) {
      TermProfile& p = out[terms[k].name];
      p.measured[b] = values[3 * k], p.closure[b] = values[3 * k + 1], p.ratio[b] = values[3 * k + 2];
    }
  }
  return out;
}

// The lab grid's bins the piston's contact height reaches during the window [phase_lo, phase_hi).
std::vector<bool> swept_bins(const ClosureData& data, const Scene& scene, double phase_lo, double phase_hi) {
  const PistonMotion motion = scene.piston_motion();
  const double tau = scene.period(), t0 = piston_lowest_phase(motion) * tau;
  double top = -std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 400; ++k)
    top = std::max(top, piston_position(motion, t0 + (phase_lo + (phase_hi - phase_lo) * k / 400.0) * tau));
  top += 0.5 * data.diameter;  // the lowest centre then
  const double dz = (data.z_hi - data.z_lo) / data.bins;
  std::vector<bool> swept(data.bins);
  for (int b = 0; b < data.bins; ++b) swept[b] = data.z_lo + b * dz < top;
  return swept;
}

// A wall's loss and contact rate against D(n, T) and the kinetic rate at the fields beside it.
void test_wall(const ClosureData& data, int set, const std::string& wall, const ContinuumClosures& closures,
               ClosureSetTest& out) {
  const ClosureSet& s = data.sets[set];
  std::vector<std::vector<double>> series;
  append_wall_series(s, wall, series);
  const bool lid = wall == "lid";
  // Beside the lid: the top bin (the grid ends at the height of the centres touching the lid, which
  // is at rest); beside the piston: the first bin of the grid that moves with it.
  append_bin_series(s, lid ? data.bins - 1 : 0, series, lid ? "" : ClosureSampler::piston_frame);
  const auto values = correlated_function(series, [&](const std::vector<double>& m) {
    const std::vector<double> wall_means(m.begin(), m.begin() + 7), side(m.begin() + 7, m.end());
    const WallFields w = wall_fields(wall_means, data);
    const BinFields beside = bin_fields(bin_sums_from(side.data()), data);
    const double n = beside.n, T = beside.T;
    // The gas's mean velocity toward the wall in its frame: up at the lid, down relative to the piston.
    const double toward = lid ? beside.u_z : -beside.u_z;
    const bool gas = n > 0 && T > 0;
    const WallValues c = gas ? (lid ? closures.lid(n, T) : closures.piston(n, T)) : WallValues{nan, nan};
    const WallValues d = gas ? (lid ? closures.lid_drifting(n, T, toward) : closures.piston_drifting(n, T, toward))
                             : WallValues{nan, nan};
    // The normal velocity's own spread T_z (an anisotropic model's wall), drifting as well.
    const double Tz = beside.T_z;
    const WallValues a = gas && Tz > 0 ? (lid ? closures.lid_drifting(n, Tz, toward) : closures.piston_drifting(n, Tz, toward))
                                       : WallValues{nan, nan};
    // T_z at rest relative to the wall: what a two-temperature model's edge in contact sees.
    const WallValues z = gas && Tz > 0 ? (lid ? closures.lid(n, Tz) : closures.piston(n, Tz)) : WallValues{nan, nan};
    return std::vector<double>{w.loss, c.loss, w.loss / c.loss, w.rate, c.rate, w.rate / c.rate,
                               d.loss, w.loss / d.loss, d.rate, w.rate / d.rate,
                               a.loss, w.loss / a.loss, a.rate, w.rate / a.rate,
                               z.loss, w.loss / z.loss, z.rate, w.rate / z.rate};
  });
  out.walls[wall + "_loss"] = WallTerm{values[0], values[1], values[2]};
  out.walls[wall + "_rate"] = WallTerm{values[3], values[4], values[5]};
  out.walls[wall + "_loss_drifting"] = WallTerm{values[0], values[6], values[7]};
  out.walls[wall + "_rate_drifting"] = WallTerm{values[3], values[8], values[9]};
  out.walls[wall + "_loss_normal"] = WallTerm{values[0], values[10], values[11]};
  out.walls[wall + "_rate_normal"] = WallTerm{values[3], values[12], values[13]};
  out.walls[wall + "_loss_normal_at_rest"] = WallTerm{values[0], values[14], values[15]};
  out.walls[wall + "_rate_normal_at_rest"] = WallTerm{values[3], values[16], values[17]};
}

void summarise(const std::vector<NodeBalance>& nodes, Estimate NodeBalance::*which, BalanceSummary& sum) {
  for (const auto& n : nodes) {
    const Estimate& e = n.*which;
    if (!(e.stderr_ > 0) || !std::isfinite(e.value)) continue;
    const double z = e.value / e.stderr_;
    sum.mean_square += z * z;
    sum.largest = std::max(sum.largest, std::abs(z));
    ++sum.tests;
  }
}

}  // namespace

const std::vector<TermInfo>& closure_terms() {
  static const std::vector<TermInfo> t{
      {"stress_zz", "P_zz = P_kin_zz + P_col_zz", "p(n, T) - (eta + gamma) du/dz", false},
      {"stress_xx", "P_xx = P_kin_xx + P_col_xx", "p(n, T) + (eta - gamma) du/dz", false},
      {"normal_stress", "(P_zz + P_xx) / 2", "p(n, T) - gamma du/dz", false},
      {"collisional_pressure", "(P_col_zz + P_col_xx) / 2", "p(n, T) - n T = n T (1 + e_p) nu chi", false},
      {"stress_difference", "P_zz - P_xx", "-2 eta du/dz", true},
      {"heat_flux", "q (kinetic + collisional, frame of the mean flow)", "-kappa dT/dz - mu dn/dz", true},
      {"cooling", "pair loss per area and time", "zeta n T", false},
      {"pair_rate", "pair collisions per area and time", "n^2 chi d sqrt(pi T / m)", false},
      {"loss_per_pair", "pair loss / pair collisions", "eps_eff(T) T (Rayleigh pairs at T)", false},
      {"loss_per_pair_at_Tg", "pair loss / pair collisions", "eps_eff(T_g) T_g, T_g = m <g_n^2> / 4", false},
      {"collision_temperature", "T_g = m <g_n^2> / 4 of the colliding pairs", "T = (T_x + T_z) / 2", false},
  };
  return t;
}

const std::vector<TermInfo>& wall_terms() {
  static const std::vector<TermInfo> t{
      {"piston_loss", "loss at the piston (its frame)", "D(n_w, T_w), piston-frame bin beside it", false},
      {"piston_rate", "contacts with the piston", "n_w sqrt(T_w / m) / sqrt(2 pi)", false},
      {"lid_loss", "loss at the lid", "D(n_w, T_w), the top bin (ending at the lid's contact height)", false},
      {"lid_rate", "contacts with the lid", "n_w sqrt(T_w / m) / sqrt(2 pi)", false},
      {"piston_loss_drifting", "loss at the piston (its frame)", "the same gas drifting toward the piston at its mean velocity", false},
      {"piston_rate_drifting", "contacts with the piston", "the same gas drifting toward the piston", false},
      {"lid_loss_drifting", "loss at the lid", "the same gas drifting toward the lid at its mean velocity", false},
      {"lid_rate_drifting", "contacts with the lid", "the same gas drifting toward the lid", false},
      {"piston_loss_normal", "loss at the piston (its frame)", "drifting, with the normal velocity's spread T_z for T", false},
      {"piston_rate_normal", "contacts with the piston", "drifting, with T_z for T", false},
      {"lid_loss_normal", "loss at the lid", "drifting, with the normal velocity's spread T_z for T", false},
      {"lid_rate_normal", "contacts with the lid", "drifting, with T_z for T", false},
      {"piston_loss_normal_at_rest", "loss at the piston (its frame)", "at rest relative to the piston, with T_z for T", false},
      {"piston_rate_normal_at_rest", "contacts with the piston", "at rest, with T_z for T", false},
      {"lid_loss_normal_at_rest", "loss at the lid", "at rest relative to the lid, with T_z for T", false},
      {"lid_rate_normal_at_rest", "contacts with the lid", "at rest, with T_z for T", false},
  };
  return t;
}

WallTerm windows_summed(const ClosureTest& t, const std::string& term) {
  if (t.sets.size() < 2) return t.sets.empty() ? WallTerm{} : t.sets[0].walls.at(term);
  double m = 0, c = 0, vm = 0, vc = 0;
  for (std::size_t k = 1; k < t.sets.size(); ++k) {
    const double share = t.sets[k].phase_hi - t.sets[k].phase_lo;
    const WallTerm& w = t.sets[k].walls.at(term);
    if (std::isfinite(w.measured.value)) m += share * w.measured.value;
    if (std::isfinite(w.measured.stderr_)) vm += share * share * w.measured.stderr_ * w.measured.stderr_;
    if (std::isfinite(w.closure.value)) c += share * w.closure.value;
    if (std::isfinite(w.closure.stderr_)) vc += share * share * w.closure.stderr_ * w.closure.stderr_;
  }
  const double r = m / c;
  return WallTerm{{m, std::sqrt(vm)}, {c, std::sqrt(vc)}, {r, std::abs(r) * std::sqrt(vm / (m * m) + vc / (c * c))}};
}

ClosureTest closure_test(const Result& counting, const ContinuumClosures& closures) {
  const ClosureData& data = counting.closure;
  if (data.empty()) throw std::invalid_argument("closure_test: the result holds no closure fields ([measure] closure)");
  ClosureTest t;
  t.level = counting.level;
  t.model = closures.model;
  const double dz = (data.z_hi - data.z_lo) / data.bins;
  double bulk_z = 0, bulk_x = 0, layer_z = 0, layer_x = 0;
  for (int set = 0; set < static_cast<int>(data.sets.size()); ++set) {
    ClosureSetTest s;
    s.phase_lo = data.sets[set].phase_lo, s.phase_hi = data.sets[set].phase_hi;
    s.swept = swept_bins(data, counting.scene, s.phase_lo, s.phase_hi);
    const auto fields = measured_fields(data, set);
    double total = 0;
    for (int b = 0; b < data.bins; ++b) {
      s.z.push_back(data.z_lo + (b + 0.5) * dz);
      s.n.push_back(fields.at("n")[b].value);
      if (!s.swept[b]) total += s.n.back();
    }
    // The central 90% of the disks outside the sweep: from the bin where 5% lie below to where 95% do.
    double below = 0;
    s.mass_lo = -1;
    for (int b = 0; b < data.bins; ++b) {
      if (s.swept[b]) continue;
      below += s.n[b];
      if (s.mass_lo < 0 && below > 0.05 * total) s.mass_lo = b;
      if (s.mass_hi < 0 && below >= 0.95 * total) s.mass_hi = b;
    }
    if (s.mass_lo < 0) s.mass_lo = 0;
    s.terms = test_bins(data, set, "", data.bins, s.swept, closures);
    const auto piston_fields = measured_fields(data, set, ClosureSampler::piston_frame);
    for (int b = 0; b < data.near_piston_bins; ++b) {
      s.height.push_back((b + 0.5) * data.near_piston_width);
      s.piston_n.push_back(piston_fields.at("n")[b].value);
    }
    s.piston_terms = test_bins(data, set, ClosureSampler::piston_frame, data.near_piston_bins,
                               std::vector<bool>(data.near_piston_bins, false), closures);
    test_wall(data, set, "piston", closures, s);
    test_wall(data, set, "lid", closures, s);
    if (set > 0 || data.sets.size() == 1) {
      for (int b = s.mass_lo; b <= s.mass_hi && b >= 0; ++b)
        if (!s.swept[b] && s.n[b] > 0) bulk_z += s.n[b] * fields.at("T_z")[b].value, bulk_x += s.n[b] * fields.at("T_x")[b].value;
      for (int b = 0; b < data.near_piston_bins; ++b)
        if (s.piston_n[b] > 0)
          layer_z += s.piston_n[b] * piston_fields.at("T_z")[b].value, layer_x += s.piston_n[b] * piston_fields.at("T_x")[b].value;
    }
    t.sets.push_back(std::move(s));
    if (set > 0 || data.sets.size() == 1) {
      const auto nodes = node_balances(data, set);
      summarise(nodes, &NodeBalance::mass, t.mass);
      summarise(nodes, &NodeBalance::momentum, t.momentum);
      summarise(nodes, &NodeBalance::energy, t.energy);
    }
  }
  for (BalanceSummary* b : {&t.mass, &t.momentum, &t.energy})
    if (b->tests > 0) b->mean_square /= b->tests;
  t.bulk_anisotropy = bulk_z / bulk_x;
  t.layer_anisotropy = layer_z / layer_x;
  return t;
}

namespace {

// One term over the sets' bins: the mass-weighted mean ratio and the bin farthest from 1. `grid`
// picks the bins (profile, densities and the range of bins) of a set.
struct GridView {
  const std::map<std::string, TermProfile>* terms;
  const std::vector<double>* n;
  const std::vector<double>* position;
  int lo, hi;
};

TermVerdict verdict(const TermInfo& info, const ClosureTest& t, bool piston_frame) {
  TermVerdict v;
  v.term = info.name;
  v.piston_frame = piston_frame;
  const std::size_t first = t.sets.size() > 1 ? 1 : 0;
  double sum_m = 0, sum_c = 0, var_m = 0, var_c = 0, sum_d2 = 0, sum_m2 = 0, sum_mc = 0, sum_c2 = 0, worst_distance = -1;
  std::vector<std::pair<double, double>> ratios;  // (ratio, disks) of every bin
  for (std::size_t k = first; k < t.sets.size(); ++k) {
    const ClosureSetTest& s = t.sets[k];
    const GridView g = piston_frame ? GridView{&s.piston_terms, &s.piston_n, &s.height, 0, static_cast<int>(s.height.size()) - 1}
                                    : GridView{&s.terms, &s.n, &s.z, s.mass_lo, s.mass_hi};
    const TermProfile& p = g.terms->at(info.name);
    const auto& n = *g.n;
    for (int b = g.lo; b <= g.hi; ++b) {
      const Estimate &m = p.measured[b], &c = p.closure[b], &r = p.ratio[b];
      if (!std::isfinite(m.value) || !std::isfinite(c.value) || !(n[b] > 0)) continue;
      sum_m += m.value, sum_c += c.value;
      var_m += std::isfinite(m.stderr_) ? m.stderr_ * m.stderr_ : 0.0;
      var_c += std::isfinite(c.stderr_) ? c.stderr_ * c.stderr_ : 0.0;
      sum_d2 += n[b] * (c.value - m.value) * (c.value - m.value), sum_m2 += n[b] * m.value * m.value;
      sum_mc += n[b] * m.value * c.value, sum_c2 += n[b] * c.value * c.value;
      if (info.signed_term || !(r.value > 0)) continue;
      ratios.emplace_back(r.value, n[b]);
      if (!(r.stderr_ < 0.25 * r.value)) continue;
      const double distance = std::abs(std::log(r.value));
      if (distance > worst_distance) {
        worst_distance = distance;
        v.worst = r, v.worst_set = static_cast<int>(k);
        v.worst_z = (*g.position)[b], v.worst_phase_lo = s.phase_lo, v.worst_phase_hi = s.phase_hi;
      }
    }
  }
  if (info.signed_term) {
    v.integrated.value = sum_m2 > 0 ? std::sqrt(sum_d2 / sum_m2) : nan;
    v.best_scale = sum_c2 > 0 ? sum_mc / sum_c2 : nan;
    return v;
  }
  v.integrated.value = sum_m / sum_c;
  v.integrated.stderr_ = std::abs(v.integrated.value) * std::sqrt(var_m / (sum_m * sum_m) + var_c / (sum_c * sum_c));
  std::sort(ratios.begin(), ratios.end());
  double total = 0;
  for (auto& [r, w] : ratios) total += w;
  double below = 0;
  v.p10 = v.median = v.p90 = nan;
  for (auto& [r, w] : ratios) {
    below += w;
    if (std::isnan(v.p10) && below >= 0.1 * total) v.p10 = r;
    if (std::isnan(v.median) && below >= 0.5 * total) v.median = r;
    if (std::isnan(v.p90) && below >= 0.9 * total) v.p90 = r;
  }
  return v;
}

}  // namespace

std::vector<TermVerdict> term_verdicts(const ClosureTest& t) {
  std::vector<TermVerdict> out;
  for (bool piston_frame : {false, true})
    for (const auto& info : closure_terms()) out.push_back(verdict(info, t, piston_frame));
  return out;
}

}  // namespace vgas::compare
