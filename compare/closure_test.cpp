#include "compare/closure_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/closure_fields.hpp"
#include "core/correlated_error.hpp"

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

void test_bins(const ClosureData& data, int set, const ContinuumClosures& closures, ClosureSetTest& out) {
  const ClosureSet& s = data.sets[set];
  const int B = data.bins;
  const double dz = (data.z_hi - data.z_lo) / B;
  const auto& terms = closure_terms();
  for (auto& t : terms) {
    TermProfile& p = out.terms[t.name];
    p.measured.assign(B, Estimate{}), p.closure.assign(B, Estimate{}), p.ratio.assign(B, Estimate{});
  }
  for (int b = 0; b < B; ++b) {
    const int lo = std::max(0, b - 1), hi = std::min(B - 1, b + 1);
    std::vector<std::vector<double>> series;
    for (int k = lo; k <= hi; ++k) append_bin_series(s, k, series);
    const auto values = correlated_function(series, [&](const std::vector<double>& m) {
      std::vector<BinFields> f;
      for (int k = lo; k <= hi; ++k) f.push_back(bin_fields(bin_sums_from(m.data() + (k - lo) * bin_sum_count), data));
      const auto pairs = bin_terms(f[b - lo], f.front(), f.back(), (hi - lo) * dz, closures, data.mass);
      std::vector<double> v;
      for (auto& [measured, closure] : pairs) v.insert(v.end(), {measured, closure, measured / closure});
      return v;
    });
    for (std::size_t k = 0; k < terms.size(); ++k) {
      TermProfile& p = out.terms[terms[k].name];
      p.measured[b] = values[3 * k], p.closure[b] = values[3 * k + 1], p.ratio[b] = values[3 * k + 2];
    }
  }
}

// A wall's loss and contact rate against D(n, T) and the kinetic rate at the fields beside it.
void test_wall(const ClosureData& data, int set, const std::string& wall, const ContinuumClosures& closures,
               ClosureSetTest& out) {
  const ClosureSet& s = data.sets[set];
  std::vector<std::vector<double>> series;
  append_wall_series(s, wall, series);
  const bool lid = wall == "lid";
  // Beside the lid: the bin of the centres that touch it (the lid is at rest; bins above are empty
  // when narrower than a radius); beside the piston: the piston frame's first bin.
  const double dz = (data.z_hi - data.z_lo) / data.bins, touching = data.z_hi - 0.5 * data.diameter;
  const int lid_bin = std::clamp(static_cast<int>((touching - data.z_lo) / dz - 1e-9), 0, data.bins - 1);
  if (lid) append_bin_series(s, lid_bin, series);
  else append_piston_frame_series(s, 0, series);
  const auto values = correlated_function(series, [&](const std::vector<double>& m) {
    const std::vector<double> wall_means(m.begin(), m.begin() + 7), side(m.begin() + 7, m.end());
    const WallFields w = wall_fields(wall_means, data);
    double n, T;
    if (lid) {
      const BinFields f = bin_fields(bin_sums_from(side.data()), data);
      n = f.n, T = f.T;
    } else {
      const NearWallFields f = piston_frame_fields(side, data);
      n = f.n, T = f.T;
    }
    const WallValues c = (n > 0 && T > 0) ? (lid ? closures.lid(n, T) : closures.piston(n, T)) : WallValues{nan, nan};
    return std::vector<double>{w.loss, c.loss, w.loss / c.loss, w.rate, c.rate, w.rate / c.rate};
  });
  out.walls[wall + "_loss"] = WallTerm{values[0], values[1], values[2]};
  out.walls[wall + "_rate"] = WallTerm{values[3], values[4], values[5]};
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
      {"lid_loss", "loss at the lid", "D(n_w, T_w), the bin of the centres touching the lid", false},
      {"lid_rate", "contacts with the lid", "n_w sqrt(T_w / m) / sqrt(2 pi)", false},
  };
  return t;
}

ClosureTest closure_test(const Result& counting, const ContinuumClosures& closures) {
  const ClosureData& data = counting.closure;
  if (data.empty()) throw std::invalid_argument("closure_test: the result holds no closure fields ([measure] closure)");
  ClosureTest t;
  t.level = counting.level;
  t.model = closures.model;
  const double dz = (data.z_hi - data.z_lo) / data.bins;
  for (int set = 0; set < static_cast<int>(data.sets.size()); ++set) {
    ClosureSetTest s;
    s.phase_lo = data.sets[set].phase_lo, s.phase_hi = data.sets[set].phase_hi;
    const auto fields = measured_fields(data, set);
    double total = 0;
    for (int b = 0; b < data.bins; ++b) {
      s.z.push_back(data.z_lo + (b + 0.5) * dz);
      s.n.push_back(fields.at("n")[b].value);
      total += s.n.back();
    }
    // The central 90% of the disks: from the bin where 5% lie below to the one where 95% do.
    double below = 0;
    s.mass_lo = -1;
    for (int b = 0; b < data.bins; ++b) {
      below += s.n[b];
      if (s.mass_lo < 0 && below > 0.05 * total) s.mass_lo = b;
      if (s.mass_hi < 0 && below >= 0.95 * total) s.mass_hi = b;
    }
    if (s.mass_lo < 0) s.mass_lo = 0;
    test_bins(data, set, closures, s);
    test_wall(data, set, "piston", closures, s);
    test_wall(data, set, "lid", closures, s);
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
  return t;
}

std::vector<TermVerdict> term_verdicts(const ClosureTest& t) {
  std::vector<TermVerdict> out;
  const std::size_t first = t.sets.size() > 1 ? 1 : 0;
  for (const auto& info : closure_terms()) {
    TermVerdict v;
    v.term = info.name;
    double weight = 0, sum = 0, worst_distance = -1;
    for (std::size_t k = first; k < t.sets.size(); ++k) {
      const ClosureSetTest& s = t.sets[k];
      const TermProfile& p = s.terms.at(info.name);
      // A term that crosses zero is read against its scale: the mass-weighted rms of the measured term.
      double scale = 0, mass = 0;
      for (int b = s.mass_lo; b <= s.mass_hi; ++b)
        if (std::isfinite(p.measured[b].value)) scale += s.n[b] * p.measured[b].value * p.measured[b].value, mass += s.n[b];
      scale = mass > 0 ? std::sqrt(scale / mass) : nan;
      for (int b = s.mass_lo; b <= s.mass_hi; ++b) {
        Estimate r = p.ratio[b];
        if (info.signed_term) {
          r.value = 1 + (p.closure[b].value - p.measured[b].value) / scale;
          r.stderr_ = p.measured[b].stderr_ / scale;
        }
        if (!std::isfinite(r.value) || !(r.value > 0)) continue;
        sum += s.n[b] * r.value, weight += s.n[b];
        if (!(r.stderr_ < 0.25 * std::abs(r.value))) continue;
        const double distance = std::abs(std::log(r.value));
        if (distance > worst_distance) {
          worst_distance = distance;
          v.worst_ratio = r.value, v.worst = r, v.worst_set = static_cast<int>(k);
          v.worst_z = s.z[b], v.worst_phase_lo = s.phase_lo, v.worst_phase_hi = s.phase_hi;
        }
      }
    }
    v.mean_ratio = weight > 0 ? sum / weight : nan;
    out.push_back(v);
  }
  return out;
}

}  // namespace vgas::compare
