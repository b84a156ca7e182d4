#include "core/run/closure_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/stats/correlated_error.hpp"

namespace vgas {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

constexpr const char* bin_sum_names[bin_sum_count - 1] = {
    "w",       "w_vz",   "w_vx2",   "w_vz2",   "w_vz3",    "w_vx2vz",  "collisional_zz",
    "collisional_xx", "collisional_energy", "pairs", "pair_g", "pair_g2", "pair_g3", "pair_loss"};

const std::vector<double>& sums_of(const ClosureSet& set, const std::string& name) {
  auto it = set.sums.find(name);
  if (it == set.sums.end()) throw std::invalid_argument("closure data without the sum " + name);
  return it->second;
}

// The series over blocks of element `index` of a named sum.
std::vector<double> series_of(const ClosureSet& set, const std::string& name, int index) {
  const std::vector<double>& v = sums_of(set, name);
  const int nb = set.blocks(), len = set.length(name);
  std::vector<double> s(nb);
  for (int b = 0; b < nb; ++b) s[b] = v[static_cast<std::size_t>(b) * len + index];
  return s;
}

double bin_width(const ClosureData& c) { return (c.z_hi - c.z_lo) / c.bins; }

}  // namespace

BinSums bin_sums_from(const double* v) {
  return BinSums{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11], v[12], v[13], v[14]};
}

void append_bin_series(const ClosureSet& set, int bin, std::vector<std::vector<double>>& series, const std::string& grid) {
  series.push_back(set.time);
  for (const char* name : bin_sum_names) series.push_back(series_of(set, grid + name, bin));
}

BinFields bin_fields(const BinSums& s, const ClosureData& c) {
  BinFields f{};
  const double m = c.mass, volume = s.time * c.width * bin_width(c);
  f.n = s.w / volume;
  f.P_col_zz = s.collisional_zz / volume;
  f.P_col_xx = s.collisional_xx / volume;
  f.dissipation = s.pair_loss / volume;
  f.pair_rate = s.pairs / volume;
  f.g1 = s.pairs > 0 ? s.pair_g / s.pairs : nan;
  f.g2 = s.pairs > 0 ? s.pair_g2 / s.pairs : nan;
  f.g3 = s.pairs > 0 ? s.pair_g3 / s.pairs : nan;
  if (!(s.w > 0)) {
    f.u_z = f.T_x = f.T_z = f.T = f.P_kin_zz = f.P_kin_xx = f.P_zz = f.P_xx = f.q_kin = f.q_col = f.q = nan;
    return f;
  }
  const double u = s.w_vz / s.w;
  f.u_z = u;
  f.T_x = m * s.w_vx2 / s.w;
  f.T_z = m * (s.w_vz2 / s.w - u * u);
  f.T = 0.5 * (f.T_x + f.T_z);
  f.P_kin_zz = f.n * f.T_z;
  f.P_kin_xx = f.n * f.T_x;
  f.P_zz = f.P_kin_zz + f.P_col_zz;
  f.P_xx = f.P_kin_xx + f.P_col_xx;
  // (m/2) <c_z |c|^2> with c = v - u (u_x = 0): the moments about the bin's mean flow.
  const double cz3 = s.w_vz3 - 3 * u * s.w_vz2 + 3 * u * u * s.w_vz - u * u * u * s.w;
  const double czcx2 = s.w_vx2vz - u * s.w_vx2;
  f.q_kin = 0.5 * m * (cz3 + czcx2) / volume;
  // The collisional energy flux in the lab frame is q_col + P_col_zz u (a Galilean shift of J . v).
  f.q_col = s.collisional_energy / volume - u * f.P_col_zz;
  f.q = f.q_kin + f.q_col;
  return f;
}

const std::vector<FieldName>& bin_field_names() {
  static const std::vector<FieldName> names{
      {"n", &BinFields::n, "1/m^2"},
      {"u_z", &BinFields::u_z, "m/s"},
      {"T_x", &BinFields::T_x, "J"},
      {"T_z", &BinFields::T_z, "J"},
      {"T", &BinFields::T, "J"},
      {"P_kin_zz", &BinFields::P_kin_zz, "N/m"},
      {"P_kin_xx", &BinFields::P_kin_xx, "N/m"},
      {"P_col_zz", &BinFields::P_col_zz, "N/m"},
      {"P_col_xx", &BinFields::P_col_xx, "N/m"},
      {"P_zz", &BinFields::P_zz, "N/m"},
      {"P_xx", &BinFields::P_xx, "N/m"},
      {"q_kin", &BinFields::q_kin, "W/m"},
      {"q_col", &BinFields::q_col, "W/m"},
      {"q", &BinFields::q, "W/m"},
      {"dissipation", &BinFields::dissipation, "W/m^2"},
      {"pair_rate", &BinFields::pair_rate, "1/(m^2 s)"},
      {"g1", &BinFields::g1, "m/s"},
      {"g2", &BinFields::g2, "m^2/s^2"},
      {"g3", &BinFields::g3, "m^3/s^3"},
  };
  return names;
}

std::map<std::string, std::vector<Estimate>> measured_fields(const ClosureData& c, int set, const std::string& grid) {
  const ClosureSet& s = c.sets.at(set);
  const auto& names = bin_field_names();
  const int bins = grid.empty() ? c.bins : c.near_piston_bins;
  std::map<std::string, std::vector<Estimate>> out;
  for (auto& f : names) out[f.name].resize(bins);
  for (int b = 0; b < bins; ++b) {
    std::vector<std::vector<double>> series;
    append_bin_series(s, b, series, grid);
    const auto values = correlated_function(series, [&](const std::vector<double>& m) {
      const BinFields f = bin_fields(bin_sums_from(m.data()), c);
      std::vector<double> v;
      for (auto& n : names) v.push_back(f.*(n.member));
      return v;
    });
    for (std::size_t k = 0; k < names.size(); ++k) out[names[k].name][b] = values[k];
  }
  return out;
}

void append_wall_series(const ClosureSet& set, const std::string& wall, std::vector<std::vector<double>>& series) {
  series.push_back(set.time);
  for (const char* part : {"_hits", "_speed", "_speed2", "_gain", "_loss", "_impulse"})
    series.push_back(series_of(set, wall + part, 0));
}

WallFields wall_fields(const std::vector<double>& m, const ClosureData& c) {
  const double per = m[0] * c.width, hits = m[1];
  return WallFields{hits / per, hits > 0 ? m[2] / hits : nan, hits > 0 ? m[3] / hits : nan, m[4] / per, m[5] / per,
                    m[6] / per};
}

std::vector<NodeBalance> node_balances(const ClosureData& c, int set) {
  const ClosureSet& s = c.sets.at(set);
  const int B = c.bins, nb = s.blocks();
  const double m = c.mass, dz = bin_width(c);
  // A sum of bin k in block b, 0 outside the grid.
  auto bin = [&](const std::string& name, int b, int k) {
    return (k < 0 || k >= B) ? 0.0 : sums_of(s, name)[static_cast<std::size_t>(b) * B + k];
  };
  auto node = [&](const std::string& name, int b, int f) { return sums_of(s, name)[static_cast<std::size_t>(b) * (B + 1) + f]; };
  std::vector<NodeBalance> out(B + 1);
  std::vector<double> mass(nb), momentum(nb), energy(nb);
  for (int f = 0; f <= B; ++f) {
    double p_scale = 0, e_scale = 0;
    for (int b = 0; b < nb; ++b) {
      const double flux_n = (bin("w_vz", b, f - 1) - bin("w_vz", b, f)) / dz;
      mass[b] = node("node_change_n", b, f) - flux_n;
      auto stress = [&](int k) { return m * bin("w_vz2", b, k) + bin("collisional_zz", b, k); };
      const double flux_p = (stress(f - 1) - stress(f)) / dz, weight = m * c.g * node("node_w", b, f);
      const double change_p = m * node("node_change_vz", b, f), wall_p = node("node_wall_impulse", b, f);
      momentum[b] = change_p - flux_p + weight - wall_p;
      auto energy_flux = [&](int k) {
        return 0.5 * m * (bin("w_vz3", b, k) + bin("w_vx2vz", b, k)) + bin("collisional_energy", b, k);
      };
      const double flux_e = (energy_flux(f - 1) - energy_flux(f)) / dz, work = m * c.g * node("node_w_vz", b, f);
      const double change_e = m * node("node_change_e", b, f), loss = node("node_pair_loss", b, f);
      const double wall_e = node("node_wall_gain", b, f);
      energy[b] = change_e - flux_e + work + loss - wall_e;
      p_scale = std::max({p_scale, std::abs(change_p), std::abs(flux_p), std::abs(weight), std::abs(wall_p)});
      e_scale = std::max({e_scale, std::abs(change_e), std::abs(flux_e), std::abs(work), std::abs(loss), std::abs(wall_e)});
    }
    out[f].mass = correlated_mean(mass, true).mean;
    out[f].momentum = correlated_mean(momentum, true).mean;
    out[f].energy = correlated_mean(energy, true).mean;
    out[f].momentum_scale = p_scale;
    out[f].energy_scale = e_scale;
  }
  return out;
}

}  // namespace vgas
